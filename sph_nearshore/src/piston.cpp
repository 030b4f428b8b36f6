#include "hycoast/sph/piston.hpp"

#include <cmath>
#include <sstream>

namespace hycoast::sph {

namespace {
constexpr double kPiD = 3.14159265358979323846;
}

PistonMotion::PistonMotion(double stroke, double period, double ramp_time)
    : stroke_(stroke), period_(period), ramp_time_(ramp_time) {}

double PistonMotion::displacement(double t) const {
  const double amplitude = 0.5 * stroke_ * std::sin(2.0 * kPiD * t / period_);
  if (t >= ramp_time_) return amplitude;
  return 0.5 * (1.0 - std::cos(kPiD * t / ramp_time_)) * amplitude;
}

double PistonMotion::velocity(double t) const {
  const double omega = 2.0 * kPiD / period_;
  const double amplitude = 0.5 * stroke_ * std::sin(omega * t);
  const double amplitude_rate = 0.5 * stroke_ * omega * std::cos(omega * t);
  if (t >= ramp_time_) return amplitude_rate;
  const double ramp = 0.5 * (1.0 - std::cos(kPiD * t / ramp_time_));
  const double ramp_rate = 0.5 * kPiD / ramp_time_ * std::sin(kPiD * t / ramp_time_);
  return ramp * amplitude_rate + ramp_rate * amplitude;
}

// X = r A sin(w t), A = S/2: X'' = r'' A sin + 2 r' A w cos - r A w^2 sin.
double PistonMotion::acceleration_at(double t) const {
  const double omega = 2.0 * kPiD / period_;
  const double amplitude = 0.5 * stroke_ * std::sin(omega * t);
  const double amplitude_rate = 0.5 * stroke_ * omega * std::cos(omega * t);
  const double amplitude_curvature = -omega * omega * amplitude;
  if (t >= ramp_time_) return amplitude_curvature;
  const double phase = kPiD / ramp_time_;
  const double ramp = 0.5 * (1.0 - std::cos(phase * t));
  const double ramp_rate = 0.5 * phase * std::sin(phase * t);
  const double ramp_curvature = 0.5 * phase * phase * std::cos(phase * t);
  return ramp_curvature * amplitude + 2.0 * ramp_rate * amplitude_rate + ramp * amplitude_curvature;
}

void PistonMotion::acceleration(double t, std::size_t count, const double*, const double*, double* ax,
                                double* az) {
  const double a = acceleration_at(t);
  for (std::size_t i = 0; i < count; ++i) {
    ax[i] = a;
    az[i] = 0.0;
  }
}

void PistonMotion::evaluate(double t, std::size_t count, const double* rest_x, const double* rest_z,
                            double* x, double* z, double* vx, double* vz) {
  const double dx = displacement(t);
  const double u = velocity(t);
  for (std::size_t i = 0; i < count; ++i) {
    x[i] = rest_x[i] + dx;
    z[i] = rest_z[i];
    vx[i] = u;
    vz[i] = 0.0;
  }
}

std::string PistonMotion::describe() const {
  std::ostringstream s;
  s << "piston, stroke " << stroke_ << " m, T " << period_ << " s, ramp " << ramp_time_ << " s";
  return s.str();
}

double biesel_height_ratio(double kd) {
  return 2.0 * (std::cosh(2.0 * kd) - 1.0) / (std::sinh(2.0 * kd) + 2.0 * kd);
}

}  // namespace hycoast::sph

// A piston wavemaker: a vertical paddle translating with the sinusoidal
// stroke X(t) = r(t) (S/2) sin(2 pi t / T), S the full stroke, r(t) a cosine
// ramp 0.5 (1 - cos(pi t / T_r)) over the first T_r seconds (no start-up shock).
// Linear wavemaker theory (Biesel 1951; Dean & Dalrymple 1991 eq. 6.24) gives
// the wave height H = S * biesel_height_ratio(k d).
#pragma once

#include <string>

#include "hycoast/sph/prescribed_motion.hpp"

namespace hycoast::sph {

class PistonMotion final : public PrescribedMotion {
 public:
  PistonMotion(double stroke, double period, double ramp_time);
  void evaluate(double t, std::size_t count, const double* rest_x, const double* rest_z, double* x,
                double* z, double* vx, double* vz) override;
  void acceleration(double t, std::size_t count, const double* rest_x, const double* rest_z, double* ax,
                    double* az) override;
  std::string describe() const override;

  double displacement(double t) const;        // X(t), m
  double velocity(double t) const;            // dX/dt, m s-1
  double acceleration_at(double t) const;     // d2X/dt2, m s-2

 private:
  double stroke_, period_, ramp_time_;
};

// Biesel transfer function of a piston: H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd).
double biesel_height_ratio(double kd);

}  // namespace hycoast::sph

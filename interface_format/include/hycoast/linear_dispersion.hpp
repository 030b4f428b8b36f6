// The linear dispersion relation of surface gravity waves, shared by both
// stages (the propagator's incident signals and wave analysis, the SPH
// pistons and the relaxation zone's celerity): one solver, one place.
#pragma once

#include <cmath>
#include <stdexcept>

namespace hycoast {

// Wavenumber k (rad/m) of the exact linear dispersion relation
// omega^2 = g k tanh(k d), by Newton iteration on x tanh x = y (x = k d,
// y = omega^2 d / g) from Fenton & McKee's (1990) explicit approximation
// x ~ y coth(y^{3/4})^{2/3} (within 1.5 % everywhere); accurate to round-off
// for every kd, shallow to deep. Throws std::invalid_argument unless omega,
// depth and gravity are positive.
inline double linear_wavenumber(double omega, double depth, double gravity) {
  if (!(omega > 0.0) || !(depth > 0.0) || !(gravity > 0.0)) {
    throw std::invalid_argument("linear_wavenumber: omega, depth and gravity must be positive");
  }
  const double y = omega * omega * depth / gravity;
  double x = y * std::pow(1.0 / std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double slope = t + x * (1.0 - t * t);
    const double step = f / slope;
    x -= step;
    if (std::abs(step) <= 1e-15 * x) break;
  }
  return x / depth;
}

}  // namespace hycoast

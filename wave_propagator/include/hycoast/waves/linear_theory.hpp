// Small formulas of linear (Airy) wave theory shared by the incident signals and
// the analysis: one formula, one place. Callable from host and device code.
#pragma once

#include <cmath>

#include "hycoast/host_device.hpp"

namespace hycoast::waves {

inline constexpr double kPi = 3.14159265358979323846;

// cosh(k (z + d)) / sinh(k d), the linear horizontal-velocity profile per unit
// amplitude and frequency (Dean & Dalrymple 1991, eq. 4.11 with the dispersion
// relation), for -d <= z <= 0. Written with exponentials so that deep-water
// components (k d >> 1) neither overflow nor lose precision.
HYCOAST_HOST_DEVICE inline double velocity_profile(double wavenumber, double depth, double z) {
  const double kd = wavenumber * depth;
  if (kd < 1e-6) return 1.0 / kd;  // shallow-water limit 1/(k d) (uniform profile)
  // cosh(k(z+d))/sinh(kd) = e^{kz} (1 + e^{-2k(z+d)}) / (1 - e^{-2kd})
  return std::exp(wavenumber * z) * (1.0 + std::exp(-2.0 * wavenumber * (z + depth))) /
         -std::expm1(-2.0 * kd);
}

// sinh(k (z + d)) / (k sinh(k d)), the integral of velocity_profile from the
// bed -d to z (so 1/k at z = 0), in the same overflow-free form.
HYCOAST_HOST_DEVICE inline double velocity_profile_integral(double wavenumber, double depth, double z) {
  const double kd = wavenumber * depth;
  if (kd < 1e-6) return (z + depth) / kd;
  // sinh(k(z+d))/(k sinh(kd)) = e^{kz} (1 - e^{-2k(z+d)}) / (k (1 - e^{-2kd}))
  return std::exp(wavenumber * z) * -std::expm1(-2.0 * wavenumber * (z + depth)) /
         (wavenumber * -std::expm1(-2.0 * kd));
}

// Wheeler (1970) stretching: the elevation z in [-d, eta] mapped to [-d, 0].
HYCOAST_HOST_DEVICE inline double wheeler_stretched(double z, double eta, double depth) {
  return depth * (z - eta) / (depth + eta);
}

}  // namespace hycoast::waves

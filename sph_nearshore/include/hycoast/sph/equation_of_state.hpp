// Tait equation of state of weakly compressible SPH (Monaghan 1994; Batchelor
// 1967): p = B ((rho / rho0)^gamma - 1), B = c0^2 rho0 / gamma, gamma = 7,
// c0 = coefsound * sqrt(g Hmax) (DualSPHysics).
#pragma once

#include <cmath>

#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/precision.hpp"

namespace hycoast::sph {

struct TaitEquationOfState {
  real reference_density = 1000;  // rho0, kg m-3
  real sound_speed = 0;           // c0, m s-1 (at rho0)
  real stiffness = 0;             // B = c0^2 rho0 / gamma, Pa

  static TaitEquationOfState make(real rho0, real c0) {
    return {rho0, c0, c0 * c0 * rho0 / real(7)};
  }
  // gamma = 7 written as multiplications: the pair loop calls this per particle.
  HOST_DEVICE real pressure(real density) const {
    const real ratio = density / reference_density;
    const real r2 = ratio * ratio;
    const real r3 = r2 * ratio;
    return stiffness * (r3 * r3 * ratio - real(1));
  }
  // c = sqrt(dp/drho) = c0 (rho/rho0)^((gamma-1)/2) = c0 (rho/rho0)^3.
  HOST_DEVICE real local_sound_speed(real density) const {
    const real ratio = density / reference_density;
    return sound_speed * ratio * ratio * ratio;
  }
  // Specific internal (elastic) energy e(rho) = int_rho0^rho p / rho'^2 drho'
  // = B [ (rho^(gamma-1) / rho0^gamma - 1 / rho0) / (gamma - 1) + 1/rho - 1/rho0 ], J kg-1.
  HOST_DEVICE real elastic_energy(real density) const {
    const real ratio = density / reference_density;
    const real r2 = ratio * ratio;
    const real r6 = r2 * r2 * r2;
    return stiffness * ((r6 - real(1)) / (real(6) * reference_density) + real(1) / density -
                        real(1) / reference_density);
  }
  // Inverse of pressure(): the density of hydrostatic initial conditions.
  real density_at_pressure(real p) const {
    return reference_density * std::pow(real(1) + p / stiffness, real(1) / real(7));
  }
};

}  // namespace hycoast::sph

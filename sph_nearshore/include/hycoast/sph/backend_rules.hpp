// Per-particle rules of the step that are not pair physics: when a fluid
// particle is lost, and the velocity factor of a damping zone. Called by the
// OpenMP loops of Solver and by the CUDA kernels (one formula, one place).
#pragma once

#include <cmath>

#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/precision.hpp"

namespace hycoast::sph {

// Why a fluid particle is lost (LossCriteria::reason), in the order tested.
enum class LossReason : unsigned char {
  kKept = 0,
  kNonFinite,     // a position, velocity or density is not finite: the run diverged
  kLeftDomain,    // outside the domain box (an open side, overtopping out of the scene)
  kDensityLimit,  // density outside 0.7..1.3 rho0 (DualSPHysics' RhopOut limits)
};

// The fluid particles lost in one step, by reason.
struct LostFluid {
  int non_finite = 0, left_domain = 0, density_limit = 0;
  int total() const { return non_finite + left_domain + density_limit; }
};

// A fluid particle is lost when a value is not finite, it left the domain
// box, or its density left 0.7..1.3 rho0 (DualSPHysics' RhopOut limits). A
// non-finite value is a numerical failure (Solver::step stops the run); the
// others are removed and counted, as DualSPHysics does.
struct LossCriteria {
  double x_min = 0, x_max = 0, z_min = 0, z_max = 0;
  double reference_density = 1000;

  HOST_DEVICE LossReason reason(position_t x, position_t z, real vx, real vz, real density) const {
    const double rho = density;
    if (!(std::isfinite(double(x)) && std::isfinite(double(z)) && std::isfinite(double(vx)) &&
          std::isfinite(double(vz)) && std::isfinite(rho)))
      return LossReason::kNonFinite;
    if (!(x >= x_min && x <= x_max && z >= z_min && z <= z_max)) return LossReason::kLeftDomain;
    if (!(rho >= 0.7 * reference_density && rho <= 1.3 * reference_density)) return LossReason::kDensityLimit;
    return LossReason::kKept;
  }
};

// Optional damping zone (DualSPHysics "damping"): fluid velocities are reduced
// by the factor 1 - dt rate s^2, s going 0 -> 1 from `start` to `end` along x,
// to absorb waves at a far wall.
struct DampingZone {
  double start = 0, end = 0;  // x, m (end may lie left of start)
  double rate = 10.0;         // s-1 at the far end
};

// DualSPHysics damping: v *= 1 - dt rate s^2 (never below 0), s going 0 -> 1
// from `start` to `end` along x and held at 1 beyond; 1 outside the zone.
HOST_DEVICE inline double damping_factor(double start, double end, double rate, position_t x,
                                         double dt) {
  const double s = (x - start) / (end - start);
  if (s <= 0.0) return 1.0;
  const double s1 = s < 1.0 ? s : 1.0;
  const double factor = 1.0 - dt * rate * s1 * s1;
  return factor > 0.0 ? factor : 0.0;
}

// The velocity of a fluid particle at x after the step dt in every zone, in
// zone order.
HOST_DEVICE inline void damp_velocity(const DampingZone* zones, int zone_count, position_t x, double dt,
                                      real& vx, real& vz) {
  for (int k = 0; k < zone_count; ++k) {
    const double factor = damping_factor(zones[k].start, zones[k].end, zones[k].rate, x, dt);
    vx *= real(factor);
    vz *= real(factor);
  }
}

}  // namespace hycoast::sph

// Kernel interpolation of the fluid at an arbitrary point (gauges), over the
// fluid particles only, as DualSPHysics' MeasureTool does.
#pragma once

#include <cmath>

#include "hycoast/sph/cell_grid.hpp"
#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/particle_view.hpp"

namespace hycoast::sph {

struct PointSums {
  real mass = 0;      // sum_b m_b W: the kernel-summed mass per area, ~rho inside the fluid
  real shepard = 0;   // sum_b V_b W, V_b = m_b / rho_b: ~1 inside, ~1/2 at a free surface or wall
  real vx = 0, vz = 0, pressure = 0;  // sum_b V_b W f_b (divide by shepard: Shepard filter)
};

template <class Kernel>
struct PointVisitor {
  const Kernel& kernel;
  const ParticleView& p;
  position_t x, z;
  real support2;
  PointSums sums;
  HOST_DEVICE void operator()(int b) {
    if (!p.is_fluid(b)) return;
    const real dx = real(x - p.x[b]), dz = real(z - p.z[b]);
    const real r2 = dx * dx + dz * dz;
    if (r2 >= support2) return;
    const real w = kernel.value(std::sqrt(r2));
    const real volume_weight = p.mass / p.density[b] * w;
    sums.mass += p.mass * w;
    sums.shepard += volume_weight;
    sums.vx += volume_weight * p.vx[b];
    sums.vz += volume_weight * p.vz[b];
    sums.pressure += volume_weight * p.pressure[b];
  }
};

template <class Kernel>
HOST_DEVICE PointSums interpolate_fluid(const Kernel& kernel, const ParticleView& p,
                                        const CellGridView& grid, position_t x, position_t z) {
  const real support = kernel.support_radius();
  PointVisitor<Kernel> visit{kernel, p, x, z, support * support, {}};
  grid.for_each_neighbour(x, z, visit);
  return visit.sums;
}

}  // namespace hycoast::sph

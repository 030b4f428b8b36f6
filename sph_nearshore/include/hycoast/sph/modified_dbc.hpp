// Modified dynamic boundary conditions (mDBC, English et al. 2022, Comp.
// Part. Mech. 9, 1-15): the density of a boundary particle is extrapolated
// from the fluid at its ghost node, its mirror image across the boundary
// interface, instead of being integrated by the continuity equation (DBC). With
// the ghost node at r_g, a first-order consistent interpolation (Liu & Liu 2006)
// solves, over the fluid particles j around r_g with V_j = m_j / rho_j,
//   [ sum V W       sum V x_jg W       sum V z_jg W     ] [rho_g   ]   [ sum m W    ]
//   [ sum V W_x     sum V x_jg W_x     sum V z_jg W_x   ] [drho/dx ] = [ sum m W_x  ]
//   [ sum V W_z     sum V x_jg W_z     sum V z_jg W_z   ] [drho/dz ]   [ sum m W_z  ]
// (x_jg = x_j - x_g, W_x, W_z the kernel gradient), and
//   rho_b = rho_g + (r_b - r_g) . grad rho_g.
// Where the matrix is near singular (|det| < 1e-3, a few fluid particles) the
// Shepard average sum m W / sum V W is used; with no fluid at all, rho0. As for
// DBC, rho_b >= rho0: a wall never pulls fluid towards it.
#pragma once

#include <cmath>

#include "hycoast/sph/cell_grid.hpp"
#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/particle_view.hpp"

namespace hycoast::sph {

template <class Kernel>
struct GhostNodeSums {
  const Kernel& kernel;
  const ParticleView& p;
  position_t gx, gz;
  real support2;
  real a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  real rhs[3] = {0, 0, 0};

  HOST_DEVICE void operator()(int j) {
    if (!p.is_fluid(j)) return;
    const real dx = real(p.x[j] - gx), dz = real(p.z[j] - gz);  // r_j - r_g
    const real r2 = dx * dx + dz * dz;
    if (r2 >= support2) return;
    const real r = std::sqrt(r2);
    const real w = kernel.value(r);
    const real f = kernel.gradient_factor(r);
    const real wx = -f * dx, wz = -f * dz;  // grad_g W_gj = F (r_g - r_j)
    const real volume = p.mass / p.density[j];
    const real row[3] = {w, wx, wz};
    for (int k = 0; k < 3; ++k) {
      a[k][0] += volume * row[k];
      a[k][1] += volume * dx * row[k];
      a[k][2] += volume * dz * row[k];
      rhs[k] += p.mass * row[k];
    }
  }
};

template <class Kernel>
HOST_DEVICE real modified_dbc_density(const Kernel& kernel, const ParticleView& p, const CellGridView& grid,
                                      position_t bx, position_t bz, position_t gx, position_t gz,
                                      real reference_density) {
  const real support = kernel.support_radius();
  GhostNodeSums<Kernel> s{kernel, p, gx, gz, support * support};
  grid.for_each_neighbour(gx, gz, s);
  const real (&a)[3][3] = s.a;
  const real det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                   a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                   a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  real density = reference_density;
  if (std::fabs(det) >= real(1e-3)) {
    // Cramer's rule for the 3x3 system.
    const real* r = s.rhs;
    const real rho_g = (r[0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                        a[0][1] * (r[1] * a[2][2] - a[1][2] * r[2]) +
                        a[0][2] * (r[1] * a[2][1] - a[1][1] * r[2])) / det;
    const real grad_x = (a[0][0] * (r[1] * a[2][2] - a[1][2] * r[2]) -
                         r[0] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                         a[0][2] * (a[1][0] * r[2] - r[1] * a[2][0])) / det;
    const real grad_z = (a[0][0] * (a[1][1] * r[2] - r[1] * a[2][1]) -
                         a[0][1] * (a[1][0] * r[2] - r[1] * a[2][0]) +
                         r[0] * (a[1][0] * a[2][1] - a[1][1] * a[2][0])) / det;
    density = rho_g + real(bx - gx) * grad_x + real(bz - gz) * grad_z;
  } else if (a[0][0] > real(0)) {
    density = s.rhs[0] / a[0][0];
  }
  return density < reference_density ? reference_density : density;
}

}  // namespace hycoast::sph

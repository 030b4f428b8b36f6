// Modified dynamic boundary conditions (mDBC, English et al. 2022, Comp.
// Part. Mech. 9, 1-15): the density of a boundary particle is set from the
// fluid at its ghost node, its mirror image across the boundary interface,
// instead of being integrated by the continuity equation (DBC).
//
// 1. Ghost node r_g: a first-order consistent interpolation (Liu & Liu 2006)
//    solves, over the fluid particles j around r_g with V_j = m_j / rho_j,
//   [ sum V W       sum V x_jg W       sum V z_jg W     ] [rho_g   ]   [ sum m W    ]
//   [ sum V W_x     sum V x_jg W_x     sum V z_jg W_x   ] [drho/dx ] = [ sum m W_x  ]
//   [ sum V W_z     sum V x_jg W_z     sum V z_jg W_z   ] [drho/dz ]   [ sum m W_z  ]
//    (x_jg = x_j - x_g, W_x, W_z the kernel gradient). Where the matrix is
//    near singular (|det| < 1e-3), the Shepard average sum m W / sum V W is
//    used instead; with no fluid at all, rho0 (DualSPHysics' mDBC,
//    JSphCpu_mdbc.cpp). (Its mDBC2 also falls back to Shepard where
//    sum V W < 0.1: there the matrix is singular anyway, and the Lobovsky
//    dam break gave sensor-1 records within 0.02 rho g H of each other with
//    and without that rule.)
// 2. Ghost node to boundary particle: the pressure is carried along the wall
//    normal with the hydrostatic gradient only,
//      p_b = p_g + rho0 g . (r_b - r_g)
//    (the wall condition dp/dn = rho (g - a_wall) . n of Adami, Hu & Adams
//    2012, J. Comput. Phys. 231, eq. 27, for a fixed wall; DualSPHysics'
//    mDBC2 "pressure cloning"), written as a density through the Tait
//    equation linearised at rho_g. English et al. (2022) extrapolated with the
//    SPH density gradient, rho_b = rho_g + (r_b - r_g) . grad rho; in an
//    impact that gradient is large, and a corner particle lies up to 7 dp
//    from its ghost node (mirrored through the corner): in the Lobovsky dam
//    break it gave corner densities of 1580 kg/m3 (330 rho g H), which threw
//    the impinging fluid off the corner.
// As for DBC, rho_b >= rho0: a wall never pulls fluid towards it (without
// this clamp, as in DualSPHysics' mDBC, the rebounding tongue pulled away
// from the wall under tension and the first peak at H/60 rose to 14.4 rho g H).
#pragma once

#include <cmath>

#include "hycoast/sph/cell_grid.hpp"
#include "hycoast/sph/equation_of_state.hpp"
#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/particle_view.hpp"
#include "hycoast/sph/physics_options.hpp"
#include "hycoast/sph/symplectic.hpp"  // clamp_boundary_density: the wall rule DBC shares

namespace hycoast::sph {

// What the wall condition needs besides the particles: the equation of state
// (pressure to density) and gravity (the hydrostatic wall-normal gradient).
struct ModifiedDbcWall {
  TaitEquationOfState eos;
  real gravity_x = 0, gravity_z = real(-9.81);  // m s-2

  static ModifiedDbcWall make(const PhysicsOptions& physics, double sound_speed) {
    return {TaitEquationOfState::make(real(physics.reference_density), real(sound_speed)), real(0),
            real(-physics.gravity)};
  }
};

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

// The density of the ghost node at (gx, gz): first-order consistent where the
// fluid around it supports it, Shepard otherwise, rho0 when dry (step 1 above).
template <class Kernel>
HOST_DEVICE real ghost_node_density(const Kernel& kernel, const ParticleView& p, const CellGridView& grid,
                                    position_t gx, position_t gz, real reference_density) {
  const real support = kernel.support_radius();
  GhostNodeSums<Kernel> s{kernel, p, gx, gz, support * support};
  grid.for_each_neighbour(gx, gz, s);
  const real (&a)[3][3] = s.a;
  if (!(a[0][0] > real(0))) return reference_density;
  const real shepard = s.rhs[0] / a[0][0];
  // Cramer's rule for rho_g, the first unknown.
  const real c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const real c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const real c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const real det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (std::fabs(det) < real(1e-3)) return shepard;
  const real* r = s.rhs;
  return (r[0] * c00 + a[0][1] * (a[1][2] * r[2] - r[1] * a[2][2]) + a[0][2] * (r[1] * a[2][1] - a[1][1] * r[2])) /
         det;
}

// The density of boundary particle (bx, bz) whose ghost node is (gx, gz).
template <class Kernel>
HOST_DEVICE real modified_dbc_density(const Kernel& kernel, const ParticleView& p, const CellGridView& grid,
                                      position_t bx, position_t bz, position_t gx, position_t gz,
                                      const ModifiedDbcWall& wall) {
  const real rho0 = wall.eos.reference_density;
  const real rho_g = ghost_node_density(kernel, p, grid, gx, gz, rho0);
  // The hydrostatic pressure step rho0 g . (r_b - r_g) as a density step (dp/drho = c^2 at rho_g).
  const real c = wall.eos.local_sound_speed(rho_g);
  const real step = rho0 * (wall.gravity_x * real(bx - gx) + wall.gravity_z * real(bz - gz));
  return clamp_boundary_density(rho_g + step / (c * c), rho0);
}

}  // namespace hycoast::sph

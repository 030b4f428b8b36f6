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
//      p_b = p_g + rho0 (g - a_wall) . (r_b - r_g)
//    (the wall condition dp/dn = rho (g - a_wall) . n of Adami, Hu & Adams
//    2012, J. Comput. Phys. 231, eq. 27; a_wall the wall particle's
//    acceleration, PrescribedMotion::acceleration, 0 for a fixed wall, where
//    the expression is the fixed wall's bit for bit; DualSPHysics' mDBC2
//    "pressure cloning", Mdbc2PressClone, uses the same g - a). A piston or
//    the coupling's moving boundary accelerating at 7-10 % of g, with its
//    ghost nodes up to 2 x 3 dp away, would otherwise be off by
//    rho0 a_wall . (r_b - r_g)), written as a density through the Tait
//    equation linearised at rho_g. English et al. (2022) extrapolated with the
//    SPH density gradient, rho_b = rho_g + (r_b - r_g) . grad rho; in an
//    impact that gradient is large, and a corner particle lies up to 7 dp
//    from its ghost node (mirrored through the corner): in the Lobovsky dam
//    break it gave corner densities of 1580 kg/m3 (330 rho g H), which threw
//    the impinging fluid off the corner.
// As for DBC, rho_b >= rho0: a wall never pulls fluid towards it (without
// this clamp, as in DualSPHysics' mDBC, the rebounding tongue pulled away
// from the wall under tension and the first peak at H/60 rose to 14.4 rho g H).
// 3. The pressure pair term of a fluid particle a and a wall particle b
//    (modified_dbc_pair_pressure_term, called by Interaction's fluid sums):
//    the wall density of steps 1-2 carries no memory of the flow and only
//    sees what its ghost node sees, unlike DBC's, which rises by continuity
//    as fluid comes near. Measured in the dam break overtopping a low
//    structure (tests/sph/test_sph_robustness.cpp, dp = H/30), every fluid
//    centre more than dp/2 inside a solid was one of two kinds:
//    - a lone particle or thin film still in tension from the jet's break-up
//      (rho_a 0.985 rho0, p_a = -4.3 kPa, no fluid neighbour) next to a wall
//      whose ghost nodes found only that particle (sum V W 0.1): rho_b was
//      clamped to rho0, p_b = 0, and the pair's P_a/rho_a^2 term alone pulled
//      it in at 190 m/s2 (with DBC, which clamps the same way, the pull is the
//      same but the wall density rises as the particle approaches);
//    - a jet hitting the wall at 1.7-3.3 m/s, where the ghost node, dp/2 to
//      2.5 dp in front of the wall and in a thin or partly filled support
//      (sum V W 0.3-0.7), gave rho_b 1.03-1.07 rho0 while the impinging
//      particle had 1.07-1.17 rho0: the wall pushed back with a fraction of
//      the fluid's own pressure, and the particle went through the first
//      layer (with a 0.075 m obstacle on through all three, 2.9 dp, where
//      the deeper layers' ghost nodes see nothing of it).
//    The wall rule, where the ghost node's fluid cannot support the
//    first-order interpolation of step 1 (its Shepard or dry fallback: the
//    first kind, and thin jets): the wall answers particle a with at least a's
//    own pressure carried to the wall particle by the wall condition of step 2
//    (Adami et al. 2012 eq. 27, anchored at a instead of at the ghost node:
//    the mirror-particle picture of a wall, in which the fluid beyond it
//    mirrors the fluid before it; Colagrossi & Landrini 2003, J. Comput.
//    Phys. 191; Marrone et al. 2011, Comput. Methods Appl. Mech. Engrg. 200,
//    whose fixed ghost particles mDBC's boundary particles are):
//      P_b = max(p_b, p_a + rho0 (g - a_wall) . (r_b - r_a)).
//    Where a is in tension the carried value is below p_b >= 0 and nothing
//    changes. Where the ghost node is resolved, p_b stands: applied there as
//    well, the rule held that dam break (deepest 0.41 dp) but, without
//    density diffusion, made the flat flume's waves unstable (164 particles
//    lost, ARMAE 2.8 at one wavelength, tests/coupling/test_flat_flume.cpp;
//    likely because the larger of two noisy pressures is biased up: a
//    one-sided stiffness that feeds the noise of the waves over the bed);
//    only for approaching pairs it held the dam break too but damped those
//    waves by 13-32 %.
//    Measured with the rule as it is: the flat flume unchanged (ARMAE
//    0.035/0.046/0.072 at 1/2/3 wavelengths against 0.036/0.045/0.070), the
//    dam break overtopping 17 particle-steps past dp/2, deepest 0.54 dp
//    (before 115, 0.71 dp): the jets that remain hit the right wall where
//    its ghost nodes are resolved (sum V W 0.45-0.59) but still read
//    1.03-1.05 rho0 against the jet's 1.06-1.10 rho0; with the obstacle
//    0.075 m high, the corner impact at resolved ghost nodes, unchanged
//    (4068 particle-steps, 2.9 dp). Not solved by the pressure: the
//    no-penetration correction of step 4 (below, with the functions) holds
//    both (0 particle-steps past dp/2, deepest 0.004 dp and 0.27 dp).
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
// `first_order` tells which it was.
template <class Kernel>
HOST_DEVICE real ghost_node_density(const Kernel& kernel, const ParticleView& p, const CellGridView& grid,
                                    position_t gx, position_t gz, real reference_density, bool& first_order) {
  const real support = kernel.support_radius();
  GhostNodeSums<Kernel> s{kernel, p, gx, gz, support * support};
  grid.for_each_neighbour(gx, gz, s);
  const real (&a)[3][3] = s.a;
  first_order = false;
  if (!(a[0][0] > real(0))) return reference_density;
  const real shepard = s.rhs[0] / a[0][0];
  // Cramer's rule for rho_g, the first unknown.
  const real c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
  const real c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
  const real c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
  const real det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
  if (std::fabs(det) < real(1e-3)) return shepard;
  first_order = true;
  const real* r = s.rhs;
  return (r[0] * c00 + a[0][1] * (a[1][2] * r[2] - r[1] * a[2][2]) + a[0][2] * (r[1] * a[2][1] - a[1][1] * r[2])) /
         det;
}

// The pressure step of the wall condition (step 2) from a point to another
// `dx`, `dz` (m) away: rho0 (g - a_wall) . (dx, dz), Pa; gravity (g_x, g_z)
// and the wall's acceleration (a_x, a_z) in m s-2.
HOST_DEVICE inline real wall_pressure_step(real reference_density, real gravity_x, real gravity_z,
                                           real wall_ax, real wall_az, real dx, real dz) {
  return reference_density * ((gravity_x - wall_ax) * dx + (gravity_z - wall_az) * dz);
}

// The density of boundary particle (bx, bz) whose ghost node is (gx, gz) and
// whose acceleration is (wall_ax, wall_az) (m s-2; 0 for a fixed wall);
// `ghost_resolved` (if given) is set to 1 where the ghost node's density was
// interpolated to first order (the pair rule of step 3 applies elsewhere).
template <class Kernel>
HOST_DEVICE real modified_dbc_density(const Kernel& kernel, const ParticleView& p, const CellGridView& grid,
                                      position_t bx, position_t bz, position_t gx, position_t gz, real wall_ax,
                                      real wall_az, const ModifiedDbcWall& wall,
                                      unsigned char* ghost_resolved = nullptr) {
  const real rho0 = wall.eos.reference_density;
  bool first_order = false;
  const real rho_g = ghost_node_density(kernel, p, grid, gx, gz, rho0, first_order);
  if (ghost_resolved) *ghost_resolved = first_order ? 1 : 0;
  // The pressure step rho0 (g - a_wall) . (r_b - r_g) as a density step (dp/drho = c^2 at rho_g).
  const real c = wall.eos.local_sound_speed(rho_g);
  const real step =
      wall_pressure_step(rho0, wall.gravity_x, wall.gravity_z, wall_ax, wall_az, real(bx - gx), real(bz - gz));
  return clamp_boundary_density(rho_g + step / (c * c), rho0);
}

// P_a/rho_a^2 + P_b/rho_b^2 of a fluid particle a and an mDBC wall particle b
// in the momentum equation (seed paper eq. 7), by the wall rule of step 3;
// `pressure_term_a` = p_a / rho_a^2 (the fluid sums hold it), `hydrostatic_step`
// = rho0 (g - a_wall) . (r_b - r_a), Pa (wall_pressure_step).
HOST_DEVICE inline real modified_dbc_pair_pressure_term(real pressure_a, real pressure_term_a, real pressure_b,
                                                        real inverse_density_b, real hydrostatic_step) {
  const real carried = pressure_a + hydrostatic_step;
  const real wall = carried > pressure_b ? carried : pressure_b;
  return pressure_term_a + wall * inverse_density_b * inverse_density_b;
}

// 4. No-penetration velocity correction (option `no_penetration`, mDBC
//    only; DualSPHysics 5.4's mDBC "NoPenetration": ComputeNoPenVel in
//    JSphCpu.cpp and its use in the Verlet/symplectic update; the wall's
//    impermeability u . n = u_wall . n, which the pressure of steps 1-3
//    imposes only as far as the ghost node reads the impact: it under-reads
//    the thin jets of the second kind above). A fluid particle a within
//    1.25 dp of a wall particle b of the layer next to the wall face (|n_b|
//    <= 2 dp, n_b = r_ghost - r_b, twice b's distance to the face; the corner
//    particle's diagonal included) and closer to that face than dp/4
//    (d = n . (r_a - r_b) - |n_b| / 2, n the unit normal), moving towards it
//    along a component k (dv_k n_k < 0, dv = v_a - v_b), gets
//      delta v_k = -f dv_k n_k^2,  f = min(2, 1 - 4 d / dp),
//    averaged over such b: f ramps from 0 at dp/4 in front of the face
//    through 1 at the face (the normal approach stopped) to 2 from dp/4
//    behind it (reflected). This is DualSPHysics' ramp, f = 3 - 4 max(r, 1/4)
//    with r the normal distance over |n_b| = dp, for a face at dp/2 from the
//    first layer; written with the distance to the face it also holds where
//    a structure's face is off the lattice (the first layer up to dp behind
//    it: the overtopping test's 0.075 m obstacle, whose top layer the
//    |n_b| < 1.75 dp of DualSPHysics leaves out). (DualSPHysics computes r as
//    |dr_k / n_k| with the unit normal, in metres, so that below 0.25 m,
//    every laboratory case, its f is 2 wherever it acts.) In the corrector
//    (apply_no_penetration) the corrected component replaces the integrated
//    one: v^{n+1}_k = v^n_k + delta v_k, x^{n+1}_k = x^n_k + dt v^{n+1}_k, as
//    DualSPHysics does.
struct NoPenetrationSums {
  real shift_x = 0, shift_z = 0;
  int count_x = 0, count_z = 0;

  HOST_DEVICE real velocity_x() const { return count_x > 0 ? shift_x / real(count_x) : real(0); }
  HOST_DEVICE real velocity_z() const { return count_z > 0 ? shift_z / real(count_z) : real(0); }
};

HOST_DEVICE inline void accumulate_no_penetration_component(real dv, real normal, real factor, real& shift,
                                                           int& count) {
  if (!(std::fabs(normal) > real(1e-3)) || !(dv * normal < real(0))) return;
  shift -= factor * dv * normal * normal;
  ++count;
}

// One fluid-wall pair: r_ab = (dx, dz), v_ab = (dvx, dvz), b's ghost vector
// n_b = (ghost_dx, ghost_dz), dp the particle spacing.
HOST_DEVICE inline void accumulate_no_penetration(real dx, real dz, real distance2, real dvx, real dvz,
                                                  real ghost_dx, real ghost_dz, real particle_spacing,
                                                  NoPenetrationSums& s) {
  const real dp = particle_spacing;
  if (!(distance2 < real(1.5625) * dp * dp)) return;  // 1.25 dp
  const real length = std::sqrt(ghost_dx * ghost_dx + ghost_dz * ghost_dz);
  if (!(length > real(0)) || !(length <= real(2.000001) * dp)) return;  // the layer next to the face
  const real nx = ghost_dx / length, nz = ghost_dz / length;
  const real face_distance = nx * dx + nz * dz - real(0.5) * length;
  if (!(face_distance < real(0.25) * dp)) return;
  const real ramp = real(1) - real(4) * face_distance / dp;
  const real factor = ramp < real(2) ? ramp : real(2);
  accumulate_no_penetration_component(dvx, nx, factor, s.shift_x, s.count_x);
  accumulate_no_penetration_component(dvz, nz, factor, s.shift_z, s.count_z);
}

// After the corrector of fluid particle i (`n` the state at t^n, `out` at
// t^{n+1}): the corrected components replace the integrated ones.
HOST_DEVICE inline void apply_no_penetration(int i, real dt, const ConstStateView& n, const real* dvx,
                                             const real* dvz, const StateView& out) {
  if (dvx[i] != real(0)) {
    out.vx[i] = n.vx[i] + dvx[i];
    out.x[i] = n.x[i] + dt * out.vx[i];
  }
  if (dvz[i] != real(0)) {
    out.vz[i] = n.vz[i] + dvz[i];
    out.z[i] = n.z[i] + dt * out.vz[i];
  }
}

}  // namespace hycoast::sph

// Relaxation (generation) zone: in a strip of the flume the fluid's horizontal
// velocity is relaxed toward a target field, the particle count staying fixed
// (Jacobsen, Fuhrman & Fredsoe 2012, waves2Foam; in DualSPHysics Altomare et
// al. 2018, Applied Ocean Research 81). The coupling uses it in front of the
// moving boundary (moving_boundary.hpp): the target is the boundary file's
// layer velocities, mean current included, which a closed MB cannot carry.
//
// Geometry: the zone runs from x_outer (weight 1: the MB's face at rest) to
// x_inner (weight 0: the hybridization point x_h, where the free SPH region
// begins smoothly). The weight is Jacobsen et al. (2012) eq. 6,
//   w(chi) = (exp(chi^3.5) - 1) / (exp(1) - 1),  chi = (x_inner - x) / (x_inner - x_outer),
// flat near x_inner (w = 0.054 at chi = 0.5), so the interior sees no kink.
// Fluid behind x_outer (the MB retreating) keeps weight 1 and the target of x_outer.
//
// Update (once per step, after the corrector): the exact solution over dt of
// du/dt = -(w / tau) (u - u_T) with u_T frozen over the step,
//   u <- u_T + (u - u_T) exp(-w dt / tau),
// which does not depend on the step size (Jacobsen's per-step blend
// u <- (1 - w) u + w u_T does: the SPH step is 10-100x shorter than a
// finite-volume one). Density, pressure and the vertical velocity are
// untouched: where the weight varies along x, the blend of the target with
// the free flow has a divergence that a vertical flow must carry, and the
// SPH pressure makes it; relaxing w as well (toward the file's) fights that
// flow. Measured (tests/coupling, a sheared mean current of +-0.04 m/s in
// the lab flume, W = d): relaxing u and w held the zone's mid-point mean at
// 25-40 % of the target, u alone at 88 % (tau = T/1000).
//
// Data flow: the target is evaluated on the host once per step as a table
// u_T(x_k, z_m) on nodes about dp apart, with the factor
// keep_k = exp(-w(x_k) dt / tau) per column of nodes (the one transcendental
// function, on the host only, so the CPU and CUDA results agree bit for
// bit); relax_velocity interpolates them bilinearly per particle, in the
// OpenMP loop (solver.cpp) and the CUDA kernel (cuda_solver.cu) alike.
#pragma once

#include <cmath>

#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/precision.hpp"

namespace hycoast::sph {

// Where the target table's nodes lie and how strong the relaxation is.
struct RelaxationGeometry {
  double x_outer = 0, x_inner = 0;  // m: weight 1 at x_outer, 0 at x_inner (x_outer < x_inner)
  int nx = 0, nz = 0;               // nodes x_outer + k dx (k < nx, the last at x_inner), z0 + m dz; both >= 2
  double z0 = 0, dz = 0;            // m
  double time_scale = 0;            // tau, s: the relaxation time where the weight is 1
  double dx() const { return (x_inner - x_outer) / (nx - 1); }
};

// Jacobsen et al. (2012) eq. 6 as the weight of the target: 1 at chi = 1
// (x_outer), 0 at chi = 0 (x_inner); chi clamped to [0, 1]. Host only (the
// table's keep factors).
inline double relaxation_weight(double chi) {
  const double c = chi < 0.0 ? 0.0 : (chi > 1.0 ? 1.0 : chi);
  return (std::exp(std::pow(c, 3.5)) - 1.0) / (std::exp(1.0) - 1.0);
}

// The velocity field a zone relaxes toward (the coupling: the boundary file,
// moving_boundary.hpp). Evaluated on the host once per step.
class RelaxationTarget {
 public:
  virtual ~RelaxationTarget() = default;
  virtual const RelaxationGeometry& geometry() const = 0;
  // Target horizontal velocities at the nodes at SPH time t: u[m * nx + k].
  virtual void evaluate(double t, double* u) const = 0;
};

// This step's table (host or device pointers, as the caller's loop runs).
struct RelaxationTable {
  double x_outer = 0, x_inner = 0, inverse_dx = 0, z0 = 0, inverse_dz = 0;
  int nx = 0, nz = 0;
  const double* u = nullptr;     // nz * nx, u_T(x_k, z_m) at [m * nx + k]
  const double* keep = nullptr;  // nx: exp(-w(x_k) dt / tau)
};

// The horizontal velocity of a fluid particle at (x, z) after this step's
// relaxation: nothing at or beyond x_inner; otherwise u <- u_T + (u - u_T)
// keep with u_T bilinear in the table (clamped at its edges: behind x_outer, above
// the top or below the lowest node) and keep linear in x.
HOST_DEVICE inline void relax_velocity(const RelaxationTable& t, position_t x, position_t z, real& vx) {
  if (!(x < t.x_inner)) return;
  double sx = (x - t.x_outer) * t.inverse_dx;
  if (sx < 0.0) sx = 0.0;
  int k = static_cast<int>(sx);
  if (k > t.nx - 2) k = t.nx - 2;
  const double ax = sx - k;
  double sz = (z - t.z0) * t.inverse_dz;
  if (sz < 0.0) sz = 0.0;
  if (sz > t.nz - 1) sz = t.nz - 1;
  int m = static_cast<int>(sz);
  if (m > t.nz - 2) m = t.nz - 2;
  const double az = sz - m;
  const int i00 = m * t.nx + k, i01 = i00 + 1, i10 = i00 + t.nx, i11 = i10 + 1;
  const double u_target = (1.0 - az) * ((1.0 - ax) * t.u[i00] + ax * t.u[i01]) +
                          az * ((1.0 - ax) * t.u[i10] + ax * t.u[i11]);
  const double keep = (1.0 - ax) * t.keep[k] + ax * t.keep[k + 1];
  vx = real(u_target + (double(vx) - u_target) * keep);
}

}  // namespace hycoast::sph

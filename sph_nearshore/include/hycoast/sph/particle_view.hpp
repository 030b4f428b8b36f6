// Raw structure-of-arrays views that the per-particle physics reads and
// writes: plain pointers, so the same functions run in OpenMP loops and CUDA
// kernels. Boundary particles occupy [0, boundary_count), fluid particles
// [boundary_count, count); all particles carry the same mass rho0 dp^2.
#pragma once

#include "hycoast/sph/host_device.hpp"
#include "hycoast/sph/precision.hpp"

namespace hycoast::sph {

struct ParticleView {
  int count = 0;
  int boundary_count = 0;
  real mass = 0;  // kg per metre of width (2D): rho0 dp^2
  const position_t* x = nullptr;
  const position_t* z = nullptr;
  const real* vx = nullptr;
  const real* vz = nullptr;
  const real* density = nullptr;
  const real* pressure = nullptr;
  // mDBC only (size boundary_count): 1 where the wall particle's ghost node
  // was interpolated to first order (modified_dbc.hpp), 0 where it was not.
  const unsigned char* ghost_resolved = nullptr;
  // mDBC only (size boundary_count): the wall particle's acceleration, m s-2
  // (its body's PrescribedMotion::acceleration; 0 for fixed walls).
  const real* wall_ax = nullptr;
  const real* wall_az = nullptr;
  // mDBC only (size boundary_count): the ghost vector r_ghost - r_b (Scene::ghost_dx, ghost_dz), m.
  const double* ghost_dx = nullptr;
  const double* ghost_dz = nullptr;

  HOST_DEVICE bool is_fluid(int i) const { return i >= boundary_count; }
};

// Time derivatives produced by one interaction pass.
struct DerivativeView {
  real* ax = nullptr;        // m s-2, gravity included
  real* az = nullptr;
  real* drho = nullptr;      // kg m-3 s-1
  real* viscous_rate = nullptr;  // max_b |h v_ab . r_ab / (r_ab^2 + eta^2)|, s-1 (time step)
  int* neighbour_count = nullptr;  // pairs inside the support, for the interaction rate
  // mDBC with no_penetration only: the fluid's velocity correction of
  // modified_dbc.hpp step 4 (m s-1; 0 where none), applied by the corrector.
  real* no_penetration_vx = nullptr;
  real* no_penetration_vz = nullptr;
};

}  // namespace hycoast::sph

// The multi-layer non-hydrostatic shallow-water solver of a flume (x-z plane):
// SWASH-like (Zijlema, Stelling & Smit 2011) with K terrain-following layers and
// the non-hydrostatic pressure on the layer interfaces in the Keller-box
// arrangement (Zijlema & Stelling 2005, 2008).
//
// Grid: N cells of width dx; surface elevation eta, vertical velocity w and
// non-hydrostatic pressure q at cell centres (w, q on the K+1 interfaces,
// q = 0 at the surface); layer velocities u at the N+1 faces. Layer k occupies
// sigma-hat in [s_k, s_{k+1}] of the local depth h = eta - z_bed.
//
// One time step (t -> t + dt):
//  1. face depths upwinded from eta^n (Stelling & Duinmeijer 2003);
//  2. hydrostatic predictor u* of every layer: momentum-conservative advection,
//     surface gradient g deta^n/dx, eddy viscosity, implicit bottom friction;
//  3. wave boundary velocities from the incident signal (Riemann invariant);
//  4. non-hydrostatic projection: the pressures q^{n+1} that make u^{n+1} and
//     w^{n+1} satisfy continuity in every layer, by a direct block-tridiagonal
//     solve; u and w corrected;
//  5. eta^{n+1} from the depth-integrated flux divergence (mass conserved to
//     round-off), sponge relaxation, breaking flags (hydrostatic front).
// The effects a case enables are template parameters of the step, so that the
// disabled ones compile away; the layer count is one of the pressure solver's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hycoast/propagator/model_setup.hpp"

namespace hycoast::waves {
class IncidentSignal;
class LayerVelocities;
}

namespace hycoast::propagator {

class Solver {
 public:
  // `signal` drives the weakly reflective wave boundary (may be null: no
  // incoming waves, the boundary then only absorbs); it must outlive the solver.
  Solver(const ModelSetup& setup, const waves::IncidentSignal* signal);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // Initial state (default: still water, wet where the bed is below z = 0).
  // eta per cell; u per face and layer (face-major, u[j*K + k]); w per cell and
  // interface (w[i*(K+1) + k']); empty u or w means zero.
  void set_state(const std::vector<double>& eta, const std::vector<double>& u,
                 const std::vector<double>& w);

  // Advances one adaptive step, at most `max_step` long; returns the step taken.
  // Throws NumericalError when the state stops being finite.
  double step(double max_step);

  // --- read access -------------------------------------------------------
  int cell_count() const { return cells_; }
  int layer_count() const { return layers_; }
  double cell_size() const { return dx_; }
  double time() const { return time_; }
  long step_count() const { return steps_; }
  double last_courant() const { return last_courant_; }
  double cell_x(int i) const { return (i + 0.5) * dx_; }
  double face_x(int j) const { return j * dx_; }
  double bed(int i) const { return bed_[i]; }              // z of the bed at cell i
  double eta(int i) const { return eta_[i]; }
  double depth(int i) const;                                 // eta - bed, >= 0
  double u(int face, int layer) const { return u_[face * layers_ + layer]; }
  double w(int cell, int interface) const { return w_[cell * (layers_ + 1) + interface]; }
  double q(int cell, int interface) const { return q_[cell * (layers_ + 1) + interface]; }
  bool breaking(int cell) const { return breaking_[cell] != 0; }
  double depth_averaged_u(int face) const;
  const std::vector<double>& layer_fractions() const { return fraction_; }
  // sigma-hat of interface k' (0 at the bed, 1 at the surface).
  double interface_sigma(int k) const { return sigma_hat_[k]; }
  // Water volume per unit width (m2): sum of h dx.
  double volume() const;
  const ModelSetup& setup() const { return setup_; }
  // "non-hydrostatic, friction (manning), breaking, ..." as the summary lists it.
  std::string active_effects() const;

 private:
  template <class Effects>
  void advance(double dt);
  template <class Effects>
  void predict_momentum(double dt);
  void set_wave_boundary(double t_new);
  template <int Layers>
  void project_pressure(double dt);
  void diagnose_vertical_velocity();
  template <class Effects>
  void update_surface(double dt);
  void apply_sponge(double dt);
  void update_breaking(double dt);
  double choose_time_step(double max_step);
  void update_depths();
  void update_face_depths();  // face_depth_ from eta (SD03 upwinding)
  double interface_z(int cell, int interface) const {
    return bed_[cell] + depth_[cell] * sigma_hat_[interface];
  }
  double layer_thickness(int cell, int layer) const { return fraction_[layer] * depth_[cell]; }
  // sum over layers of the depth-weighted velocity at a face (m s-1).
  double face_mean_velocity(int face) const;

  ModelSetup setup_;
  const waves::IncidentSignal* signal_;
  std::unique_ptr<waves::LayerVelocities> incident_layers_;  // layer means of the signal's u
  std::vector<double> incident_u_;                           // [layer] at the boundary
  int cells_ = 0, layers_ = 0;
  double dx_ = 0.0, gravity_ = 9.81;
  std::vector<double> fraction_, sigma_hat_, sigma_centre_;
  std::vector<double> bed_;       // [cell] z of the bed
  std::vector<double> eta_, eta_old_, depth_;  // [cell]
  std::vector<double> face_depth_, previous_face_depth_;  // [face] upwinded h (this, last step)
  std::vector<double> u_;         // [face][layer]
  std::vector<double> w_, q_;     // [cell][interface]
  std::vector<double> omega_;     // [cell][interface] relative vertical velocity (advection)
  std::vector<char> breaking_, breaking_old_;  // [cell] this and the last step
  std::vector<double> sponge_rate_cell_, sponge_rate_face_;  // sigma(x), 0 outside the sponge
  // scratch of one step
  std::vector<double> u_new_;                 // [face][layer]
  std::vector<double> opened_face_;           // [layer] start of a face that opens
  std::vector<double> layer_flux_;            // [face][layer] f_k h_face u
  std::vector<double> centre_flux_, centre_momentum_;  // [cell][layer] SD03 q-bar, q-bar u*
  std::vector<double> interface_slope_;       // [face][interface] dz/dx of the interfaces
  std::vector<double> face_coupling_;         // [face][layer][4] du/dq of the projection
  std::vector<double> pressure_scratch_;      // Keller-box recursion of the assembly
  double time_ = 0.0, dt_ = 0.0, last_courant_ = 0.0;
  long steps_ = 0;
  void (Solver::*advance_)(double) = nullptr;
  void (Solver::*project_)(double) = nullptr;
  struct Dispatch;
  struct PressureStorage;
  template <int Layers>
  struct PressureSystem;
  std::unique_ptr<PressureStorage> pressure_;
};

}  // namespace hycoast::propagator

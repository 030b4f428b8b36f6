#include "hycoast/propagator/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>

#include "hycoast/input_error.hpp"
#include "hycoast/propagator/block_tridiagonal.hpp"
#include "hycoast/propagator/physics.hpp"
#include "hycoast/waves/incident_signal.hpp"

namespace hycoast::propagator {

namespace {

// The effects a case switches on, as compile-time flags of the time step.
template <bool NonHydrostatic, bool Breaking, bool WettingDrying, bool Friction, bool Viscosity>
struct Effects {
  static constexpr bool nonhydrostatic = NonHydrostatic;
  static constexpr bool breaking = Breaking;
  static constexpr bool wetting_drying = WettingDrying;
  static constexpr bool friction = Friction;
  static constexpr bool viscosity = Viscosity;
};

// Largest layer count with a fixed-size pressure solver; more layers use dynamic blocks.
constexpr int kMaxFixedLayers = 8;

}  // namespace

struct Solver::PressureStorage {
  virtual ~PressureStorage() = default;
};

template <int Layers>
struct Solver::PressureSystem final : Solver::PressureStorage {
  BlockTridiagonal<Layers> matrix;
};

// Picks the instantiation of the step for the effects a case enables.
struct Solver::Dispatch {
  using Advance = void (Solver::*)(double);
  template <std::size_t... I>
  static constexpr std::array<Advance, sizeof...(I)> table(std::index_sequence<I...>) {
    // Breaking needs the non-hydrostatic pressure (it switches it off locally),
    // so the breaking-without-pressure slots reuse the plain instantiation.
    return {&Solver::advance<Effects<(I & 1u) != 0, (I & 1u) != 0 && (I & 2u) != 0, (I & 4u) != 0,
                                     (I & 8u) != 0, (I & 16u) != 0>>...};
  }
  static Advance advance(const PhysicsSettings& p) {
    static constexpr auto all = table(std::make_index_sequence<32>{});
    const std::size_t index = (p.nonhydrostatic ? 1u : 0u) |
                              (p.nonhydrostatic && p.breaking ? 2u : 0u) |
                              (p.wetting_drying ? 4u : 0u) |
                              (p.friction != FrictionLaw::none ? 8u : 0u) |
                              (p.viscosity != ViscosityModel::none ? 16u : 0u);
    return all[index];
  }
  template <int Layers>
  static void make_pressure(Solver& s) {
    auto system = std::make_unique<PressureSystem<Layers>>();
    system->matrix.resize(s.cells_, s.layers_);
    s.pressure_ = std::move(system);
    s.project_ = &Solver::project_pressure<Layers>;
  }
  template <int... K>
  static void pressure_for(Solver& s, std::integer_sequence<int, K...>) {
    const bool fixed = ((s.layers_ == K + 1 ? (make_pressure<K + 1>(s), true) : false) || ...);
    if (!fixed) make_pressure<0>(s);  // any layer count, sized at run time
  }
};

// ---------------------------------------------------------------------------
Solver::Solver(const ModelSetup& setup, const waves::IncidentSignal* signal)
    : setup_(setup), signal_(signal) {
  if (!(setup.cell_size > 0.0) || !(setup.length >= 2.0 * setup.cell_size)) {
    throw InputError(input_message("model setup", "domain", "length >= 2 cells of size > 0"));
  }
  if (setup.layer_fractions.empty()) {
    throw InputError(input_message("model setup", "layers", "at least one layer"));
  }
  cells_ = static_cast<int>(std::lround(setup.length / setup.cell_size));
  dx_ = setup.length / cells_;
  layers_ = static_cast<int>(setup.layer_fractions.size());
  gravity_ = setup.physics.gravity;
  const int K = layers_, N = cells_;

  double total = 0.0;
  for (double f : setup.layer_fractions) total += f;
  fraction_.resize(K);
  sigma_hat_.assign(K + 1, 0.0);
  sigma_centre_.resize(K);
  for (int k = 0; k < K; ++k) {
    fraction_[k] = setup.layer_fractions[k] / total;
    sigma_hat_[k + 1] = sigma_hat_[k] + fraction_[k];
    sigma_centre_[k] = sigma_hat_[k] + 0.5 * fraction_[k];
  }
  sigma_hat_[K] = 1.0;

  bed_.resize(N);
  for (int i = 0; i < N; ++i) bed_[i] = setup.bathymetry.bed_at(cell_x(i));
  if (!setup.physics.wetting_drying) {
    for (int i = 0; i < N; ++i) {
      if (bed_[i] > -setup.physics.dry_depth) {
        std::ostringstream m;
        m << "a wet bed everywhere (the bed reaches z = " << bed_[i] << " m at x = " << cell_x(i)
          << " m); switch physics.wetting_drying on for a beach";
        throw InputError(input_message("model setup", "bathymetry", m.str()));
      }
    }
  }
  if (setup.wave_boundary == WaveBoundary::weakly_reflective && bed_[0] > -setup.physics.dry_depth) {
    throw InputError(input_message("model setup", "bathymetry",
                                   "water at the wave boundary x = 0 (bed below z = 0)"));
  }

  eta_.resize(N);
  for (int i = 0; i < N; ++i) eta_[i] = std::max(0.0, bed_[i]);
  eta_old_ = eta_;
  depth_.assign(N, 0.0);
  face_depth_.assign(N + 1, 0.0);
  previous_face_depth_.assign(N + 1, 0.0);
  opened_face_.assign(K, 0.0);
  u_.assign((N + 1) * K, 0.0);
  u_new_ = u_;
  layer_flux_ = u_;
  centre_flux_.assign(N * K, 0.0);
  centre_momentum_.assign(N * K, 0.0);
  w_.assign(N * (K + 1), 0.0);
  q_.assign(N * (K + 1), 0.0);
  omega_.assign(N * (K + 1), 0.0);
  interface_slope_.assign((N + 1) * (K + 1), 0.0);
  face_coupling_.assign((N + 1) * K * 4, 0.0);
  breaking_.assign(N, 0);

  sponge_rate_cell_.assign(N, 0.0);
  sponge_rate_face_.assign(N + 1, 0.0);
  if (setup.end_boundary == EndBoundary::sponge) {
    const double width = setup.sponge_width;
    if (!(width > 0.0) || width >= setup.length) {
      throw InputError(input_message("model setup", "boundary.sponge_width",
                                     "a sponge width in (0, domain length)"));
    }
    const double start = setup.length - width;
    const double still_depth = std::max(-setup.bathymetry.bed_at(start), setup.physics.dry_depth);
    const double rate = sponge_max_rate(width, still_depth, gravity_);
    for (int i = 0; i < N; ++i) {
      if (cell_x(i) > start) sponge_rate_cell_[i] = sponge_rate((cell_x(i) - start) / width, rate);
    }
    for (int j = 0; j <= N; ++j) {
      if (face_x(j) > start) sponge_rate_face_[j] = sponge_rate((face_x(j) - start) / width, rate);
    }
  }

  if (signal_ && setup.wave_boundary == WaveBoundary::weakly_reflective) {
    std::vector<double> sigma(K + 1);
    for (int k = 0; k <= K; ++k) sigma[k] = sigma_hat_[k] - 1.0;
    sigma[0] = -1.0;
    sigma[K] = 0.0;
    incident_layers_ = signal_->layer_velocities(sigma);
    incident_u_.assign(K, 0.0);
  }
  advance_ = Dispatch::advance(setup.physics);
  if (setup.physics.nonhydrostatic) {
    Dispatch::pressure_for(*this, std::make_integer_sequence<int, kMaxFixedLayers>{});
  }
  update_depths();
  update_face_depths();
}

Solver::~Solver() = default;

void Solver::set_state(const std::vector<double>& eta, const std::vector<double>& u,
                       const std::vector<double>& w) {
  const int K = layers_, N = cells_;
  if (static_cast<int>(eta.size()) != N || (!u.empty() && static_cast<int>(u.size()) != (N + 1) * K) ||
      (!w.empty() && static_cast<int>(w.size()) != N * (K + 1))) {
    throw std::invalid_argument("Solver::set_state: array sizes do not match the grid");
  }
  for (int i = 0; i < N; ++i) eta_[i] = std::max(eta[i], bed_[i]);
  eta_old_ = eta_;
  if (u.empty()) std::fill(u_.begin(), u_.end(), 0.0); else u_ = u;
  if (w.empty()) std::fill(w_.begin(), w_.end(), 0.0); else w_ = w;
  update_depths();
  update_face_depths();
}

double Solver::depth(int i) const { return std::max(eta_[i] - bed_[i], 0.0); }

double Solver::face_mean_velocity(int face) const {
  double sum = 0.0;
  for (int k = 0; k < layers_; ++k) sum += fraction_[k] * u_[face * layers_ + k];
  return sum;
}
double Solver::depth_averaged_u(int face) const { return face_mean_velocity(face); }

double Solver::volume() const {
  double sum = 0.0;
  for (int i = 0; i < cells_; ++i) sum += depth(i);
  return sum * dx_;
}

std::string Solver::active_effects() const {
  const PhysicsSettings& p = setup_.physics;
  std::vector<std::string> on;
  on.push_back(p.nonhydrostatic ? "non-hydrostatic (Keller-box)" : "hydrostatic");
  if (p.friction == FrictionLaw::manning) on.push_back("friction (Manning)");
  if (p.friction == FrictionLaw::chezy) on.push_back("friction (Chezy)");
  if (p.nonhydrostatic && p.breaking) on.push_back("breaking (HFA)");
  if (p.viscosity == ViscosityModel::constant) on.push_back("viscosity (constant)");
  if (p.viscosity == ViscosityModel::smagorinsky) on.push_back("viscosity (Smagorinsky)");
  if (setup_.end_boundary == EndBoundary::sponge) on.push_back("sponge");
  if (p.wetting_drying) on.push_back("wetting/drying");
  std::string text;
  for (const auto& s : on) text += (text.empty() ? "" : ", ") + s;
  return text;
}

void Solver::update_face_depths() {
  const int N = cells_;
  face_depth_[0] = setup_.wave_boundary == WaveBoundary::weakly_reflective ? depth_[0] : 0.0;
  face_depth_[N] = 0.0;
  for (int j = 1; j < N; ++j) {
    face_depth_[j] = upwind_face_depth(eta_[j - 1], eta_[j], bed_[j - 1], bed_[j], face_mean_velocity(j));
  }
}

void Solver::update_depths() {
  for (int i = 0; i < cells_; ++i) depth_[i] = std::max(eta_[i] - bed_[i], 0.0);
}

double Solver::choose_time_step(double max_step) {
  double speed = 0.0;
  for (int i = 0; i < cells_; ++i) {
    double umax = 0.0;
    for (int k = 0; k < layers_; ++k) {
      umax = std::max({umax, std::abs(u_[i * layers_ + k]), std::abs(u_[(i + 1) * layers_ + k])});
    }
    speed = std::max(speed, std::sqrt(gravity_ * depth_[i]) + umax);
  }
  if (!(speed > 0.0)) speed = std::sqrt(gravity_ * setup_.physics.dry_depth);
  const TimeSettings& ts = setup_.time;
  // A new step aims three quarters into the allowed range: long steps, with
  // room for the flow to speed up before the step must shrink again.
  const double target = ts.courant_min + 0.75 * (ts.courant_max - ts.courant_min);
  const double courant = speed * dt_ / dx_;
  if (dt_ <= 0.0 || courant > ts.courant_max || courant < ts.courant_min) {
    dt_ = target * dx_ / speed;
  }
  dt_ = std::min(dt_, ts.max_step);
  const double dt = std::min(dt_, max_step);
  last_courant_ = speed * dt / dx_;
  return dt;
}

double Solver::step(double max_step) {
  const double dt = choose_time_step(max_step);
  (this->*advance_)(dt);
  time_ += dt;
  ++steps_;
  return dt;
}

// ---------------------------------------------------------------------------
template <class E>
void Solver::advance(double dt) {
  predict_momentum<E>(dt);
  set_wave_boundary(time_ + dt);
  if constexpr (E::nonhydrostatic) (this->*project_)(dt);
  diagnose_vertical_velocity();
  update_surface<E>(dt);
  if (setup_.end_boundary == EndBoundary::sponge) apply_sponge(dt);
  if constexpr (E::breaking) update_breaking(dt);
  update_depths();
}

template <class E>
void Solver::predict_momentum(double dt) {
  const int K = layers_, N = cells_;
  const double g = gravity_, inv_dx = 1.0 / dx_;
  const PhysicsSettings& p = setup_.physics;
  const double dry = p.dry_depth;

  // 1. Face depths upwinded from eta^n (SD03), layer fluxes f_k h_face u_k.
  previous_face_depth_.swap(face_depth_);
  update_face_depths();
  for (int j = 0; j <= N; ++j) {
    for (int k = 0; k < K; ++k) layer_flux_[j * K + k] = fraction_[k] * face_depth_[j] * u_[j * K + k];
  }
  // 2. Cell-centred discharge q-bar and the upwinded velocity it carries (SD03 eq. 17).
  for (int i = 0; i < N; ++i) {
    for (int k = 0; k < K; ++k) {
      const double qbar = 0.5 * (layer_flux_[i * K + k] + layer_flux_[(i + 1) * K + k]);
      const double carried = qbar >= 0.0 ? u_[i * K + k] : u_[(i + 1) * K + k];
      centre_flux_[i * K + k] = qbar;
      centre_momentum_[i * K + k] = qbar * carried;
    }
  }
  // 3. Relative vertical velocity through the sigma interfaces from layer
  //    continuity: omega_{k+1} = omega_k - d(h_k u_k)/dx + f_k d(h U)/dx.
  if (K > 1) {
    for (int i = 0; i < N; ++i) {
      double total = 0.0;
      for (int k = 0; k < K; ++k) total += layer_flux_[(i + 1) * K + k] - layer_flux_[i * K + k];
      double* omega = &omega_[i * (K + 1)];
      omega[0] = 0.0;
      for (int k = 0; k < K; ++k) {
        omega[k + 1] = omega[k] -
                       (layer_flux_[(i + 1) * K + k] - layer_flux_[i * K + k] - fraction_[k] * total) * inv_dx;
      }
      omega[K] = 0.0;
    }
  }

  // 4. Hydrostatic predictor on the interior faces.
  std::fill(u_new_.begin(), u_new_.begin() + K, 0.0);
  std::fill(u_new_.begin() + N * K, u_new_.end(), 0.0);
  for (int j = 1; j < N; ++j) {
    double* un = &u_new_[j * K];
    if (face_depth_[j] <= dry) {
      for (int k = 0; k < K; ++k) un[k] = 0.0;
      continue;
    }
    const double* uo = &u_[j * K];
    // A face that opens this step (a front running onto a dry cell) holds the
    // water arriving from upstream: it starts from the upstream face's
    // velocities, not from the rest of the dry face.
    if (previous_face_depth_[j] <= dry) {
      const int from = eta_[j - 1] >= eta_[j] ? j - 1 : j + 1;
      std::copy(&u_[from * K], &u_[from * K] + K, opened_face_.begin());
      uo = opened_face_.data();
    }
    const double mean_depth = 0.5 * (depth_[j - 1] + depth_[j]);
    const double surface_gradient = g * (eta_[j] - eta_[j - 1]) * inv_dx;
    for (int k = 0; k < K; ++k) {
      double acceleration = surface_gradient;
      double advected = uo[k];
      const double thickness = fraction_[k] * mean_depth;
      if (thickness > dry) {
        // Momentum-conservative horizontal advection (SD03 eq. 16), in its
        // flux form h^{n+1} u^{n+1} = h^n u^n - dt d(q-bar u*)/dx: with the
        // layer thickness at the face after the step, h^{n+1} = h^n - dt
        // d(q-bar)/dx, in the denominator, the new velocity is a weighted mean
        // of the old one and the velocities carried in, so a front running onto
        // a dry bed never overshoots what flows into it.
        const int r = j * K + k, l = (j - 1) * K + k;
        const double thickness_new = thickness - dt * (centre_flux_[r] - centre_flux_[l]) * inv_dx;
        if (thickness_new > dry) {
          advected = uo[k] - dt *
                                 (centre_momentum_[r] - centre_momentum_[l] -
                                  uo[k] * (centre_flux_[r] - centre_flux_[l])) *
                                 inv_dx / thickness_new;
        }
        if (K > 1) {
          // Vertical advection through the interfaces, upwinded:
          // (1/h_k)[omega_{k+1}(u_{k+1/2} - u_k) - omega_k (u_{k-1/2} - u_k)]
          const double omega_top = 0.5 * (omega_[(j - 1) * (K + 1) + k + 1] + omega_[j * (K + 1) + k + 1]);
          const double omega_bottom = 0.5 * (omega_[(j - 1) * (K + 1) + k] + omega_[j * (K + 1) + k]);
          double vertical = 0.0;
          if (k + 1 < K && omega_top < 0.0) vertical += omega_top * (uo[k + 1] - uo[k]);
          if (k > 0 && omega_bottom > 0.0) vertical -= omega_bottom * (uo[k - 1] - uo[k]);
          acceleration += vertical / thickness;
        }
      }
      if constexpr (E::viscosity) {
        // (1/h) d/dx (h nu du/dx) per layer (ZSS11 eq. 2), nu at the cells.
        const double left_gradient = (uo[k] - u_[(j - 1) * K + k]) * inv_dx;
        const double right_gradient = (u_[(j + 1) * K + k] - uo[k]) * inv_dx;
        double nu_left = p.eddy_viscosity, nu_right = p.eddy_viscosity;
        if (p.viscosity == ViscosityModel::smagorinsky) {
          nu_left = smagorinsky_viscosity(p.smagorinsky_constant, dx_, left_gradient);
          nu_right = smagorinsky_viscosity(p.smagorinsky_constant, dx_, right_gradient);
        }
        acceleration -= (depth_[j] * nu_right * right_gradient - depth_[j - 1] * nu_left * left_gradient) *
                        inv_dx / mean_depth;
      }
      un[k] = advected - dt * acceleration;
    }
    if constexpr (E::friction) {
      double mean = 0.0;
      for (int k = 0; k < K; ++k) mean += fraction_[k] * un[k];
      const double h = face_depth_[j];
      const double cf = p.friction == FrictionLaw::manning ? manning_friction_coefficient(g, p.manning_n, h)
                                                           : chezy_friction_coefficient(g, p.chezy);
      for (int k = 0; k < K; ++k) un[k] = apply_friction(un[k], mean, cf, h, dt);
    }
  }
  u_.swap(u_new_);
  // Slopes of the layer interfaces at the faces (at t^n), for the terms
  // u dz/dx of layer continuity; zero at the boundary faces (flat bed there).
  for (int j = 1; j < N; ++j) {
    for (int k = 0; k <= K; ++k) {
      interface_slope_[j * (K + 1) + k] = (interface_z(j, k) - interface_z(j - 1, k)) * inv_dx;
    }
  }
}

void Solver::set_wave_boundary(double t_new) {
  const int K = layers_;
  if (setup_.wave_boundary == WaveBoundary::wall) {
    for (int k = 0; k < K; ++k) u_[k] = 0.0;
    return;
  }
  const double still_depth = -bed_[0];
  const double incident_eta = signal_ ? signal_->elevation(t_new) : 0.0;
  // Layer means of the signal's velocity profile over the incident water
  // column [-d, eta_in] (the signal library integrates its own theory).
  if (incident_layers_) incident_layers_->evaluate(t_new, incident_u_.data());
  for (int k = 0; k < K; ++k) {
    const double incident_u = incident_layers_ ? incident_u_[k] : 0.0;
    u_[k] = weakly_reflective_velocity(incident_u, incident_eta, eta_[0], gravity_, still_depth);
  }
}

// Non-hydrostatic projection. Unknowns: q_{i,k'} on the interfaces k' = 0..K-1
// of every active cell (q_K = 0 at the surface). With u* the predictor,
//   horizontal (ZSS11 eq. 2 in layer form, Keller-box pressure Q_k = (q_k + q_{k+1})/2):
//     u_k = u*_k - dt [dQ_k/dx - (q_{k+1} - q_k)/h_k dz_{c,k}/dx]
//   vertical (Keller box, Zijlema & Stelling 2008 eq. 8 per layer):
//     (w_{k+1} - w^n_{k+1}) + (w_k - w^n_k) = 2 dt (q_k - q_{k+1}) / h_k,
//     w_0 = u_0 dz_b/dx at the bed
//   layer continuity (the exact layer integral of du/dx + dw/dz = 0):
//     d(h_k u_k)/dx + w_{k+1} - w_k - u_{k+1/2} dz_{k+1}/dx + u_{k-1/2} dz_k/dx = 0.
// Eliminating u and w leaves K equations per cell in the pressures of the cell
// and its two neighbours: a block-tridiagonal system, solved directly.
template <int Layers>
void Solver::project_pressure(double dt) {
  auto& matrix = static_cast<PressureSystem<Layers>&>(*pressure_).matrix;
  const int K = layers_, N = cells_;
  const double c = dt / dx_, inv_dx = 1.0 / dx_;
  const double dry = setup_.physics.dry_depth;

  auto active = [&](int i) { return depth_[i] > dry && !breaking_[i]; };
  // du_k/dq at each coupled face j: [q_{j-1,k}, q_{j-1,k+1}, q_{j,k}, q_{j,k+1}].
  for (int j = 0; j <= N; ++j) {
    double* a = &face_coupling_[j * K * 4];
    const bool coupled = j > 0 && j < N && face_depth_[j] > dry;
    for (int k = 0; k < K; ++k, a += 4) {
      if (!coupled) {
        a[0] = a[1] = a[2] = a[3] = 0.0;
        continue;
      }
      const double mean_depth = 0.5 * (depth_[j - 1] + depth_[j]);
      const double thickness = fraction_[k] * std::max(mean_depth, face_depth_[j]);
      const double centre_rise = (bed_[j] + depth_[j] * sigma_centre_[k]) -
                                 (bed_[j - 1] + depth_[j - 1] * sigma_centre_[k]);
      const double s = centre_rise / thickness;
      a[0] = 0.5 * c * (1.0 - s);
      a[1] = 0.5 * c * (1.0 + s);
      a[2] = -0.5 * c * (1.0 + s);
      a[3] = -0.5 * c * (1.0 - s);
      if (k + 1 == K) a[1] = a[3] = 0.0;  // q_K = 0
    }
  }

  // Each continuity equation is written straight into its block row: slot 0
  // couples to cell i-1 (lower), 1 to cell i (diagonal), 2 to cell i+1 (upper).
  // The bed velocity w_0 = M_0 and the Keller-box recursion
  //   W_{k+1} = (w^n_{k+1} + w^n_k) - W_k + r_k (q_k - q_{k+1}),  r_k = 2 dt / h_k,
  // give W_k = c_k + s_k M_0 + sum_m v_{k,m} q_{i,m} with s_k = (-1)^k.
  std::vector<double>& recursion = pressure_scratch_;
  recursion.assign(2 * K, 0.0);
  double* v_now = recursion.data();   // v_k
  double* v_next = v_now + K;         // v_{k+1}
  for (int i = 0; i < N; ++i) {
    if (!active(i)) {
      matrix.set_active(i, false);
      continue;
    }
    matrix.set_active(i, true);
    double* slot[3] = {matrix.lower(i), matrix.diagonal(i), matrix.upper(i)};
    for (double* block : slot) std::fill(block, block + K * K, 0.0);
    double* rhs = matrix.rhs(i);
    int row = 0;
    double constant = 0.0;
    // Block entry (row, column), in the matrix's own layout.
    auto at = [&](int column) { return BlockTridiagonal<Layers>::entry(row, column, K); };
    // weight * u_k at face `face` (i or i+1) into the current row.
    auto add_velocity = [&](int face, int k, double weight) {
      constant += weight * u_[face * K + k];
      const double* a = &face_coupling_[(face * K + k) * 4];
      const int side = face - i;  // 0: left face (cells i-1, i), 1: right face (i, i+1)
      double* left = slot[side];
      double* right = slot[side + 1];
      left[at(k)] += weight * a[0];
      right[at(k)] += weight * a[2];
      if (k + 1 < K) {
        left[at(k + 1)] += weight * a[1];
        right[at(k + 1)] += weight * a[3];
      }
    };
    const double* w_old = &w_[i * (K + 1)];
    double c_now = 0.0, s_now = 1.0;  // W_0 = M_0
    std::fill(v_now, v_now + K, 0.0);
    for (int k = 0; k < K; ++k) {
      row = k;
      constant = 0.0;
      const double rate = 2.0 * dt / layer_thickness(i, k);
      const double c_next = w_old[k + 1] + w_old[k] - c_now, s_next = -s_now;
      for (int m = 0; m < K; ++m) v_next[m] = -v_now[m];
      v_next[k] += rate;
      if (k + 1 < K) v_next[k + 1] -= rate;
      // equation_k = flux divergence + W_{k+1} - W_k - M_{k+1} + M_k
      // (at k = 0 the bed terms W_0 = M_0 cancel), where
      // M_{k'} = (1/2) sum over the two faces of u_{k'} dz_{k'}/dx, the
      // interface velocity u_{k'} the mean of the layers above and below (the
      // bottom or top layer at the bed and the surface). Per face this weighs
      // the layers k-1, k, k+1 and the bed layer 0:
      const double bed_weight = k == 0 ? s_next : s_next - s_now;
      for (int side = 0; side < 2; ++side) {
        const int face = i + side;
        const double* slope = &interface_slope_[face * (K + 1)];
        double below = 0.0, own = (side ? 1.0 : -1.0) * fraction_[k] * face_depth_[face] * inv_dx, above = 0.0;
        if (k > 0) {  // + M_k
          below += 0.25 * slope[k];
          own += 0.25 * slope[k];
        }
        if (k + 1 < K) {  // - M_{k+1}
          own -= 0.25 * slope[k + 1];
          above -= 0.25 * slope[k + 1];
        } else {
          own -= 0.5 * slope[K];
        }
        const double bed = 0.5 * bed_weight * slope[0];  // W's bed velocity M_0
        if (k == 0) {
          own += bed;
        } else if (k == 1) {
          below += bed;
        } else if (bed != 0.0) {
          add_velocity(face, 0, bed);
        }
        if (below != 0.0) add_velocity(face, k - 1, below);
        add_velocity(face, k, own);
        if (above != 0.0) add_velocity(face, k + 1, above);
      }
      double* diagonal = slot[1];
      if (k == 0) {
        constant += c_next;
        for (int m = 0; m < K; ++m) diagonal[at(m)] += v_next[m];
      } else {
        constant += c_next - c_now;
        for (int m = 0; m < K; ++m) diagonal[at(m)] += v_next[m] - v_now[m];
      }
      rhs[k] = -constant;
      c_now = c_next;
      s_now = s_next;
      std::swap(v_now, v_next);
    }
  }
  matrix.solve();

  for (int i = 0; i < N; ++i) {
    double* q = &q_[i * (K + 1)];
    for (int k = 0; k < K; ++k) q[k] = matrix.active(i) ? matrix.rhs(i)[k] : 0.0;
    q[K] = 0.0;
  }
  for (int j = 1; j < N; ++j) {
    if (face_depth_[j] <= dry) continue;
    const double* ql = &q_[(j - 1) * (K + 1)];
    const double* qr = &q_[j * (K + 1)];
    for (int k = 0; k < K; ++k) {
      const double* a = &face_coupling_[(j * K + k) * 4];
      u_[j * K + k] += a[0] * ql[k] + a[1] * ql[k + 1] + a[2] * qr[k] + a[3] * qr[k + 1];
    }
  }
}

// w on the interfaces from the bed condition and layer continuity with the new
// velocities (in active cells this is the Keller-box w of the projection).
void Solver::diagnose_vertical_velocity() {
  const int K = layers_, N = cells_;
  const double inv_dx = 1.0 / dx_;
  auto slope_term = [&](int i, int kk) {
    double sum = 0.0;
    for (int face = i; face <= i + 1; ++face) {
      const double* u = &u_[face * K];
      const double interface_u = kk == 0 ? u[0] : kk == K ? u[K - 1] : 0.5 * (u[kk - 1] + u[kk]);
      sum += 0.5 * interface_u * interface_slope_[face * (K + 1) + kk];
    }
    return sum;
  };
  for (int i = 0; i < N; ++i) {
    double* w = &w_[i * (K + 1)];
    if (depth_[i] <= setup_.physics.dry_depth) {
      std::fill(w, w + K + 1, 0.0);
      continue;
    }
    double below = slope_term(i, 0);
    w[0] = below;
    for (int k = 0; k < K; ++k) {
      const double above = slope_term(i, k + 1);
      const double divergence = fraction_[k] *
                                (face_depth_[i + 1] * u_[(i + 1) * K + k] - face_depth_[i] * u_[i * K + k]) *
                                inv_dx;
      w[k + 1] = w[k] - divergence + above - below;
      below = above;
    }
  }
}

template <class E>
void Solver::update_surface(double dt) {
  const int N = cells_;
  const double c = dt / dx_;
  eta_old_ = eta_;
  double flux_left = face_depth_[0] * face_mean_velocity(0);
  bool finite = true;
  for (int i = 0; i < N; ++i) {
    const double flux_right = face_depth_[i + 1] * face_mean_velocity(i + 1);
    eta_[i] -= c * (flux_right - flux_left);
    flux_left = flux_right;
    finite = finite && std::isfinite(eta_[i]);
    if (eta_[i] < bed_[i]) {
      if constexpr (E::wetting_drying) {
        eta_[i] = bed_[i];  // round-off of a draining cell (positivity, SD03 sec. 2.3)
      } else {
        std::ostringstream m;
        m << "the water depth became negative at x = " << cell_x(i) << " m, t = " << time_ + dt
          << " s (a dry bed needs physics.wetting_drying = true)";
        throw NumericalError(m.str());
      }
    }
  }
  if (!finite) {
    std::ostringstream m;
    m << "the solution is no longer finite at t = " << time_ + dt << " s (step " << steps_ + 1
      << ", Courant " << last_courant_ << ")";
    throw NumericalError(m.str());
  }
}

void Solver::apply_sponge(double dt) {
  const int K = layers_;
  for (int i = 0; i < cells_; ++i) {
    if (sponge_rate_cell_[i] <= 0.0 || eta_[i] <= bed_[i]) continue;
    const double f = relaxation_factor(sponge_rate_cell_[i], dt);
    eta_[i] = std::max(eta_[i] * f, bed_[i]);
    for (int k = 0; k <= K; ++k) w_[i * (K + 1) + k] *= f;
  }
  for (int j = 0; j <= cells_; ++j) {
    if (sponge_rate_face_[j] <= 0.0) continue;
    const double f = relaxation_factor(sponge_rate_face_[j], dt);
    for (int k = 0; k < K; ++k) u_[j * K + k] *= f;
  }
}

void Solver::update_breaking(double dt) {
  const PhysicsSettings& p = setup_.physics;
  breaking_old_ = breaking_;
  const std::vector<char>& was = breaking_old_;
  for (int i = 0; i < cells_; ++i) {
    const double h = std::max(eta_[i] - bed_[i], 0.0);
    if (h <= p.dry_depth) {
      breaking_[i] = 0;
      continue;
    }
    const double rise = (eta_[i] - eta_old_[i]) / dt;
    const bool neighbour = (i > 0 && was[i - 1]) || (i + 1 < cells_ && was[i + 1]);
    // The steeper surface slope to a wet neighbour (a dry one's bed is no surface).
    double slope = 0.0;
    for (int n : {i - 1, i + 1}) {
      if (n >= 0 && n < cells_ && eta_[n] - bed_[n] > p.dry_depth) {
        slope = std::max(slope, std::abs(eta_[n] - eta_[i]) / dx_);
      }
    }
    breaking_[i] = hydrostatic_front(rise, slope, gravity_, h, was[i] != 0, neighbour, p.breaking_alpha,
                                     p.breaking_beta)
                       ? 1
                       : 0;
  }
}

}  // namespace hycoast::propagator

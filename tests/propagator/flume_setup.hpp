// Small helpers shared by the propagator tests: flume set-ups and runs.
#pragma once

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "hycoast/case_file.hpp"
#include "hycoast/waves/incident_signal.hpp"

#include "hycoast/propagator/model_setup.hpp"
#include "hycoast/propagator/solver.hpp"

namespace hycoast::propagator::testing {

// A closed (wall-wall) flat basin, frictionless, no effects beyond the pressure.
inline ModelSetup flat_basin(double length, double depth, double cell_size, int layers,
                             bool nonhydrostatic = true) {
  ModelSetup s;
  s.length = length;
  s.cell_size = cell_size;
  s.layer_fractions = equal_layers(layers);
  s.bathymetry.x = {0.0, length};
  s.bathymetry.z = {-depth, -depth};
  s.physics.nonhydrostatic = nonhydrostatic;
  s.physics.friction = FrictionLaw::none;
  s.wave_boundary = WaveBoundary::wall;
  s.end_boundary = EndBoundary::wall;
  return s;
}

// Runs until `end`, calling `observe(solver)` after every step.
inline void run_until(Solver& solver, double end, const std::function<void(const Solver&)>& observe) {
  while (solver.time() < end - 1e-12) {
    solver.step(end - solver.time());
    observe(solver);
  }
}

// Surface elevation of the shoreward-most cell deeper than `wet_depth`: the
// run-up's tip (its maximum over a run is the run-up R).
inline double shoreline_elevation(const Solver& solver, double wet_depth) {
  for (int i = solver.cell_count() - 1; i >= 0; --i) {
    if (solver.depth(i) > wet_depth) return solver.eta(i);
  }
  return -INFINITY;
}

// Synolakis (1987) measured run-up on the 1:19.85 beach
// (tests/propagator/data/synolakis_1987_runup/lab_runup.txt) at H/d =
// `height_over_depth`: the least-squares line through the runs with
// |H/d - height_over_depth| <= width, at height_over_depth (as
// scripts/runup_compare.py), the number of runs and their RMS scatter about it.
struct LabRunup {
  double runup_over_depth = 0.0;
  int runs = 0;
  double scatter = 0.0;
};
inline LabRunup synolakis_lab_runup(double height_over_depth, double width) {
  std::ifstream in(std::string(HYCOAST_SOURCE_DIR) + "/tests/propagator/data/synolakis_1987_runup/lab_runup.txt");
  std::vector<double> h, r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double ratio = 0.0, runup = 0.0;
    if ((fields >> ratio >> runup) && std::abs(ratio - height_over_depth) <= width) {
      h.push_back(ratio);
      r.push_back(runup);
    }
  }
  LabRunup lab;
  lab.runs = static_cast<int>(h.size());
  if (lab.runs < 2) return lab;
  double mean_h = 0.0, mean_r = 0.0;
  for (int i = 0; i < lab.runs; ++i) {
    mean_h += h[i] / lab.runs;
    mean_r += r[i] / lab.runs;
  }
  double covariance = 0.0, variance = 0.0;
  for (int i = 0; i < lab.runs; ++i) {
    covariance += (h[i] - mean_h) * (r[i] - mean_r);
    variance += (h[i] - mean_h) * (h[i] - mean_h);
  }
  const double slope = variance > 0.0 ? covariance / variance : 0.0;
  lab.runup_over_depth = mean_r + slope * (height_over_depth - mean_h);
  for (int i = 0; i < lab.runs; ++i) {
    const double residual = r[i] - (mean_r + slope * (h[i] - mean_h));
    lab.scatter += residual * residual / lab.runs;
  }
  lab.scatter = std::sqrt(lab.scatter);
  return lab;
}

// The solitary wave of the incident-signal library (Boussinesq form, Goring
// 1978), laid out in space with its crest at x_crest: eta(x) = eta_b(t0 - (x - x_crest)/c).
inline void set_solitary(Solver& solver, double height, double depth, double x_crest,
                         double gravity = 9.81) {
  const auto file = CaseFile::from_string("type = \"solitary\"\nheight = " + std::to_string(height) +
                                                       "\nt0 = 1000.0\n",
                                                   "solitary.toml");
  const auto signal = waves::make_incident_signal(file->root(), depth, gravity);
  const double c = std::sqrt(gravity * (depth + height));
  const int N = solver.cell_count(), K = solver.layer_count();
  std::vector<double> eta(N), u((N + 1) * K), w(N * (K + 1));
  for (int i = 0; i < N; ++i) eta[i] = signal->elevation(1000.0 - (solver.cell_x(i) - x_crest) / c);
  for (int j = 0; j <= N; ++j) {
    const double uj = j == 0 || j == N ? 0.0 : signal->depth_averaged_velocity(1000.0 - (solver.face_x(j) - x_crest) / c);
    for (int k = 0; k < K; ++k) u[j * K + k] = uj;
  }
  // w from continuity of the depth-uniform u: w(z) = -(z + d) du/dx.
  for (int i = 0; i < N; ++i) {
    const double divergence = (u[(i + 1) * K] - u[i * K]) / solver.cell_size();
    const double h = depth + eta[i];
    for (int k = 0; k <= K; ++k) w[i * (K + 1) + k] = -solver.interface_sigma(k) * h * divergence;
  }
  solver.set_state(eta, u, w);
}

}  // namespace hycoast::propagator::testing

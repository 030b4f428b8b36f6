// What the solver needs to know about a flume: grid, layers, bed, physics
// switches, boundaries and time stepping. Filled from a case file by
// case_settings.hpp, or directly by tests and benchmarks.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace hycoast::propagator {

enum class FrictionLaw { none, manning, chezy };
enum class ViscosityModel { none, constant, smagorinsky };
// The wave boundary at x = 0 and the far end at x = length.
enum class WaveBoundary { wall, weakly_reflective };
enum class EndBoundary { wall, sponge };

// Piecewise-linear bed profile: z of the bed (m, positive up, 0 = still water
// level) at increasing x; constant beyond the first and last points.
struct Bathymetry {
  std::vector<double> x, z;
  double bed_at(double position) const;
};

struct PhysicsSettings {
  double gravity = 9.81;    // m s-2
  double density = 1000.0;  // kg m-3
  bool nonhydrostatic = true;
  FrictionLaw friction = FrictionLaw::manning;
  double manning_n = 0.019;  // s m-1/3
  double chezy = 60.0;       // m1/2 s-1
  bool breaking = false;     // hydrostatic front approximation (needs nonhydrostatic)
  double breaking_alpha = 0.6, breaking_beta = 0.3;
  ViscosityModel viscosity = ViscosityModel::none;
  double eddy_viscosity = 0.0;        // m2 s-1 (constant model)
  double smagorinsky_constant = 0.1;  // (Smagorinsky model)
  bool wetting_drying = false;
  double dry_depth = 1e-5;  // m: a cell or face shallower than this is dry
};

struct TimeSettings {
  double duration = 0.0;  // s
  double courant_min = 0.4, courant_max = 0.8;
  double max_step = std::numeric_limits<double>::infinity();  // s
};

struct ModelSetup {
  double length = 0.0;     // m, from the wave boundary (x = 0) to the far end
  double cell_size = 0.0;  // m
  std::vector<double> layer_fractions{1.0};  // relative layer thickness, bed to surface, sum 1
  Bathymetry bathymetry;
  PhysicsSettings physics;
  WaveBoundary wave_boundary = WaveBoundary::weakly_reflective;
  EndBoundary end_boundary = EndBoundary::wall;
  double sponge_width = 0.0;  // m (end_boundary == sponge)
  TimeSettings time;
};

// Layer fractions of `count` equal layers.
std::vector<double> equal_layers(int count);

}  // namespace hycoast::propagator

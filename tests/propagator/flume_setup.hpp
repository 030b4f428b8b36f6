// Small helpers shared by the propagator tests: flume set-ups and runs.
#pragma once

#include <functional>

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

}  // namespace hycoast::propagator::testing

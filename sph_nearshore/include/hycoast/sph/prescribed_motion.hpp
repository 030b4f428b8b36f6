// Motion of a body of boundary particles prescribed from outside the solver:
// a piston or flap wavemaker, or the coupling's moving boundary driven by a
// boundary file. The solver calls it on the host once per integrator stage,
// for the particles of one body only; the per-pair physics never sees it.
#pragma once

#include <cstddef>
#include <limits>
#include <string>

namespace hycoast::sph {

class PrescribedMotion {
 public:
  virtual ~PrescribedMotion() = default;

  // Positions (x, z) and velocities (vx, vz) at time t of `count` particles
  // whose rest positions (at t = 0) are (rest_x[i], rest_z[i]). SI units.
  virtual void evaluate(double t, std::size_t count, const double* rest_x, const double* rest_z,
                        double* x, double* z, double* vx, double* vz) = 0;

  // Latest time it can be evaluated; the solver refuses a longer run before
  // any particle moves.
  virtual double end_time() const { return std::numeric_limits<double>::infinity(); }

  // One line for the run summary ("piston, stroke 0.1 m, T 1.5 s").
  virtual std::string describe() const = 0;
};

}  // namespace hycoast::sph

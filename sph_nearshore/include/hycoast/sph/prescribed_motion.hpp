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

  // Accelerations (ax, az) at time t of the same particles, m s-2: the time
  // derivative of the velocities `evaluate` gives (the one the displacement
  // integrates), so that a wall's acceleration agrees with its motion. The
  // mDBC wall condition needs it: dp/dn = rho (g - a_wall) . n (Adami, Hu &
  // Adams 2012 eq. 27; modified_dbc.hpp step 2).
  virtual void acceleration(double t, std::size_t count, const double* rest_x, const double* rest_z,
                            double* ax, double* az) = 0;

  // Latest time it can be evaluated; the solver refuses a longer run before
  // any particle moves.
  virtual double end_time() const { return std::numeric_limits<double>::infinity(); }

  // One line for the run summary ("piston, stroke 0.1 m, T 1.5 s").
  virtual std::string describe() const = 0;
};

}  // namespace hycoast::sph

// Floating-point types of the SPH solver.
//
// Choice: everything in double. DualSPHysics keeps positions in double and the
// rest in float to save GPU bandwidth; on the CPU the interaction loop is bound
// by neighbour gathers, not by arithmetic width, and measured double/float
// differences are small, while double keeps the weakly compressible density
// (rho - rho0 = p / c0^2, about 3e-4 rho0 at 1 cm depth for c0 = 17 m/s)
// resolved to round-off far below the pressure we gauge. Determinism does not
// depend on this choice: every particle sums its own neighbours in a fixed order
// (gather, no atomics), so the same case and thread count give bit-identical
// output. The GPU backend may instantiate the same headers with `real = float`
// by changing this one line; positions stay `position_t = double` either way.
#pragma once

namespace hycoast::sph {

using real = double;        // velocity, density, pressure, forces
using position_t = double;  // particle positions (m)

}  // namespace hycoast::sph

// Scenes of the SPH benchmarks: still water in a tank 4 d long, d = 1 m deep,
// with the default physics (Wendland, artificial viscosity, Fourtakas
// diffusion, 3 layers of DBC) and dp chosen for about `particles` fluid particles.
#pragma once

#include <cmath>
#include <sstream>

#include "hycoast/case_file.hpp"
#include "hycoast/sph/case_setup.hpp"

namespace sph_bench {

inline hycoast::sph::CaseSetup still_water_tank(double particles) {
  const double depth = 1.0, length = 4.0 * depth;
  const double dp = std::sqrt(length * depth / particles);
  std::ostringstream s;
  s.precision(17);
  s << "[simulation]\ndp = " << dp << "\nduration = 1.0\n"
    << "[domain]\nx_min = 0.0\nx_max = " << length << "\nwall_top = " << 1.2 * depth << "\n"
    << "[seabed]\nz = " << -depth << "\n[[fluid]]\nz_max = 0.0\n";
  const auto file = hycoast::CaseFile::from_string(s.str(), "bench_tank.toml");
  return hycoast::sph::load_case(*file);
}

}  // namespace sph_bench

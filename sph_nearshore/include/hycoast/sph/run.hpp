// A whole run of a case: the time loop with gauges, snapshots, progress and
// the summary; and the --estimate cost model.
#pragma once

#include <cstdint>
#include <string>

#include "hycoast/sph/case_setup.hpp"
#include "hycoast/sph/cost_model.hpp"

namespace hycoast::sph {

struct RunOptions {
  std::string output_directory = "out";
  std::string command_line;  // for the files' history attribute
  bool quiet = false;        // no progress on stderr
};

struct RunSummary {
  std::int64_t steps = 0;
  double simulated_time = 0, wall_time = 0;
  double interactions = 0;  // pairs inside the support, all passes
  int fluid = 0, boundary = 0, moving_boundary = 0;
  std::int64_t removed = 0;
  std::string line;  // the one-line summary printed at the end
};

// Refuses (InputError) a duration beyond a body's PrescribedMotion::end_time()
// before any particle moves. Gauge files and snapshots go to the output directory.
RunSummary run_case(CaseSetup setup, const RunOptions& options);

// Cost model calibrated by bench/sph (see bench/RESULTS.md): nanoseconds per
// particle and step on one core at coefh = 1 (about 25 neighbours in the
// support), scaled with the neighbour count (coefh^2), and the OpenMP
// efficiency measured on 2 cores.
struct CostModel {
  double nanoseconds_per_particle_step = 0;  // one thread, coefh = 1
  double parallel_efficiency = 0;
  static CostModel calibrated();
};

// Particle counts, memory, expected steps and wall time of a case, as text.
std::string estimate(const CaseSetup& setup, int threads);

}  // namespace hycoast::sph

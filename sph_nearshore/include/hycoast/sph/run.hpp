// A whole run of a case: the time loop with gauges, snapshots, progress and
// the summary; and the --estimate cost model.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "hycoast/sph/case_setup.hpp"
#include "hycoast/sph/cost_model.hpp"

namespace hycoast::sph {

struct RunOptions {
  std::string output_directory = "out";
  std::string command_line;  // for the files' history attribute
  bool quiet = false;        // no progress on stderr
  // Long runs (checkpoint.hpp): once this run's wall time exceeds
  // `checkpoint_after_seconds`, or it has made `checkpoint_after_steps` steps
  // (0: no limit), it writes OUTPUT/checkpoint.nc after that step and stops.
  // The wall time counts from `started` (construct the options first thing
  // in main, so that reading the case counts too).
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  double checkpoint_after_seconds = 0;
  std::int64_t checkpoint_after_steps = 0;
  std::string restart_path;  // continue from this checkpoint ("": from t = 0)
};

struct RunSummary {
  std::int64_t steps = 0;
  double simulated_time = 0, wall_time = 0;
  double interactions = 0;  // pairs inside the support, all passes
  int fluid = 0, boundary = 0, moving_boundary = 0;
  std::int64_t removed = 0;
  std::int64_t removed_for_density = 0;  // of `removed`, for a density outside 0.7-1.3 rho0
  // Stopped at a limit of RunOptions: the checkpoint is written, the gauge
  // files are not (their record so far is in the checkpoint).
  bool checkpointed = false;
  std::string checkpoint_path;
  std::string line;  // the one-line summary printed at the end
};

// Refuses (InputError) a duration beyond a body's PrescribedMotion::end_time()
// before any particle moves. Gauge files and snapshots go to the output
// directory. A restart refuses (InputError naming the checkpoint and the
// field) a checkpoint of another case (case_sha256) or of another scene
// (particle_spacing, boundary_count, particle, gauges); a run that completes
// removes OUTPUT/checkpoint.nc (its outputs are then whole).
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

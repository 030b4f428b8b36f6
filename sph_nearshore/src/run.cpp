#include "hycoast/sph/run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <omp.h>

#include "hycoast/app.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/progress.hpp"
#include "hycoast/sph/gauges.hpp"
#include "hycoast/sph/snapshots.hpp"
#include "hycoast/timeseries_writer.hpp"

namespace hycoast::sph {

CostModel CostModel::calibrated() {
  // bench/sph on the 2-core CI machine (bench/RESULTS.md, "sph_interaction").
  return {kCalibratedNanosecondsPerParticleStep, kCalibratedParallelEfficiency};
}

namespace {

// Bytes per particle of the solver's arrays (state, saved state, derivatives,
// cell list), for the memory estimate.
constexpr double kBytesPerParticle = 2 * 8 + 4 * 8 + 2 * 8 + 3 * 8 + 4 * 8 + 3 * 4;

double expected_time_step(const Scene& scene) {
  // Monaghan & Kos with the acoustic limit, c about 1.1 c0 once the flow moves.
  const double h = scene.physics.coefh * std::sqrt(2.0) * scene.particle_spacing;
  return scene.physics.cfl * h / (1.1 * scene.sound_speed);
}

}  // namespace

std::string estimate(const CaseSetup& setup, int threads) {
  const Scene& s = setup.scene;
  const int n = static_cast<int>(s.particles.size());
  int moving = 0;
  for (const Body& b : s.bodies)
    if (b.motion) moving += b.end - b.begin;
  const double dt = expected_time_step(s);
  const double steps = std::ceil(setup.duration / dt);
  const CostModel model = CostModel::calibrated();
  const double neighbour_scale = s.physics.coefh * s.physics.coefh;
  const double efficiency = threads > 1 ? model.parallel_efficiency : 1.0;
  const double seconds =
      steps * n * model.nanoseconds_per_particle_step * 1e-9 * neighbour_scale / (threads * efficiency);
  std::ostringstream o;
  o << "particles: " << n << " (" << (n - s.boundary_count) << " fluid, " << s.boundary_count
    << " boundary of which " << moving << " moving)\n"
    << "dp " << s.particle_spacing << " m, h " << s.physics.coefh * std::sqrt(2.0) * s.particle_spacing
    << " m, c0 " << s.sound_speed << " m/s\n"
    << "memory: about " << std::setprecision(3) << n * kBytesPerParticle / 1048576.0 << " MiB\n"
    << "expected steps: about " << std::setprecision(6) << steps << " (dt about " << std::setprecision(3) << dt
    << " s for " << setup.duration << " s)\n"
    << "expected wall time on " << threads << " thread(s): about " << std::setprecision(3) << seconds
    << " s (cost model: " << model.nanoseconds_per_particle_step << " ns per particle-step on one core, "
    << "parallel efficiency " << model.parallel_efficiency << ")\n";
  if (setup.backend == ComputeBackend::kCuda) {
    // Launch and transfer latency per step, then the particle rate (cost_model.hpp).
    const double cuda_seconds =
        steps * (kCalibratedCudaStepLatencySeconds +
                 n * kCalibratedCudaNanosecondsPerParticleStep * 1e-9 * neighbour_scale);
    o << "expected wall time on the cuda backend: about " << std::setprecision(3) << cuda_seconds
      << " s (cost model: " << kCalibratedCudaStepLatencySeconds * 1e6 << " us per step + "
      << kCalibratedCudaNanosecondsPerParticleStep << " ns per particle-step, measured on "
      << kCalibratedCudaDevice << ")\n";
  }
  return o.str();
}

RunSummary run_case(CaseSetup setup, const RunOptions& options) {
  for (const Body& b : setup.scene.bodies)
    if (b.motion && b.motion->end_time() < setup.duration)
      throw InputError(input_message(setup.case_path, "simulation.duration",
                                     "a duration within the motion of body '" + b.name + "' (" +
                                         b.motion->describe() + ") which ends at " +
                                         std::to_string(b.motion->end_time()) + " s"));
  require_backend(setup.backend, setup.case_path + ": simulation.backend");
  std::filesystem::create_directories(options.output_directory);

  const double duration = setup.duration;
  const GaugeSampler sampler(setup.gauges, setup.bed);
  std::map<std::string, std::string> attributes{
      {"title", setup.title},
      {"source", version_string("sph_nearshore")},
      {"history", utc_now_iso8601() + " " + options.command_line},
      {"case_file", setup.case_path},
      {"case_sha256", sha256_hex(setup.case_text)},
      {"case_text", setup.case_text},
      {"physics", setup.scene.physics.describe()},
      {"particle_spacing_m", std::to_string(setup.scene.particle_spacing)}};
  std::unique_ptr<GaugeFiles> gauge_files;
  if (!setup.gauges.empty()) gauge_files = std::make_unique<GaugeFiles>(options.output_directory, sampler, attributes);
  std::unique_ptr<SnapshotWriter> snapshots;
  if (setup.snapshot_interval > 0) snapshots = std::make_unique<SnapshotWriter>(options.output_directory, "particles");

  const std::string physics_text = setup.scene.physics.describe();
  Solver solver(std::move(setup.scene), setup.backend);
  Progress progress("sph_nearshore", 0.0, duration, options.quiet);

  // Outputs land on their times: the step is shortened to reach them.
  const double gauge_dt = setup.gauge_interval;
  const double snap_dt = setup.snapshot_interval;
  long gauge_index = 0, snap_index = 0;
  auto output_due = [&]() {
    const double tolerance = 1e-9 * std::max(1.0, duration);
    if (gauge_files && solver.time() >= gauge_index * gauge_dt - tolerance) {
      gauge_files->append(solver.time(), sampler.sample(solver));
      ++gauge_index;
    }
    if (snapshots && solver.time() >= snap_index * snap_dt - tolerance) {
      snapshots->write(solver);
      ++snap_index;
    }
  };
  output_due();
  while (solver.time() < duration * (1 - 1e-12)) {
    double next = duration;
    if (gauge_files) next = std::min(next, gauge_index * gauge_dt);
    if (snapshots) next = std::min(next, snap_index * snap_dt);
    solver.step(std::max(next - solver.time(), 1e-12));
    output_due();
    progress.update(solver.time());
  }
  if (gauge_files) gauge_files->close();

  RunSummary summary;
  summary.steps = solver.steps();
  summary.simulated_time = solver.time();
  summary.wall_time = progress.elapsed();
  summary.interactions = solver.interactions();
  summary.fluid = solver.fluid_count();
  summary.boundary = solver.boundary_count();
  summary.removed = solver.removed_count();
  std::string bodies;
  for (const Body& b : solver.bodies())
    if (b.motion) {
      summary.moving_boundary += b.end - b.begin;
      bodies += "; " + b.name + ": " + b.motion->describe();
    }
  std::ostringstream line;
  line << std::setprecision(4) << "sph_nearshore: " << summary.simulated_time << " s simulated in "
       << summary.wall_time << " s wall, " << summary.steps << " steps ("
       << summary.steps / std::max(summary.wall_time, 1e-9) << " steps/s, "
       << summary.interactions / std::max(summary.wall_time, 1e-9) << " particle interactions/s, "
       << solver.backend_description() << "); particles: " << summary.fluid << " fluid ("
       << summary.removed << " removed), " << summary.boundary << " boundary ("
       << summary.moving_boundary << " moving); " << physics_text << bodies;
  summary.line = line.str();
  return summary;
}

}  // namespace hycoast::sph

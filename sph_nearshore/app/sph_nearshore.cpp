// sph_nearshore: stage two of hycoast, the weakly compressible SPH solver of
// the near-shore part (2D x-z). Reads a TOML case file, writes gauges (CF
// timeSeries NetCDF) and VTK snapshots, prints a one-line summary.
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <omp.h>

#include "hycoast/app.hpp"
#include "hycoast/sph/run.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sph_nearshore: weakly compressible SPH (DualSPHysics-like) of the near-shore zone", "sph_nearshore"};
  std::string case_path, output = "out";
  bool estimate_only = false, quiet = false;
  int threads = 0;
  std::string backend;
  app.add_option("case", case_path, "TOML case file")->required();
  app.add_option("-o,--output", output, "output directory (gauges_*.nc, particles_*.vtu, particles.pvd)");
  app.add_flag("--estimate", estimate_only,
               "print particle counts, memory, expected steps and wall time, then exit");
  app.add_flag("-q,--quiet", quiet, "no progress on stderr");
  app.add_option("-t,--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--backend", backend,
                 "where the step runs: cpu (OpenMP) or cuda (one GPU, the state resident on it); "
                 "overrides [simulation] backend")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  return hycoast::run_app(app, argc, argv, [&]() {
    if (threads > 0) omp_set_num_threads(threads);
    hycoast::sph::CaseSetup setup = hycoast::sph::load_case(case_path);
    if (!backend.empty()) {
      setup.backend = backend == "cuda" ? hycoast::sph::ComputeBackend::kCuda : hycoast::sph::ComputeBackend::kCpu;
      if (!estimate_only) hycoast::sph::require_backend(setup.backend, "--backend");
    }
    if (estimate_only) {
      std::cout << hycoast::sph::estimate(setup, omp_get_max_threads());
      return 0;
    }
    hycoast::sph::RunOptions options;
    options.output_directory = output;
    options.command_line = command_line;
    options.quiet = quiet;
    const hycoast::sph::RunSummary summary = hycoast::sph::run_case(std::move(setup), options);
    std::cout << summary.line << "\n";
    return 0;
  });
}

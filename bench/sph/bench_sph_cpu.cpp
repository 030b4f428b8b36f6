// bench_sph_cpu: the CPU (OpenMP) SPH step for 1e4..1e6 particles on 1 thread
// and on all threads: particle interactions per second (pairs inside the
// kernel support, both stages), ns per particle-step, and the OpenMP parallel
// efficiency t(1) / (N t(N)). The 1e6 run is kept to a few steps. The
// one-thread ns per particle-step at 1e5 and the efficiency calibrate the
// --estimate cost model (sph_nearshore/include/hycoast/sph/cost_model.hpp).
// Prints a table and writes bench_sph_cpu.md (--output prefix).
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <omp.h>

#include "bench_scenes.hpp"
#include "hycoast/app.hpp"
#include "hycoast/sph/solver.hpp"

namespace {

struct Timing {
  int particles = 0, steps = 0;
  double seconds = 0, cpu_seconds = 0, interactions = 0;  // wall, and CPU of all threads
};

Timing measure(double target, int threads, int steps) {
  omp_set_num_threads(threads);
  hycoast::sph::Solver solver(sph_bench::still_water_tank(target).scene);
  for (int k = 0; k < 3; ++k) solver.step();  // warm-up: first reorder, caches
  const double pairs0 = solver.interactions();
  const std::clock_t cpu0 = std::clock();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) solver.step();
  const auto stop = std::chrono::steady_clock::now();
  return {solver.particle_count(), steps, std::chrono::duration<double>(stop - start).count(),
          double(std::clock() - cpu0) / CLOCKS_PER_SEC, solver.interactions() - pairs0};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_sph_cpu: CPU SPH step rate and OpenMP efficiency", "bench_sph_cpu"};
  std::vector<double> sizes{1e4, 1e5, 1e6};
  int threads = omp_get_max_threads();
  double work = 2e7;  // particle-steps per measurement (fewer steps for larger sizes)
  std::string output = "bench_sph_cpu";
  app.add_option("--sizes", sizes, "fluid particle counts");
  app.add_option("--threads", threads, "threads of the parallel runs (default: all)");
  app.add_option("--work", work, "particle-steps per measurement");
  app.add_option("--output", output, "prefix of the .md result file");
  return hycoast::run_app(app, argc, argv, [&]() {
    const std::string header =
        "| particles | threads | steps | s/step | ns/particle-step | interactions/s | CPU s / wall s | efficiency |\n"
        "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    std::string rows;
    std::cout << header;
    for (double size : sizes) {
      const int steps = std::max(3, int(work / size));
      const Timing one = measure(size, 1, steps);
      const Timing all = measure(size, threads, steps);
      const double efficiency = one.seconds / (threads * all.seconds);
      for (const Timing* t : {&one, &all}) {
        char row[256];
        char eff[32] = "-";
        if (t == &all) std::snprintf(eff, sizeof eff, "%.2f", efficiency);
        std::snprintf(row, sizeof row, "| %d | %d | %d | %.4g | %.1f | %.3g | %.2f | %s |\n", t->particles,
                      t == &one ? 1 : threads, t->steps, t->seconds / t->steps,
                      t->seconds * 1e9 / (double(t->steps) * t->particles), t->interactions / t->seconds,
                      t->cpu_seconds / t->seconds, eff);
        rows += row;
        std::cout << row << std::flush;
      }
    }
    std::ofstream(output + ".md") << header << rows;
    return 0;
  });
}

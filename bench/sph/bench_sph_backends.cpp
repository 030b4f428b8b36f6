// bench_sph_backends: the SPH step on each backend present (cpu: OpenMP on all
// threads; cuda: the device-resident step) for 1e4..4e6 particles. The scene
// is still water in a tank 4 d long, d = 1 m deep (Wendland, artificial
// viscosity, Fourtakas diffusion, 3 layers of DBC: the defaults), dp chosen
// for the particle count. Each size runs a few warm-up steps, then `steps`
// timed steps (whole steps: cell lists, both stages, reductions).
// Prints a table and writes bench_sph_backends.md and .csv (--output prefix).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <omp.h>

#include "hycoast/app.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/sph/backend.hpp"
#include "hycoast/sph/case_setup.hpp"
#include "hycoast/sph/solver.hpp"
#include "bench_scenes.hpp"

using namespace hycoast::sph;

namespace {

struct Row {
  std::string backend;
  int particles = 0;
  int steps = 0;
  double seconds = 0, interactions = 0;
  double ns_per_particle_step() const { return seconds * 1e9 / (double(steps) * particles); }
  double interactions_per_second() const { return interactions / seconds; }
};

Row measure(double target, ComputeBackend backend, int warmup, int steps) {
  CaseSetup setup = sph_bench::still_water_tank(target);
  Solver solver(std::move(setup.scene), backend);
  for (int k = 0; k < warmup; ++k) solver.step();
  const double pairs0 = solver.interactions();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) solver.step();
  solver.refresh();  // the device finishes its queue; the host mirror is complete
  const auto stop = std::chrono::steady_clock::now();
  Row r;
  r.backend = solver.backend_description();
  r.particles = solver.particle_count();
  r.steps = steps;
  r.seconds = std::chrono::duration<double>(stop - start).count();
  r.interactions = solver.interactions() - pairs0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_sph_backends: SPH step rate on the cpu and cuda backends", "bench_sph_backends"};
  std::vector<double> sizes{1e4, 3e4, 1e5, 3e5, 1e6, 2e6, 4e6};
  std::vector<std::string> backends{"cpu", "cuda"};
  int steps = 50, cpu_steps = 5, warmup = 5;
  double cpu_max = 4e6;
  std::string output = "bench_sph_backends";
  app.add_option("--sizes", sizes, "target particle counts");
  app.add_option("--backends", backends, "backends to run (cpu, cuda; cuda skipped where absent)")
      ->check(CLI::IsMember({"cpu", "cuda"}));
  app.add_option("--steps", steps, "timed steps per size on the cuda backend")->check(CLI::Range(1, 100000));
  app.add_option("--cpu-steps", cpu_steps, "timed steps per size on the cpu backend")->check(CLI::Range(1, 100000));
  app.add_option("--warmup", warmup, "untimed steps first")->check(CLI::Range(0, 100000));
  app.add_option("--cpu-max", cpu_max, "largest particle count run on the cpu");
  app.add_option("-o,--output", output, "prefix of the .md and .csv results");
  return hycoast::run_app(app, argc, argv, [&]() {
    std::string device;
    const bool cuda = cuda_device_available(device);
    std::vector<Row> rows;
    std::printf("%-44s %10s %6s %10s %14s %16s %8s\n", "backend", "particles", "steps", "wall s",
                "ns/particle-step", "interactions/s", "speedup");
    for (double n : sizes) {
      double cpu_ns = 0;
      for (const std::string& b : backends) {
        const ComputeBackend backend = b == "cuda" ? ComputeBackend::kCuda : ComputeBackend::kCpu;
        if (backend == ComputeBackend::kCuda && !cuda) continue;
        if (backend == ComputeBackend::kCpu && n > cpu_max) continue;
        const Row r = measure(n, backend, warmup, backend == ComputeBackend::kCuda ? steps : cpu_steps);
        if (backend == ComputeBackend::kCpu) cpu_ns = r.ns_per_particle_step();
        const double speedup = cpu_ns > 0 ? cpu_ns / r.ns_per_particle_step() : 0;
        std::printf("%-44s %10d %6d %10.4f %14.2f %16.4g %8.2f\n", r.backend.c_str(), r.particles, r.steps,
                    r.seconds, r.ns_per_particle_step(), r.interactions_per_second(), speedup);
        std::fflush(stdout);
        rows.push_back(r);
      }
    }
    if (!cuda) std::printf("(cuda: %s)\n", device.c_str());
    std::ofstream csv(output + ".csv"), md(output + ".md");
    csv << "backend,particles,steps,wall_s,ns_per_particle_step,interactions_per_s\n";
    md << "| backend | particles | steps | wall s | ns/particle-step | interactions/s |\n"
       << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Row& r : rows) {
      csv << '"' << r.backend << "\"," << r.particles << ',' << r.steps << ',' << r.seconds << ','
          << r.ns_per_particle_step() << ',' << r.interactions_per_second() << "\n";
      char line[256];
      std::snprintf(line, sizeof line, "| %s | %d | %d | %.4f | %.2f | %.4g |\n", r.backend.c_str(), r.particles,
                    r.steps, r.seconds, r.ns_per_particle_step(), r.interactions_per_second());
      md << line;
    }
    std::cout << "bench_sph_backends: " << rows.size() << " runs, results in " << output << ".md and " << output
              << ".csv\n";
    return 0;
  });
}

// bench_propagator_ciem: the CIEM flume of Altomare et al. (2014) as in issue 3
// (100 m, 0.5 m cells, 8 layers, regular waves H = 0.6 m, T = 4.25 s in 2.5 m
// depth, flat bed to x = 40.3 m then a 1:15 beach, Manning 0.019, breaking,
// wetting/drying, 2640 s of waves) on one core, then shorter runs for the cost
// per cell-layer-step and its scaling with cells and layers, hydrostatic
// 1-layer vs non-hydrostatic. Prints a Markdown table and writes it to
// bench_propagator_ciem.md (and .csv) in the working directory. The full run
// also reports its largest surface elevation, its run-up (the highest
// shoreline: the surface of the landward-most wet cell) and the SHA-256 of its
// final state (eta, u, w, q as stored doubles), so that a faster step can be
// shown to give the same results, bit for bit or to round-off.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hycoast/app.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/propagator/case_settings.hpp"
#include "hycoast/propagator/solver.hpp"
#include "hycoast/timeseries_writer.hpp"

namespace hp = hycoast::propagator;

namespace {

std::string ciem_case(int layers, bool nonhydrostatic, double cell_size, double duration) {
  std::ostringstream c;
  c << "[domain]\nlength = 100.0\ncell_size = " << cell_size << "\nlayers = " << layers << "\n"
    << "[bathymetry]\npoints = [[0.0, -2.5], [40.3, -2.5], [100.0, 1.48]]\n"
    << "[wave]\ntype = \"regular\"\nheight = 0.6\nperiod = 4.25\n"
    << "[physics]\nnonhydrostatic = " << (nonhydrostatic ? "true" : "false") << "\nfriction = \"manning\"\n"
    << "breaking = " << (nonhydrostatic ? "true" : "false") << "\nwetting_drying = true\n"
    << "[time]\nduration = " << duration << "\n";
  return c.str();
}

struct Result {
  std::string label;
  int cells = 0, layers = 0;
  long steps = 0;
  double simulated = 0.0, cpu = 0.0, wall = 0.0;
  double max_eta = 0.0, runup = 0.0;  // m, over the whole run
  std::string state_sha256;           // of the final eta, u, w, q
  double ns_per_cell_layer_step() const { return 1e9 * cpu / (double(steps) * cells * layers); }
};

Result run(const std::string& label, int layers, bool nonhydrostatic, double cell_size, double duration) {
  const auto file = hycoast::CaseFile::from_string(ciem_case(layers, nonhydrostatic, cell_size, duration), label);
  const hp::CaseSettings settings = hp::read_case(*file);
  hp::Solver solver(settings.model, settings.signal.get());
  const std::clock_t cpu0 = std::clock();
  const auto wall0 = std::chrono::steady_clock::now();
  const double dry_depth = settings.model.physics.dry_depth;
  double max_eta = -1e300, runup = -1e300;
  // The surface maxima are read after every step (a loop over the cells, well
  // under 1 % of a non-hydrostatic step): they are part of the timed loop.
  while (solver.time() < duration * (1 - 1e-12)) {
    solver.step(duration - solver.time());
    int shoreline = -1;
    for (int i = 0; i < solver.cell_count(); ++i) {
      if (solver.depth(i) <= dry_depth) continue;
      max_eta = std::max(max_eta, solver.eta(i));
      shoreline = i;
    }
    if (shoreline >= 0) runup = std::max(runup, solver.eta(shoreline));
  }
  Result r;
  r.cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.label = label;
  r.cells = solver.cell_count();
  r.layers = solver.layer_count();
  r.steps = solver.step_count();
  r.simulated = duration;
  r.max_eta = max_eta;
  r.runup = runup;
  std::string state;
  auto append = [&state](double value) { state.append(reinterpret_cast<const char*>(&value), sizeof value); };
  for (int i = 0; i < r.cells; ++i) append(solver.eta(i));
  for (int j = 0; j <= r.cells; ++j) {
    for (int k = 0; k < r.layers; ++k) append(solver.u(j, k));
  }
  for (int i = 0; i < r.cells; ++i) {
    for (int k = 0; k <= r.layers; ++k) {
      append(solver.w(i, k));
      append(solver.q(i, k));
    }
  }
  r.state_sha256 = hycoast::sha256_hex(state);
  std::fprintf(stderr, "  %-44s %8.2f s CPU\n", label.c_str(), r.cpu);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_propagator_ciem: CIEM flume benchmark of wave_propagator (one core)",
               "bench_propagator_ciem"};
  double full = 2640.0, scaling = 300.0;
  app.add_option("--duration", full, "simulated seconds of the full 8-layer run (issue: 2640)");
  app.add_option("--scaling-duration", scaling, "simulated seconds of each scaling run");
  return hycoast::run_app(app, argc, argv, [&]() {
    std::vector<Result> results;
    results.push_back(run("CIEM full run, 8 layers, dx 0.5 m", 8, true, 0.5, full));
    results.push_back(run("hydrostatic, 1 layer, dx 0.5 m", 1, false, 0.5, scaling));
    for (int layers : {1, 2, 4, 8, 16}) {
      results.push_back(run("non-hydrostatic, " + std::to_string(layers) + " layers, dx 0.5 m", layers, true, 0.5, scaling));
    }
    for (double dx : {1.0, 0.25}) {
      std::ostringstream label;
      label << "non-hydrostatic, 8 layers, dx " << dx << " m";
      results.push_back(run(label.str(), 8, true, dx, scaling));
    }
    std::ostringstream table;
    table << "| run | cells | layers | simulated s | steps | CPU s | wall s | steps/s (CPU) | ns per cell-layer-step |\n"
          << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    std::ofstream csv("bench_propagator_ciem.csv");
    csv << "run,cells,layers,simulated_s,steps,cpu_s,wall_s,ns_per_cell_layer_step\n";
    char line[512];
    for (const Result& r : results) {
      std::snprintf(line, sizeof line, "| %s | %d | %d | %.0f | %ld | %.2f | %.2f | %.0f | %.1f |\n", r.label.c_str(),
                    r.cells, r.layers, r.simulated, r.steps, r.cpu, r.wall, r.steps / r.cpu,
                    r.ns_per_cell_layer_step());
      table << line;
      csv << '"' << r.label << "\"," << r.cells << ',' << r.layers << ',' << r.simulated << ',' << r.steps << ','
          << r.cpu << ',' << r.wall << ',' << r.ns_per_cell_layer_step() << '\n';
    }
    const Result& target = results.front();
    std::snprintf(line, sizeof line,
                  "\nFull CIEM run: %.2f s CPU on one core (target < 5 s; SWASH 5.01 on this machine: 53-75 s), "
                  "hydrostatic 1 layer %.1fx cheaper per step than 8 non-hydrostatic layers.\n",
                  target.cpu, (results[5].cpu / results[5].steps) / (results[1].cpu / results[1].steps));
    table << line;
    std::snprintf(line, sizeof line,
                  "Full run: %ld steps, max eta %.6f m, run-up %.6f m above still water, final state SHA-256 %s\n",
                  target.steps, target.max_eta, target.runup, target.state_sha256.c_str());
    table << line;
    std::fputs(table.str().c_str(), stdout);
    std::ofstream("bench_propagator_ciem.md") << table.str();
    return hycoast::kExitSuccess;
  });
}

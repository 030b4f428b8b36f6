// wave_propagator: stage one of hycoast. Runs the multi-layer non-hydrostatic
// wave model of a flume from a TOML case file and writes the gauges, the wave
// statistics and the boundary files of the hybridization points.
#include <CLI/CLI.hpp>
#include <iostream>

#include "hycoast/app.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/propagator/case_settings.hpp"
#include "hycoast/propagator/simulation.hpp"

namespace {

constexpr const char* kExample = R"(Example case (keys, units and defaults: wave_propagator/README.md):

  title = "CIEM flume, regular waves"
  [domain]
  length = 100.0            # m, wave boundary at x = 0
  cell_size = 0.5           # m
  layers = 8                # equal layers (or layer_thickness = [..], bed to surface)
  [bathymetry]
  points = [[0.0, -2.5], [40.3, -2.5], [77.8, 0.0], [100.0, 1.48]]  # [x, z_bed] m, z = 0 still water
  [wave]
  type = "regular"          # regular | stokes2 | jonswap | pierson_moskowitz | file | solitary
  height = 0.6              # m
  period = 4.25             # s
  [physics]
  friction = "manning"      # none | manning (manning = 0.019) | chezy
  breaking = true           # hydrostatic front approximation
  wetting_drying = true
  [time]
  duration = 2640.0         # s
  [output]
  interval = 0.05           # s
  gauges = [20.0, 40.0, 60.0]
  statistics_file = "statistics.csv"
  [[hybridization]]
  x = 43.41                 # m; incident_only = true: flat bed + sponge behind it
  file = "boundary.nc"
)";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wave_propagator: multi-layer non-hydrostatic wave model of a flume (hycoast stage one)",
               "wave_propagator"};
  app.footer(kExample);
  std::string case_path, output_directory;
  bool quiet = false;
  app.add_option("case", case_path, "TOML case file")->required();
  app.add_option("-o,--output-dir", output_directory, "directory for the output files (overrides [output] directory)");
  app.add_flag("-q,--quiet", quiet, "no progress lines on stderr");
  return hycoast::run_app(app, argc, argv, [&]() {
    const auto file = hycoast::CaseFile::load(case_path);
    const hycoast::propagator::CaseSettings settings = hycoast::propagator::read_case(*file);
    hycoast::propagator::RunOptions options;
    options.output_directory = output_directory;
    options.quiet = quiet;
    for (int i = 0; i < argc; ++i) options.command_line += (i ? " " : "") + std::string(argv[i]);
    const auto summary = hycoast::propagator::run_case(settings, options);
    std::cout << summary.line() << std::endl;
    return hycoast::kExitSuccess;
  });
}

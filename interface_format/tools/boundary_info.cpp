// boundary_info FILE: validates a hycoast boundary file (SCHEMA.md) and prints
// a summary: stations, layers, time span and interval, the range of every
// variable, and the provenance. Exit status 2 with the reader's message (the
// file and the variable or attribute) for a malformed file.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "hycoast/app.hpp"
#include "hycoast/boundary_file.hpp"
#include "hycoast/input_error.hpp"

namespace {

using hycoast::boundary::BoundaryData;

void print_range(const char* name, const char* units, const std::vector<double>& values) {
  if (values.empty()) return;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  std::printf("  %-12s %-7s min %12.6g  max %12.6g\n", name, units, *lo, *hi);
}

// First line of a multi-line attribute, for a one-line summary.
std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end) + " ...";
}

void print_summary(const std::string& path, const BoundaryData& d, bool print_case) {
  const auto& h = d.header;
  const auto& p = h.provenance;
  const std::size_t T = d.time_count();
  double dt_min = std::numeric_limits<double>::infinity(), dt_max = 0.0;
  for (std::size_t t = 1; t < T; ++t) {
    dt_min = std::min(dt_min, d.time[t] - d.time[t - 1]);
    dt_max = std::max(dt_max, d.time[t] - d.time[t - 1]);
  }
  std::printf("%s: valid hycoast boundary file (format version %d)\n", path.c_str(), hycoast::boundary::kFormatVersion);
  std::printf("stations: %zu\n", h.station_count());
  for (const auto& s : h.stations) {
    std::printf("  %-16s x %10.4f m  y %8.4f m  depth %8.4f m\n", s.name.c_str(), s.x, s.y, s.depth);
  }
  std::printf("layers: %zu (sigma interfaces", h.layer_count());
  for (double s : h.sigma_interfaces) std::printf(" %.4g", s);
  std::printf(")\n");
  std::printf("records: %zu, time %.6g .. %.6g s (%.6g s)\n", T, d.time.front(), d.time.back(),
              d.time.back() - d.time.front());
  if (dt_max - dt_min <= 1e-9 * std::max(1.0, dt_max)) {
    std::printf("dt: %.6g s (uniform)\n", dt_min);
  } else {
    std::printf("dt: %.6g .. %.6g s (not uniform)\n", dt_min, dt_max);
  }
  std::printf("variables:\n");
  print_range("eta", "m", d.eta);
  print_range("u", "m s-1", d.u);
  print_range("v", "m s-1", d.v);
  print_range("w", "m s-1", d.w);
  print_range("z_interface", "m", d.z_interface);
  print_range("bed_z", "m", h.bed_z);
  std::printf("bed profile: %zu points, x %.6g .. %.6g m\n", h.bed_x.size(), h.bed_x.front(), h.bed_x.back());
  std::printf("provenance:\n");
  std::printf("  title                 %s\n", first_line(p.title).c_str());
  std::printf("  source                %s\n", first_line(p.source).c_str());
  std::printf("  history               %s\n", first_line(p.history).c_str());
  std::printf("  date_created          %s\n", p.date_created.c_str());
  std::printf("  case file             %zu bytes, SHA-256 %s\n", p.case_text.size(), p.case_sha256.c_str());
  std::printf("  gravity               %.6g m s-2\n", p.gravity);
  std::printf("  density               %.6g kg m-3\n", p.density);
  std::printf("  hybridization x       %.6g m\n", p.hybridization_x);
  std::printf("  flat-bed extension    %.6g m, sponge %.6g m\n", p.flat_extension_length, p.sponge_length);
  std::printf("  output interval       %.6g s\n", p.output_interval);
  std::printf("  incident waves only   %s\n", p.incident_only ? "yes" : "no");
  if (print_case) std::printf("case file:\n%s\n", p.case_text.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Validates a hycoast boundary file and prints a summary (stations, layers, time span, dt, the range "
               "of every variable, provenance). Exit status 0: valid; 2: malformed (the message names the file and "
               "the variable or attribute).",
               "boundary_info"};
  std::string path;
  bool quiet = false, print_case = false;
  app.add_option("FILE", path, "boundary file (NetCDF-4, interface_format/SCHEMA.md)")->required();
  app.add_flag("-q,--quiet", quiet, "only validate: print nothing but errors");
  app.add_flag("--case", print_case, "also print the full propagator case file stored in the file");
  return hycoast::run_app(app, argc, argv, [&] {
    const auto start = std::chrono::steady_clock::now();
    const BoundaryData data = hycoast::boundary::read_file(path);
    if (!quiet) {
      print_summary(path, data, print_case);
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::size_t values = data.eta.size() + data.u.size() + data.v.size() + data.w.size() + data.z_interface.size();
      std::printf("boundary_info: validated %zu records in %.3f s (%.1f MB/s of data)\n", data.time_count(), wall,
                  values * 8.0 / 1e6 / std::max(wall, 1e-9));
    }
    return hycoast::kExitSuccess;
  });
}

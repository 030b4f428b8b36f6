// Whole-flume runs through the case-file path (issue 3 acceptance):
//  - stability: the CIEM flume with 8 layers and the Keller-box pressure runs
//    through breaking and run-up on the 1:15 beach;
//  - incident-only mode: the boundary file holds incident waves only
//    (reflection coefficient below 3%) although the real domain behind the
//    hybridization point is a reflective beach, and it records the ORIGINAL bed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "hycoast/boundary_file.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/propagator/case_settings.hpp"
#include "hycoast/propagator/outputs.hpp"
#include "hycoast/propagator/simulation.hpp"
#include "hycoast/propagator/solver.hpp"
#include "hycoast/waves/analysis.hpp"

namespace hp = hycoast::propagator;
namespace hw = hycoast::waves;

namespace {

// The CIEM flume of Altomare et al. (2014): 100 m, 0.5 m cells, flat bed at
// 2.5 m depth to x = 40.3 m, then a 1:15 beach; regular waves H, T = 4.25 s.
std::string ciem_case(int layers, double height, double duration, const std::string& extra,
                      const std::string& beach_end = "[100.0, 1.48]") {
  return "title = \"CIEM flume\"\n"
         "[domain]\nlength = 100.0\ncell_size = 0.5\nlayers = " + std::to_string(layers) + "\n"
         "[bathymetry]\npoints = [[0.0, -2.5], [40.3, -2.5], " + beach_end + "]\n"
         "[wave]\ntype = \"regular\"\nheight = " + std::to_string(height) + "\nperiod = 4.25\n"
         "[physics]\nfriction = \"manning\"\nbreaking = true\nwetting_drying = true\n"
         "[time]\nduration = " + std::to_string(duration) + "\n" + extra;
}

TEST(CiemFlume, EightLayerKellerBoxRunsThroughBreakingAndRunUp) {
  const auto file = hycoast::CaseFile::from_string(ciem_case(8, 0.6, 120.0, ""), "ciem.toml");
  const hp::CaseSettings settings = hp::read_case(*file);
  hp::Solver solver(settings.model, settings.signal.get());
  const double still_shoreline = 40.3 + 2.5 * 15.0;
  double max_shoreline = 0.0, max_eta = 0.0;
  long breaking_cell_steps = 0;
  double max_height_offshore = 0.0, max_height_surf = 0.0;
  while (solver.time() < 120.0) {
    ASSERT_NO_THROW(solver.step(120.0 - solver.time())) << "t = " << solver.time();
    for (int i = 0; i < solver.cell_count(); ++i) {
      ASSERT_TRUE(std::isfinite(solver.eta(i)));
      breaking_cell_steps += solver.breaking(i);
      if (solver.depth(i) > 1e-3) {
        max_eta = std::max(max_eta, solver.eta(i));
        max_shoreline = std::max(max_shoreline, solver.cell_x(i));
      }
    }
    if (solver.time() > 60.0) {
      max_height_offshore = std::max(max_height_offshore, hp::eta_at(solver, 20.0));
      max_height_surf = std::max(max_height_surf, hp::eta_at(solver, 75.0));
    }
  }
  std::printf("CIEM 8 layers: %ld steps, max eta %.3f m, breaking cell-steps %ld, run-up to x = %.1f m "
              "(still shoreline %.1f m), crest at x=20: %.3f m, at x=75: %.3f m\n",
              solver.step_count(), max_eta, breaking_cell_steps, max_shoreline, still_shoreline,
              max_height_offshore, max_height_surf);
  EXPECT_GT(breaking_cell_steps, 0);                   // the waves broke
  EXPECT_GT(max_shoreline, still_shoreline + 2.0);     // and ran up the beach
  EXPECT_LT(max_eta, 0.6 * 2.5);                       // bounded: crests below the breaking limit
  EXPECT_LT(max_height_surf, max_height_offshore);     // energy dissipated in the surf zone
}

// Records eta at two gauges a quarter wavelength apart in front of x_h and
// separates incident and reflected waves (Goda & Suzuki 1976).
double reflection_at(const hp::ModelSetup& model, const hw::IncidentSignal& signal, double x_h,
                     double wavelength, double depth) {
  hp::Solver solver(model, &signal);
  hw::TimeSeries g1, g2;
  const double x1 = x_h - 0.25 * wavelength, x2 = x_h;
  while (solver.time() < 160.0) {
    solver.step(160.0 - solver.time());
    if (solver.time() < 60.0) continue;
    g1.time.push_back(solver.time());
    g1.value.push_back(hp::eta_at(solver, x1));
    g2.time.push_back(solver.time());
    g2.value.push_back(hp::eta_at(solver, x2));
  }
  return hw::separate_incident_reflected(g1, x1, g2, x2, depth, 9.81).reflection_coefficient;
}

TEST(IncidentOnly, BoundaryFileHoldsIncidentWavesAndOriginalBed) {
  const std::string directory = std::string(HYCOAST_BINARY_DIR) + "/tests/propagator/incident_only_out";
  std::filesystem::create_directories(directory);
  const std::string path = directory + "/boundary_x30.nc";
  std::filesystem::remove(path);
  const auto file = hycoast::CaseFile::from_string(
      ciem_case(2, 0.3, 160.0,
                "[output]\ninterval = 0.1\n[[hybridization]]\nx = 30.0\nname = \"MB\"\nfile = \"" + path + "\"\n",
                "[55.3, 2.5]"),  // a steep, reflective 1:3 beach behind the point
      "ciem_incident.toml");
  const hp::CaseSettings settings = hp::read_case(*file);
  hp::RunOptions options;
  options.quiet = true;
  options.command_line = "test_flume_runs";
  const hp::RunSummary summary = hp::run_case(settings, options);
  EXPECT_EQ(summary.runs(), 1);  // only the incident-only run: no gauges asked for

  const hycoast::boundary::BoundaryData data = hycoast::boundary::read_file(path);
  const auto& header = data.header;
  ASSERT_EQ(header.station_count(), 1u);
  EXPECT_DOUBLE_EQ(header.stations[0].x, 30.0);
  EXPECT_NEAR(header.stations[0].depth, 2.5, 1e-12);
  EXPECT_EQ(header.layer_count(), 2u);
  EXPECT_TRUE(header.provenance.incident_only);
  // The bed profile of the ORIGINAL domain (beach included), not the modified one.
  ASSERT_EQ(header.bed_x.size(), 3u);
  EXPECT_DOUBLE_EQ(header.bed_x.back(), 55.3);
  EXPECT_DOUBLE_EQ(header.bed_z.back(), 2.5);
  const double depth = 2.5;
  const double wavelength = hp::characteristic_wavelength(*settings.signal, depth, 9.81);
  EXPECT_GE(header.provenance.flat_extension_length, 2.0 * wavelength - 1e-9);
  EXPECT_GT(header.provenance.sponge_length, 0.0);
  EXPECT_EQ(header.provenance.case_text, settings.case_text);
  EXPECT_NEAR(data.time.back(), 160.0, 1e-9);

  // Reflection seen at the hybridization point: incident-only domain vs the real flume.
  double flat = 0.0, sponge = 0.0;
  const hp::ModelSetup incident =
      hp::incident_only_domain(settings.model, settings.hybridization[0], wavelength, &flat, &sponge);
  const double kr_incident = reflection_at(incident, *settings.signal, 30.0, wavelength, depth);
  const double kr_real = reflection_at(settings.model, *settings.signal, 30.0, wavelength, depth);
  std::printf("incident-only: Kr = %.4f (modified domain: flat %.1f m + sponge %.1f m), real beach Kr = %.4f\n",
              kr_incident, flat, sponge, kr_real);
  EXPECT_LT(kr_incident, 0.03);
  EXPECT_GT(kr_real, 0.1);  // the real beach does reflect: the check could fail
}

}  // namespace

// Validation against laboratory data (issue 3 acceptance; labels propagator, validation).
//  - Beji & Battjes (1993) case A, regular waves over a submerged bar: ARMAE of
//    eta at WG4..WG11 with one common time shift, 2 layers vs 1 layer.
//  - Synolakis (1987) solitary wave run-up on a 1:19.85 beach, H/d = 0.0185.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "flume_setup.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/propagator/outputs.hpp"
#include "hycoast/waves/analysis.hpp"
#include "hycoast/waves/incident_signal.hpp"

namespace hp = hycoast::propagator;
namespace hw = hycoast::waves;

namespace {

const std::string kData = std::string(HYCOAST_SOURCE_DIR) + "/tests/propagator/data/";

// Two columns per line; `scale` multiplies the second.
hw::TimeSeries read_columns(const std::string& path, double scale) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  hw::TimeSeries series;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double a = 0.0, b = 0.0;
    if (fields >> a >> b) {
      series.time.push_back(a);
      series.value.push_back(b * scale);
    }
  }
  return series;
}

struct BejiBattjesRun {
  std::vector<double> armae;  // per gauge WG4..WG11
  double mean = 0.0;
  double shift = 0.0;
};

const std::vector<std::string> kGaugeNames{"WG4", "WG5", "WG6", "WG7", "WG8", "WG9", "WG10", "WG11"};
const std::vector<double> kGaugeX{10.5, 12.5, 13.5, 14.5, 15.7, 17.3, 19.0, 21.0};

// The flume of case A: depth 0.40 m, the bar of the data README, a sponge at
// the end; second-order Stokes waves H = 0.02 m, T = 2.02 s at x = 0.
BejiBattjesRun beji_battjes(int layers) {
  const double depth = 0.4, period = 2.02;
  hp::ModelSetup setup;
  setup.length = 36.0;
  setup.cell_size = 0.02;
  setup.layer_fractions = hp::equal_layers(layers);
  setup.bathymetry.x = {0.0, 6.0, 12.0, 14.0, 17.0, 36.0};
  setup.bathymetry.z = {-0.4, -0.4, -0.1, -0.1, -0.4, -0.4};
  setup.physics.friction = hp::FrictionLaw::none;
  setup.wave_boundary = hp::WaveBoundary::weakly_reflective;
  setup.end_boundary = hp::EndBoundary::sponge;
  setup.sponge_width = 10.0;  // 2.7 wavelengths
  const auto file = hycoast::CaseFile::from_string(
      "type = \"stokes2\"\nheight = 0.02\nperiod = 2.02\nramp_periods = 2\n", "beji_battjes_wave.toml");
  const auto signal = hw::make_incident_signal(file->root(), depth, 9.81);
  hp::Solver solver(setup, signal.get());

  std::vector<hw::TimeSeries> model(kGaugeX.size()), data;
  for (const auto& name : kGaugeNames) data.push_back(read_columns(kData + "beji_battjes_1993_caseA/" + name + ".txt", 0.01));
  const double end = data[0].time.back() + period + 1.0;
  hp::testing::run_until(solver, end, [&](const hp::Solver& s) {
    if (s.time() < data[0].time.front() - 1.5 * period) return;
    for (std::size_t g = 0; g < kGaugeX.size(); ++g) {
      model[g].time.push_back(s.time());
      model[g].value.push_back(hp::eta_at(s, kGaugeX[g]));
    }
  });
  BejiBattjesRun run;
  // The data's time origin is arbitrary: one common shift for all gauges.
  run.shift = hw::best_common_shift(model, data, period, 0.01);
  for (std::size_t g = 0; g < kGaugeX.size(); ++g) {
    run.armae.push_back(hw::armae(model[g], data[g], {}, run.shift));
    run.mean += run.armae.back() / kGaugeX.size();
  }
  std::printf("Beji-Battjes case A, %d layer(s): shift %.3f s, mean ARMAE %.3f:", layers, run.shift, run.mean);
  for (std::size_t g = 0; g < kGaugeX.size(); ++g) std::printf(" %s %.3f", kGaugeNames[g].c_str(), run.armae[g]);
  std::printf("\n");
  return run;
}

TEST(BejiBattjes, TwoLayersMatchDataAndBeatOneLayerBehindTheBar) {
  const BejiBattjesRun two = beji_battjes(2);
  const BejiBattjesRun one = beji_battjes(1);
  EXPECT_LE(two.mean, 0.25);
  for (std::size_t g = 0; g < two.armae.size(); ++g) EXPECT_LE(two.armae[g], 0.40) << kGaugeNames[g];
  for (std::size_t g = 5; g < 8; ++g) EXPECT_LT(two.armae[g], one.armae[g]) << kGaugeNames[g];
}

// Synolakis (1987) / NTHMP BP4: a solitary wave H/d = 0.0185 starting at
// L = d arccosh(sqrt(20)) / gamma seaward of the toe of a 1:19.85 beach, in
// the lab depth d = 0.30 m; returns the maximum run-up R (m).
double synolakis_runup(double manning_n) {
  const double depth = 0.30, height = 0.0185 * depth, slope = 1.0 / 19.85;
  const double gamma = std::sqrt(3.0 * height / (4.0 * depth));
  const double toe = 40.0 * depth, shoreline = toe + depth / slope;
  const double start = toe - depth * std::acosh(std::sqrt(20.0)) / gamma;
  hp::ModelSetup setup;
  setup.length = shoreline + 0.3 * depth / slope;
  setup.cell_size = 0.05 * depth;
  setup.layer_fractions = hp::equal_layers(2);
  setup.bathymetry.x = {0.0, toe, setup.length};
  setup.bathymetry.z = {-depth, -depth, -depth + (setup.length - toe) * slope};
  setup.physics.friction = manning_n > 0.0 ? hp::FrictionLaw::manning : hp::FrictionLaw::none;
  setup.physics.manning_n = manning_n;
  setup.physics.wetting_drying = true;
  setup.wave_boundary = hp::WaveBoundary::wall;
  hp::Solver solver(setup, nullptr);
  hp::testing::set_solitary(solver, height, depth, start);
  const double time_scale = std::sqrt(depth / 9.81);
  double runup = 0.0;
  hp::testing::run_until(solver, 80.0 * time_scale, [&](const hp::Solver& s) {
    runup = std::max(runup, hp::testing::shoreline_elevation(s, 1e-4 * depth));
  });
  return runup / depth;
}

TEST(Synolakis, SolitaryRunUpWithinTenPercentOfLab) {
  // Lab run-up at H/d = 0.0185: the line through the measurements at H/d =
  // 0.018 and 0.019 (two each), i.e. their mean.
  const hp::testing::LabRunup lab_runs = hp::testing::synolakis_lab_runup(0.0185, 0.0006);
  ASSERT_GT(lab_runs.runs, 0);
  const double lab = lab_runs.runup_over_depth;
  const int count = lab_runs.runs;
  // The tank was glass-walled with a smooth beach: Manning's n = 0.010, the
  // textbook value for glass and smooth finished surfaces (Chow 1959, table 5-6).
  const double runup = synolakis_runup(0.010);
  // Without friction the run-up must follow the non-breaking theory of
  // Synolakis (1987, eq. 4.5): R/d = 2.831 sqrt(cot beta) (H/d)^(5/4).
  const double frictionless = synolakis_runup(0.0);
  const double theory = 2.831 * std::sqrt(19.85) * std::pow(0.0185, 1.25);
  std::printf("Synolakis H/d = 0.0185: run-up R/d = %.4f (n = 0.010), lab %.4f (%d runs), %+.1f%%; "
              "frictionless %.4f, theory %.4f (%+.1f%%)\n",
              runup, lab, count, 100.0 * (runup / lab - 1.0), frictionless, theory,
              100.0 * (frictionless / theory - 1.0));
  EXPECT_NEAR(runup / lab, 1.0, 0.10);
  EXPECT_NEAR(frictionless / theory, 1.0, 0.05);
}

}  // namespace

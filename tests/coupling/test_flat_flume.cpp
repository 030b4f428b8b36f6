// Acceptance of the coupling (issue 5) on the lab-scale flat flume of
// cases/flat_flume: regular waves H = 0.04 m, T = 1.5 s in d = 0.4 m.
// The propagator's own full-flume run is the reference; the hybrid is the
// SPH run driven by the incident-only boundary file at x_h = 5 m. Both flumes
// end in absorbing zones.
//
// CI budget (2 cores, all coupling tests under 4 minutes) allows SPH at d/6,
// d/8 and d/10 only; the d/20 run is the Makefile's (DP=0.02) and its
// numbers are in cases/flat_flume/RESULTS.md together with these. The SPH
// surface compared is the column-mass elevation (see elevation_at), the
// boundaries are mDBC, density diffusion is off (sph.toml). CI checks bounds
// measured at d/10 with a margin (named kCi... below, the measured numbers
// beside them), tighter than the issue's, and, as the issue asks, that:
//  - the phase stays within T/20 (here T/50) at 1, 2, 3 wavelengths;
//  - one boundary file drives the three dp values without being rewritten,
//    and the error shrinks as dp shrinks;
//  - MB drift over 50 periods of the real file stays below 2 dp (dp = d/20).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/sph/moving_boundary.hpp"
#include "hycoast/timeseries_writer.hpp"
#include "hycoast/waves/analysis.hpp"
#include "hycoast/waves/incident_signal.hpp"
#include "hycoast/waves/series_files.hpp"
#include "scene_case.hpp"

namespace {

namespace fs = std::filesystem;
using hycoast::waves::TimeSeries;
using hycoast::waves::Window;

const std::string kSource = HYCOAST_SOURCE_DIR;
const std::string kBinary = HYCOAST_BINARY_DIR;
const std::string kCase = kSource + "/cases/flat_flume";
constexpr double kPeriod = 1.5, kDepth = 0.4, kHeight = 0.04, kGravity = 9.81;
constexpr double kTimeOffset = 3.0;       // sph.toml: SPH t = 0 is the file's t = 3 s
const Window kWindow{12.0, 16.5};         // reference clock: last three periods of the SPH run
// Bounds for d/10, measured there (mDBC, no density diffusion, column-mass
// elevation, 2-core VM): ARMAE 0.036/0.045/0.070 at 1/2/3 L, height ratio
// 1.003/0.979/0.948, phase lag +0.003/+0.006/+0.004 T, window mean level
// within 0.3 mm of the reference's, crest/trough velocity 0.99-1.06 of the
// propagator's near the MB and 0.94-1.01 one wavelength in: the issue's
// bounds (ARMAE 0.15, height 10 %, phase T/20, velocity 10 %) hold at d/10.
constexpr double kCiArmaePerWavelength = 0.05;       // ARMAE < 0.05 n at n L
constexpr double kCiHeightLossPerWavelength = 0.03;  // H ratio >= 1 - 0.03 n at n L
constexpr double kCiPhaseLag = 1.0 / 50.0;           // periods
constexpr double kCiVelocityNearMb = 0.10;           // relative, crest and trough, x_h + 0.2 m
constexpr double kCiVelocityOneWavelength = 0.10;
constexpr double kCiMeanLevel = 1.0e-3;              // m, SPH window mean vs the reference's
constexpr double kCiStillWaterLevel = 0.5e-3;        // m, G4 before the first wave

using hycoast::testing::read_text;
using hycoast::testing::run_command;
std::string sph_case(double dp) { return hycoast::testing::scene_sph_case(kCase, dp); }

// Surface elevation of the gauge at x: the propagator's `eta` (volume per
// unit length over the bed), or the SPH gauges' `column_mass_elevation`, the
// same quantity (bed + fluid mass above the gauge / rho0). The SPH half-mass
// height (`surface_elevation`) is not compared: in still water it rises by
// dp/20 within 3 s (+2 mm at d/10) as the free-surface rows settle, and it
// read a +3.5 mm mean level under the waves at d/10 where the column mass and
// the reference agree to 0.5 mm (cases/flat_flume/RESULTS.md).
TimeSeries elevation_at(const std::string& path, double x) {
  std::vector<hycoast::waves::StationSeries> stations;
  try {
    stations = hycoast::waves::read_netcdf_series(path, "eta");
  } catch (const hycoast::InputError&) {
    stations = hycoast::waves::read_netcdf_series(path, "column_mass_elevation");
  }
  for (const auto& s : stations) {
    if (std::abs(s.x - x) < 1e-3) return s.series;
  }
  ADD_FAILURE() << path << ": no gauge at x = " << x;
  return {};
}

TimeSeries shifted(TimeSeries s, double shift) {
  for (double& t : s.time) t += shift;
  return s;
}

struct ElevationMetrics {
  double armae = 0, height_ratio = 0, lag_periods = 0;
  double mean_level = 0, reference_mean_level = 0;  // over the window (m)
};

double mean_in_window(const TimeSeries& s) {
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] >= kWindow.begin && s.time[i] <= kWindow.end) {
      sum += s.value[i];
      ++count;
    }
  }
  return count ? sum / count : NAN;
}

ElevationMetrics compare_elevation(const std::string& sph_gauges, const std::string& reference_gauges, double x) {
  const TimeSeries reference = elevation_at(reference_gauges, x);
  const TimeSeries model = shifted(elevation_at(sph_gauges, x), kTimeOffset);  // onto the reference clock
  ElevationMetrics m;
  m.armae = hycoast::waves::armae(model, reference, kWindow);
  const double band = 0.02 * kHeight;  // as wave_analysis: particle noise adds no waves
  const auto sm = hycoast::waves::zero_crossing_statistics(model, kWindow, band);
  const auto sr = hycoast::waves::zero_crossing_statistics(reference, kWindow, band);
  m.height_ratio = sm.mean_height / sr.mean_height;
  m.lag_periods = hycoast::waves::phase_lag(reference, model, kPeriod, kWindow) / kPeriod;
  m.mean_level = mean_in_window(model);
  m.reference_mean_level = mean_in_window(reference);
  return m;
}

struct VelocityRatio {
  std::string probe;
  double crest_ratio = 0, trough_ratio = 0;
};

// Crest and trough horizontal velocity, SPH probes against the propagator's
// layer velocities (the paper's Figure 8), from scripts/coupling_compare.py
// (the one implementation of this metric; its CSV table).
std::vector<VelocityRatio> velocity_ratios(const std::string& work, const std::string& sph_run) {
  const std::string csv = sph_run + "/velocity_ratios.csv";
  std::ostringstream command;
  command << HYCOAST_PYTHON << " " << kSource << "/scripts/coupling_compare.py --velocity-model " << sph_run
          << "/gauges_velocity.nc --velocity-reference " << work << "/reference_velocity_mb.nc --velocity-reference "
          << work << "/reference_velocity_L1.nc --shift " << kTimeOffset << " --window " << kWindow.begin << " "
          << kWindow.end << " --period " << kPeriod << " --velocity-csv " << csv;
  EXPECT_EQ(run_command(command.str()), 0);
  std::istringstream in(read_text(csv));
  std::vector<VelocityRatio> rows;
  std::string line;
  std::getline(in, line);  // header: probe,x,z,reference_crest,model_crest,crest_ratio,...,trough_ratio
  while (std::getline(in, line)) {
    std::vector<std::string> field;
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) field.push_back(cell);
    if (field.size() != 9) {
      ADD_FAILURE() << csv << ": expected 9 columns in '" << line << "'";
      continue;
    }
    rows.push_back({field[0], std::stod(field[5]), std::stod(field[8])});
  }
  return rows;
}

TEST(FlatFlume, HybridReproducesTheFullFlumeReference) {
  const std::string work = kBinary + "/tests/coupling/flat_flume";
  fs::remove_all(work);
  fs::create_directories(work);
  const std::string propagator = kBinary + "/wave_propagator/wave_propagator";
  const std::string sph = kBinary + "/sph_nearshore/sph_nearshore";

  // Stage one: the full-flume reference and the incident-only boundary file.
  ASSERT_EQ(run_command(propagator + " -q " + kCase + "/propagator.toml -o " + work), 0);
  const std::string boundary = work + "/boundary.nc";
  const std::string reference = work + "/reference_gauges.nc";
  const std::string boundary_hash = hycoast::sha256_hex(read_text(boundary));

  // Stage two at three spacings, all from the same boundary file.
  const double wavelength = 2.0 * M_PI / hycoast::waves::linear_wavenumber(2.0 * M_PI / kPeriod, kDepth, kGravity);
  const std::vector<double> spacings{kDepth / 6, kDepth / 8, kDepth / 10};
  std::vector<double> mean_armae;
  std::string finest;
  for (double dp : spacings) {
    const std::string name = "sph_dp" + std::to_string(dp);
    {
      std::ofstream(work + "/" + name + ".toml") << sph_case(dp);
    }
    ASSERT_EQ(run_command(sph + " -q " + work + "/" + name + ".toml -o " + work + "/" + name), 0) << "dp = " << dp;
    finest = work + "/" + name;
    double sum = 0;
    for (int n = 1; n <= 3; ++n) sum += compare_elevation(finest + "/gauges_elevation.nc", reference, 5.0 + n * wavelength).armae;
    mean_armae.push_back(sum / 3);
    RecordProperty("mean_armae_dp_" + std::to_string(dp), std::to_string(mean_armae.back()));
  }
  EXPECT_EQ(hycoast::sha256_hex(read_text(boundary)), boundary_hash) << "the boundary file must not be rewritten";
  EXPECT_LT(mean_armae[2], mean_armae[1]) << "d/10 must beat d/8";
  EXPECT_LT(mean_armae[1], mean_armae[0]) << "d/8 must beat d/6";

  // Surface elevation at 1, 2, 3 wavelengths from the MB, finest SPH run.
  for (int n = 1; n <= 3; ++n) {
    const double x = 5.0 + n * wavelength;
    const ElevationMetrics m = compare_elevation(finest + "/gauges_elevation.nc", reference, x);
    RecordProperty("armae_L" + std::to_string(n), std::to_string(m.armae));
    RecordProperty("height_ratio_L" + std::to_string(n), std::to_string(m.height_ratio));
    RecordProperty("lag_periods_L" + std::to_string(n), std::to_string(m.lag_periods));
    RecordProperty("mean_level_mm_L" + std::to_string(n), std::to_string(1e3 * m.mean_level));
    RecordProperty("reference_mean_level_mm_L" + std::to_string(n), std::to_string(1e3 * m.reference_mean_level));
    EXPECT_NEAR(m.mean_level, m.reference_mean_level, kCiMeanLevel) << n << " wavelengths from the MB";
    EXPECT_LT(m.armae, kCiArmaePerWavelength * n) << n << " wavelengths from the MB";
    EXPECT_GT(m.height_ratio, 1.0 - kCiHeightLossPerWavelength * n) << n << " wavelengths from the MB";
    EXPECT_LT(m.height_ratio, 1.10) << n << " wavelengths from the MB";
    EXPECT_LT(std::abs(m.lag_periods), kCiPhaseLag) << n << " wavelengths from the MB";
  }

  // Still water at G4 before the first wave reaches it (SPH t < 2.5 s; the
  // reference's set-down there is below 0.1 mm): the column-mass elevation
  // keeps the still-water level (measured at d/10: within 0.1 mm), where the
  // half-mass height rose by 1.6 mm (the free-surface rows settling).
  {
    const double x = 5.0 + 3 * wavelength;
    const TimeSeries model = elevation_at(finest + "/gauges_elevation.nc", x);
    const TimeSeries reference_g4 = elevation_at(reference, x);
    double worst = 0;
    for (std::size_t i = 0; i < model.time.size() && model.time[i] <= 2.5; ++i) {
      const double ref = hycoast::waves::interpolate(reference_g4, model.time[i] + kTimeOffset);
      worst = std::max(worst, std::abs(model.value[i] - ref));
    }
    RecordProperty("still_water_level_error_mm_L3", std::to_string(1e3 * worst));
    EXPECT_LT(worst, kCiStillWaterLevel) << "column-mass elevation at G4 before the waves arrive";
  }

  // Orbital velocity under crest and trough (the paper's Figure 8), at 0.1,
  // 0.2 and 0.3 m above the bed. (With DBC the probe 0.1 m above the bed,
  // inside the kernel support of the bed, read the trough 15 % low; with mDBC
  // 0.99.)
  const auto ratios = velocity_ratios(work, finest);
  EXPECT_EQ(ratios.size(), 6u) << "three probes at the MB and three one wavelength in";
  for (const VelocityRatio& r : ratios) {
    RecordProperty("u_crest_ratio_" + r.probe, std::to_string(r.crest_ratio));
    RecordProperty("u_trough_ratio_" + r.probe, std::to_string(r.trough_ratio));
    const double tolerance = r.probe.rfind("u_mb_", 0) == 0 ? kCiVelocityNearMb : kCiVelocityOneWavelength;
    EXPECT_NEAR(r.crest_ratio, 1.0, tolerance) << r.probe;
    EXPECT_NEAR(r.trough_ratio, 1.0, tolerance) << r.probe;
  }

  // MB drift over 50 periods of the real boundary file at dp = d/20.
  const double fine_dp = kDepth / 20;  // 20 whole rows: the fluid's row spacing is dp
  const auto case_file = hycoast::CaseFile::from_string(sph_case(fine_dp), work + "/drift.toml");
  const auto mb = hycoast::sph::MovingBoundary::from_case(case_file->root().table("moving_boundary"), fine_dp,
                                                          fine_dp, 4, [](double) { return -kDepth; });
  ASSERT_GE(mb->end_time(), 50 * kPeriod);
  double worst_mean = 0;
  for (std::size_t j = 0; j < mb->level_count(); ++j) {
    for (double t0 = 0; t0 + kPeriod <= 50 * kPeriod; t0 += kPeriod) {
      double mean = 0;
      const int samples = 60;
      for (int i = 0; i < samples; ++i) mean += mb->displacement(j, t0 + kPeriod * (i + 0.5) / samples);
      worst_mean = std::max(worst_mean, std::abs(mean / samples));
    }
  }
  RecordProperty("mb_max_excursion", std::to_string(mb->max_excursion()));
  RecordProperty("mb_worst_period_mean", std::to_string(worst_mean));
  EXPECT_LT(worst_mean, 2 * fine_dp) << mb->describe();
  // The stroke itself: linear theory's largest orbit a / tanh(kd), plus the 2 dp.
  const double stroke = 0.5 * kHeight / std::tanh(2 * M_PI / wavelength * kDepth);
  EXPECT_LT(mb->max_excursion(), stroke + 2 * fine_dp) << mb->describe();
}

}  // namespace

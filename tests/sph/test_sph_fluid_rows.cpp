// The fluid lattice holds the still-water volume the case asks for, whatever
// dp (SceneBuilder::add_fluid): a tank of depth d = 0.5 m at dp = 0.04 m
// (d/dp = 12.5) must hold rho0 d L of water per metre of width with its
// surface at z = 0, not dp/2 off (whole dp rows put it at -0.021 m). The rows
// are stretched to dz = d / round(d/dp), every particle weighs rho0 dp dz,
// and the walls and bed are laid on the same rows. A depth of whole dp keeps
// dz = dp exactly (the committed scenes are unchanged); several blocks and
// slopes round their rows to the deepest column's dz; a stretch beyond 5 % is
// reported with the dp values that avoid it.
#include <gtest/gtest.h>

#include <netcdf.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "hycoast/sph/run.hpp"
#include "sph_test_support.hpp"

using namespace hycoast::sph;

namespace {

constexpr double kLength = 0.8, kRho0 = 1000.0, kG = 9.81;

std::string tank(double depth, double dp, const std::string& boundary) {
  std::ostringstream s;
  s.precision(17);
  s << "[simulation]\ndp = " << dp << "\nduration = 1.0\n[physics]\nboundary = \"" << boundary
    << "\"\n[domain]\nx_min = 0.0\nx_max = " << kLength << "\nwall_top = 0.2\n[seabed]\nz = " << -depth
    << R"(
[[fluid]]
z_max = 0.0
[[gauge]]
name = "between_columns"
x = 0.4
[[gauge]]
name = "on_a_column"
x = 0.22
)";
  return s.str();
}

struct TankRun {
  long rows = 0;
  double row_spacing = 0, mass = 0;
  double initial_level = 0;  // worst |column-mass surface| at t = 0, m
  double settled_level = 0;  // worst over 1 s, m
  double speed = 0;          // max fluid speed over 1 s / sqrt(g d)
  bool same_count = false;
};

TankRun run_tank(double depth, double dp, const std::string& boundary) {
  omp_set_num_threads(1);
  CaseSetup setup = sph_test::setup_from_text(tank(depth, dp, boundary));
  const GaugeSampler sampler(setup.gauges, setup.bed);
  Solver solver(std::move(setup.scene));
  const int fluid = solver.fluid_count();
  TankRun run;
  run.row_spacing = solver.scene().fluid_row_spacing;
  run.rows = std::lround(fluid * dp / kLength);
  run.mass = solver.fluid_mass();
  for (double eta : sampler.sample(solver).column_surface) run.initial_level = std::max(run.initial_level, std::fabs(eta));
  const double speed_scale = std::sqrt(kG * depth);
  for (int k = 1; k <= 10; ++k) {
    while (solver.time() < 0.1 * k - 1e-12) solver.step(0.1 * k - solver.time());
    for (double eta : sampler.sample(solver).column_surface) run.settled_level = std::max(run.settled_level, std::fabs(eta));
    const auto& p = solver.particles();
    for (int i = solver.boundary_count(); i < solver.particle_count(); ++i)
      run.speed = std::max(run.speed, std::hypot(p.vx[i], p.vz[i]) / speed_scale);
  }
  run.same_count = solver.fluid_count() == fluid;
  std::cout << boundary << ", d " << depth << " m, dp " << dp << " m: " << run.rows << " rows of " << run.row_spacing
            << " m, mass " << run.mass << " kg/m (rho0 d L " << kRho0 * depth * kLength
            << "), worst column-mass |eta| at t = 0 " << run.initial_level << " m, over 1 s " << run.settled_level
            << " m, max speed / sqrt(g d) " << run.speed << "\n";
  return run;
}

// d/dp = 12.5: 13 rows of d/13 (12 rows of dp held 0.48 m, the gauges read -0.021 m).
void check_tank_holds_its_volume(const std::string& boundary, double speed_limit) {
  const double depth = 0.5, dp = 0.04;
  const TankRun run = run_tank(depth, dp, boundary);
  ::testing::Test::RecordProperty("initial_level_error_m", std::to_string(run.initial_level));
  ::testing::Test::RecordProperty("settled_level_error_m", std::to_string(run.settled_level));
  EXPECT_EQ(run.rows, 13);
  EXPECT_DOUBLE_EQ(run.row_spacing, depth / 13);
  EXPECT_NEAR(run.mass, kRho0 * depth * kLength, 1e-12 * kRho0 * depth * kLength);
  // The column-mass gauge reads the particles' volume within its kernel-sum
  // error (about dp/35 either side of a column at h/dp = 1.41).
  EXPECT_LT(run.initial_level, dp / 20);
  EXPECT_LT(run.settled_level, dp / 10);
  EXPECT_LT(run.speed, speed_limit);
  EXPECT_TRUE(run.same_count);
}

}  // namespace

TEST(SphFluidRows, TankOfHalfARowMoreHoldsItsVolumeDbc) {
  // The still-water criterion of test_sph_still_water: below 1 % of sqrt(g d).
  check_tank_holds_its_volume("dbc", 0.01);
}

TEST(SphFluidRows, TankOfHalfARowMoreHoldsItsVolumeModifiedDbc) {
  // mDBC at d/dp = 12 stirs its surface corners to 0.05 sqrt(g d) on whole
  // rows already (0.48 m): the stretched rows must add nothing to it.
  const TankRun whole = run_tank(0.48, 0.04, "mdbc");
  EXPECT_DOUBLE_EQ(whole.row_spacing, 0.04);
  check_tank_holds_its_volume("mdbc", 1.2 * whole.speed);
}

TEST(SphFluidRows, WholeRowsKeepTheSquareLatticeExactly) {
  // 0.48 / 0.04 is 11.999999999999998 in binary: still dz = dp, bit for bit.
  const CaseSetup setup = sph_test::setup_from_text(tank(0.48, 0.04, "dbc"));
  EXPECT_EQ(setup.scene.fluid_row_spacing, setup.scene.particle_spacing);
  EXPECT_EQ(setup.scene.particle_mass(), kRho0 * 0.04 * 0.04);
  EXPECT_TRUE(setup.fluid_rows.empty());
  EXPECT_TRUE(setup.warnings.empty());
}

TEST(SphFluidRows, BlocksAndSlopesRoundToTheDeepestColumnsRows) {
  // A flat bed 0.5 m deep, then a 1:4 beach from x = 0.4 m; a second block
  // (a pond up to z = 0.1 m on the beach beyond x = 1.2 m, 0.3-0.4 m deep)
  // takes the first block's rows.
  const double dp = 0.04, dz = 0.5 / 13;
  const CaseSetup setup = sph_test::setup_from_text(R"(
[simulation]
dp = 0.04
duration = 1.0
[domain]
x_min = 0.0
x_max = 1.6
wall_top = 0.8
[seabed]
points = [[0.0, -0.5], [0.4, -0.5], [2.4, 0.0]]
[[fluid]]
x_max = 0.8
z_max = 0.0
[[fluid]]
x_min = 1.2
z_max = 0.1
)");
  const Scene& scene = setup.scene;
  EXPECT_DOUBLE_EQ(scene.fluid_row_spacing, dz);
  EXPECT_DOUBLE_EQ(scene.particle_mass(), kRho0 * dp * dz);
  EXPECT_NE(setup.fluid_rows.find("13 rows fill the 0.5 m deep still water of fluid[0]"), std::string::npos)
      << setup.fluid_rows;
  // Every column's rows are dz apart from the bed up; its surface (top
  // particle + dz/2) is its block's z_max within dz/2, exactly where the
  // bed is flat, and on average over the slopes.
  const auto& p = scene.particles;
  std::map<double, std::vector<double>> columns;
  for (std::size_t i = scene.boundary_count; i < p.size(); ++i) columns[p.x[i]].push_back(p.z[i]);
  double worst_row = 0, worst_surface = 0, worst_flat = 0, slope_error[2] = {0, 0};
  int slope_columns[2] = {0, 0};
  for (auto& [x, z] : columns) {
    std::sort(z.begin(), z.end());
    const int block = x < 1.0 ? 0 : 1;
    const double z_max = block == 0 ? 0.0 : 0.1;
    const double bed = x < 0.4 ? -0.5 : -0.5 + (x - 0.4) / 4;
    worst_row = std::max(worst_row, std::fabs(z.front() - (bed + dz / 2)));
    for (std::size_t j = 1; j < z.size(); ++j) worst_row = std::max(worst_row, std::fabs(z[j] - z[j - 1] - dz));
    const double surface = z.back() + dz / 2;
    worst_surface = std::max(worst_surface, std::fabs(surface - z_max));
    if (x < 0.4) {
      worst_flat = std::max(worst_flat, std::fabs(surface - z_max));
    } else {
      slope_error[block] += surface - z_max;
      ++slope_columns[block];
    }
  }
  EXPECT_LT(worst_row, 1e-12);
  EXPECT_LE(worst_surface, dz / 2 + 1e-12);
  EXPECT_LT(worst_flat, 1e-12);
  // The rounding errors cancel over the slopes (10 columns each): mean within dz/8.
  ASSERT_EQ(slope_columns[0], 10);
  ASSERT_EQ(slope_columns[1], 10);
  EXPECT_LT(std::fabs(slope_error[0] / slope_columns[0]), dz / 8);
  EXPECT_LT(std::fabs(slope_error[1] / slope_columns[1]), dz / 8);
  // The bed under the flat part lies on the same rows, (k + 1/2) dz below it.
  double worst_bed = 0;
  for (int i = 0; i < scene.boundary_count; ++i)
    if (p.x[i] > 0.1 && p.x[i] < 0.38) {
      const double rows_below = (-0.5 - p.z[i]) / dz - 0.5;
      worst_bed = std::max(worst_bed, std::fabs(rows_below - std::round(rows_below)));
    }
  EXPECT_LT(worst_bed, 1e-9);
}

TEST(SphFluidRows, PistonPaddleStandsOnTheFluidRows) {
  // The tank's left wall replaced by a piston at rest: its paddle rows are
  // level with the fluid's (bed + (j + 1/2) dz), and the water stays still.
  omp_set_num_threads(1);
  const double depth = 0.5, dz = depth / 13;
  std::string text = tank(depth, 0.04, "dbc");
  text.replace(text.find("[domain]\n"), 9, "[domain]\nleft_wall = false\n");
  text += "[[piston]]\nx = 0.0\nstroke = 0.0\nperiod = 1.0\n";
  CaseSetup setup = sph_test::setup_from_text(text);
  ASSERT_EQ(setup.scene.bodies.size(), 2u);
  const Body& paddle = setup.scene.bodies[1];
  double worst_row = 0;
  for (double z : paddle.rest_z) {
    const double rows_up = (z + depth) / dz - 0.5;
    worst_row = std::max(worst_row, std::fabs(rows_up - std::round(rows_up)));
  }
  EXPECT_LT(worst_row, 1e-9);
  Solver solver(std::move(setup.scene));
  const int fluid = solver.fluid_count();
  double worst_speed = 0;
  while (solver.time() < 1.0 - 1e-12) {
    solver.step(1.0 - solver.time());
    if (solver.steps() % 50) continue;
    const auto& p = solver.particles();
    for (int i = solver.boundary_count(); i < solver.particle_count(); ++i)
      worst_speed = std::max(worst_speed, std::hypot(p.vx[i], p.vz[i]) / std::sqrt(kG * depth));
  }
  std::cout << "piston at rest, d/dp = 12.5: max speed / sqrt(g d) " << worst_speed << "\n";
  EXPECT_LT(worst_speed, 0.01);
  EXPECT_EQ(solver.fluid_count(), fluid);
}

TEST(SphFluidRows, StretchBeyondFivePercentIsReportedWithBetterSpacings) {
  // dp = 0.15 m in 0.5 m of water: 3 rows of 0.1667 m, 11 % from dp.
  const CaseSetup setup = sph_test::setup_from_text(tank(0.5, 0.15, "dbc"), "coarse.toml");
  ASSERT_EQ(setup.warnings.size(), 1u);
  const std::string& w = setup.warnings[0];
  std::cout << "warning: " << w << "\n";
  for (const char* part : {"coarse.toml", "[[fluid]] block fluid[0]", "11.11 %", "0.1667 (3 rows)", "0.125 (4 rows)",
                           "0.05 (10 rows)"})
    EXPECT_NE(w.find(part), std::string::npos) << "'" << part << "' in: " << w;
  const std::string text = estimate(setup, 1);
  EXPECT_NE(text.find("fluid rows 0.1667 m apart"), std::string::npos) << text;
  EXPECT_NE(text.find("warning: coarse.toml"), std::string::npos) << text;
  // Within 5 %: the summary says it, no warning.
  const CaseSetup fine = sph_test::setup_from_text(tank(0.5, 0.04, "dbc"));
  EXPECT_TRUE(fine.warnings.empty());
  EXPECT_NE(fine.fluid_rows.find("fluid rows 0.03846 m apart (dp 0.04 m stretched by -3.8 %"), std::string::npos)
      << fine.fluid_rows;
}

TEST(SphFluidRows, StretchedSceneRestartsBitIdenticalAndSaysItsRows) {
  // A checkpoint holds positions, not the mass: the restart rebuilds the
  // scene from the case, rows and mass included, and continues bit for bit.
  omp_set_num_threads(1);
  std::string text = tank(0.5, 0.04, "mdbc");
  text.replace(text.find("duration = 1.0"), 14, "duration = 0.2");
  text += "[output]\ngauge_interval = 0.02\n";
  const std::string root = std::string(HYCOAST_BINARY_DIR) + "/tests/sph/fluid_rows_restart";
  std::filesystem::remove_all(root);
  auto run = [&](const std::string& out, std::int64_t steps, const std::string& restart) {
    RunOptions options;
    options.output_directory = root + "/" + out;
    options.quiet = true;
    options.checkpoint_after_steps = steps;
    options.restart_path = restart;
    return run_case(sph_test::setup_from_text(text), options);
  };
  const RunSummary straight = run("straight", 0, "");
  const RunSummary first = run("segments", 200, "");
  ASSERT_TRUE(first.checkpointed);
  const RunSummary second = run("segments", 0, first.checkpoint_path);
  EXPECT_FALSE(second.checkpointed);
  EXPECT_EQ(second.steps, straight.steps);
  EXPECT_EQ(second.interactions, straight.interactions);
  EXPECT_NE(straight.line.find("; fluid rows 0.03846 m apart"), std::string::npos) << straight.line;
  auto column_mass = [&](const std::string& out) {
    const std::string path = root + "/" + out + "/gauges_elevation.nc";
    int id = -1, var = -1;
    std::size_t length = 0;
    EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id), NC_NOERR) << path;
    EXPECT_EQ(nc_inq_varid(id, "column_mass_elevation", &var), NC_NOERR);
    EXPECT_EQ(nc_inq_attlen(id, NC_GLOBAL, "fluid_row_spacing_m", &length), NC_NOERR) << path;
    int dims[2];
    std::size_t n[2] = {0, 0};
    nc_inq_vardimid(id, var, dims);
    nc_inq_dimlen(id, dims[0], &n[0]);
    nc_inq_dimlen(id, dims[1], &n[1]);
    std::vector<double> values(n[0] * n[1]);
    nc_get_var_double(id, var, values.data());
    nc_close(id);
    return values;
  };
  const std::vector<double> a = column_mass("straight"), b = column_mass("segments");
  EXPECT_EQ(a.size(), 2u * 11u);
  EXPECT_TRUE(a == b) << "the continued run's column-mass elevation differs from the uninterrupted run's";
  double worst = 0;
  for (double eta : a) worst = std::max(worst, std::fabs(eta));
  EXPECT_LT(worst, 0.04 / 10);
}

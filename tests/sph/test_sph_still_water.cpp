// Still water in a tank (issue 4 acceptance): depth d = 0.5 m, dp = 0.01 m,
// 5 s. The bed pressure stays within 5% of rho g d, the fluid stays still
// (max speed below 1% of sqrt(g d)), no particle crosses a wall, and the
// energy does not grow. The tank is 0.2 m long (20 particle columns) to keep
// CI fast: the criteria are local, the walls at both ends are the severest part.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "sph_test_support.hpp"

using namespace hycoast::sph;

namespace {

void check_still_water(const std::string& boundary) {
  omp_set_num_threads(1);
  const double depth = 0.5, g = 9.81, rho0 = 1000.0, length = 0.2;
  CaseSetup setup = sph_test::setup_from_text(R"(
[simulation]
dp = 0.01
duration = 5.0
[physics]
boundary = ")" + boundary + R"("
[domain]
x_min = 0.0
x_max = 0.2
wall_top = 0.6
[seabed]
z = -0.5
[[fluid]]
z_max = 0.0
[[gauge]]
name = "bed"
type = "pressure"
x = 0.1
z = -0.5
)");
  const GaugeSampler sampler(setup.gauges, setup.bed);
  Solver solver(std::move(setup.scene));
  const int fluid = solver.fluid_count();
  const double e0 = solver.energy().total();
  const double potential_scale = solver.fluid_mass() * g * depth;  // m g d of the column
  double worst_pressure = 0, worst_speed = 0, worst_energy = -1e300;
  bool crossed = false;
  const double speed_scale = std::sqrt(g * depth);
  const double p_ref = rho0 * g * depth;
  for (int k = 1; k <= 50; ++k) {
    while (solver.time() < 0.1 * k - 1e-12) solver.step(0.1 * k - solver.time());
    const GaugeReading r = sampler.sample(solver);
    worst_pressure = std::max(worst_pressure, std::fabs(r.pressure[0] - p_ref) / p_ref);
    const auto& p = solver.particles();
    for (int i = solver.boundary_count(); i < solver.particle_count(); ++i) {
      worst_speed = std::max(worst_speed, std::hypot(p.vx[i], p.vz[i]) / speed_scale);
      if (p.x[i] < 0.0 || p.x[i] > length || p.z[i] < -depth) crossed = true;
    }
    worst_energy = std::max(worst_energy, (solver.energy().total() - e0) / potential_scale);
  }
  ::testing::Test::RecordProperty("worst_bed_pressure_error", std::to_string(worst_pressure));
  ::testing::Test::RecordProperty("worst_speed_over_sqrt_gd", std::to_string(worst_speed));
  std::cout << boundary << ": worst bed pressure error " << worst_pressure << ", max speed / sqrt(gd) "
            << worst_speed << ", energy growth / (m g d) " << worst_energy << "\n";
  EXPECT_LT(worst_pressure, 0.05);
  EXPECT_LT(worst_speed, 0.01);
  EXPECT_FALSE(crossed);
  EXPECT_EQ(solver.fluid_count(), fluid);
  EXPECT_EQ(solver.removed_count(), 0);
  // Settling converts a little potential energy; it must never be created.
  EXPECT_LT(worst_energy, 1e-4);
}

}  // namespace

TEST(SphStillWater, DynamicBoundaryHoldsStillWater) { check_still_water("dbc"); }

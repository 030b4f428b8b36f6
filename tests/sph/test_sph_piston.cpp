// Piston wavemaker against linear wavemaker theory (Biesel 1951): H/S =
// 2 (cosh 2kd - 1) / (sinh 2kd + 2kd). Depth d = 0.2 m, T = 1 s (kd = 1.04,
// L = 1.21 m), stroke S = 0.03 m (H = 0.030 m, H/L = 0.025, so second-order
// effects on H are a few per cent), dp = d/12, with the seed paper's best
// kernel, h/dp = 2.12 (coefh 1.5, four boundary layers). Waves are measured
// at 0.5 L - 1 L from the paddle (evanescent modes decay as exp(-pi x/d) and
// are gone there) over t = 3..6 s, after the 2 s ramp.
// The 8-12% deficit this test once documented (at every dp and stroke) was
// the kernel: with the default coefh 1.0 (h/dp = 1.41) the waves are 13-17%
// below Biesel at d/15 and 8 s (first harmonic 0.87/0.87/0.84 of Biesel),
// with h/dp = 2.12 0.95-0.97 (column mass) and 0.98-1.0 (half-mass height);
// at d/12 (this test) 0.96/0.95/0.94 and 0.99/0.98/0.98 at G1/G2/G3.
// Both SPH surface gauges are checked: the column-mass elevation (bed +
// fluid mass above the gauge / rho0) within 10 % of Biesel, the half-mass
// height within 6 %; a wrong stroke, ramp or velocity (factor 2, a missing
// ramp derivative) fails either, and the period must match to 3%.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>

#include "hycoast/linear_dispersion.hpp"
#include "hycoast/sph/piston.hpp"
#include "hycoast/waves/analysis.hpp"
#include "sph_test_support.hpp"

using namespace hycoast::sph;

TEST(SphPiston, WaveHeightFollowsBiesel) {
  omp_set_num_threads(1);
  const double d = 0.2, period = 1.0, stroke = 0.03, g = 9.81;
  CaseSetup setup = sph_test::setup_from_text(R"(
[simulation]
dp = 0.0166666666667
duration = 6.0
[physics]
boundary = "mdbc"
boundary_viscosity_factor = 0.0
coefh = 1.5
boundary_layers = 4
[domain]
x_min = 0.0
x_max = 3.0
wall_top = 0.35
left_wall = false
[seabed]
z = -0.2
[[fluid]]
z_max = 0.0
[[piston]]
x = 0.0
stroke = 0.03
period = 1.0
ramp = 2.0
[[damping]]
x_start = 1.8
x_end = 3.0
rate = 20.0
[[gauge]]
name = "G1"
x = 0.6
[[gauge]]
name = "G2"
x = 0.9
[[gauge]]
name = "G3"
x = 1.2
)");
  const GaugeSampler sampler(setup.gauges, setup.bed);
  Solver solver(std::move(setup.scene));
  const sph_test::GaugeRecord record = sph_test::run_with_gauges(solver, sampler, 6.0, 0.01);
  const double k = hycoast::linear_wavenumber(2 * M_PI / period, d, g);
  const double expected = stroke * biesel_height_ratio(k * d);
  for (int gauge = 0; gauge < 3; ++gauge) {
    hycoast::waves::TimeSeries half_mass, column_mass;
    for (std::size_t i = 0; i < record.time.size(); ++i) {
      half_mass.time.push_back(record.time[i]);
      half_mass.value.push_back(record.readings[i].surface[gauge]);
      column_mass.time.push_back(record.time[i]);
      column_mass.value.push_back(record.readings[i].column_surface[gauge]);
    }
    const auto column = hycoast::waves::zero_crossing_statistics(column_mass, {3.0, 6.0});
    const auto half = hycoast::waves::zero_crossing_statistics(half_mass, {3.0, 6.0});
    std::cout << "G" << gauge + 1 << ": H " << column.mean_height << " m (column mass), " << half.mean_height
              << " m (half mass), Biesel " << expected << " m; T " << column.mean_period << " s over "
              << column.wave_count << " waves\n";
    EXPECT_GE(column.wave_count, 2);
    EXPECT_NEAR(column.mean_height, expected, 0.10 * expected) << "gauge G" << gauge + 1 << ", column mass";
    EXPECT_NEAR(half.mean_height, expected, 0.06 * expected) << "gauge G" << gauge + 1 << ", half mass";
    EXPECT_NEAR(column.mean_period, period, 0.03 * period);
  }
}

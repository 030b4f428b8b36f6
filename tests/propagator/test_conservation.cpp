// Conservation, balance and bore propagation (issue 3 acceptance):
//  - a solitary wave (A/d = 0.1) on a flat bed keeps its amplitude within 2%
//    over 50 depths, and the closed basin conserves volume to round-off;
//  - still water over a beach with a dry part stays still (well-balanced);
//  - a dam break on a dry bed (hydrostatic, 1 layer) runs at Ritter's
//    front speed 2 sqrt(g h0).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "flume_setup.hpp"

namespace hp = hycoast::propagator;

namespace {

constexpr double kGravity = 9.81;

// Volume with compensated (Kahan) summation so that the check sees the scheme's
// round-off, not the summation's.
double exact_volume(const hp::Solver& s) {
  double sum = 0.0, carry = 0.0;
  for (int i = 0; i < s.cell_count(); ++i) {
    const double y = s.depth(i) * s.cell_size() - carry;
    const double t = sum + y;
    carry = (t - sum) - y;
    sum = t;
  }
  return sum;
}

TEST(SolitaryWave, AmplitudeKeptOverFiftyDepthsAndVolumeConserved) {
  const double depth = 1.0, height = 0.1 * depth;
  hp::Solver solver(hp::testing::flat_basin(80.0 * depth, depth, 0.1 * depth, 2), nullptr);
  hp::testing::set_solitary(solver, height, depth, 10.0 * depth);
  const double volume0 = exact_volume(solver);
  const double c = std::sqrt(kGravity * (depth + height));
  double worst_volume = 0.0;
  hp::testing::run_until(solver, 50.0 * depth / c, [&](const hp::Solver& s) {
    worst_volume = std::max(worst_volume, std::abs(exact_volume(s) / volume0 - 1.0));
  });
  double crest = -1.0, crest_x = 0.0;
  for (int i = 0; i < solver.cell_count(); ++i) {
    if (solver.eta(i) > crest) {
      crest = solver.eta(i);
      crest_x = solver.cell_x(i);
    }
  }
  std::printf("solitary: crest %.5f m (A = %.3f m, %+.2f%%) at x = %.2f m (expected %.2f), volume error %.2e\n",
              crest, height, 100.0 * (crest / height - 1.0), crest_x, 60.0 * depth, worst_volume);
  EXPECT_NEAR(crest / height, 1.0, 0.02);
  EXPECT_NEAR(crest_x, 60.0 * depth, 1.0 * depth);  // travelled 50 d at c = sqrt(g (d + A))
  EXPECT_LT(worst_volume, 1e-12);
}

// A flat part then a 1:10 beach that rises out of the water, with every effect
// a beach run uses switched on: nothing may move.
TEST(WellBalanced, StillWaterOverBeachWithDryPartStaysStill) {
  hp::ModelSetup setup = hp::testing::flat_basin(20.0, 1.0, 0.1, 4);
  setup.bathymetry.x = {0.0, 10.0, 20.0};
  setup.bathymetry.z = {-1.0, -1.0, 0.5};
  setup.physics.wetting_drying = true;
  setup.physics.breaking = true;
  setup.physics.friction = hp::FrictionLaw::manning;
  setup.physics.viscosity = hp::ViscosityModel::smagorinsky;
  setup.wave_boundary = hp::WaveBoundary::weakly_reflective;  // with no incoming waves
  hp::Solver solver(setup, nullptr);
  int dry = 0;
  for (int i = 0; i < solver.cell_count(); ++i) dry += solver.depth(i) <= 0.0;
  ASSERT_GT(dry, 10);
  double max_u = 0.0, max_eta = 0.0;
  hp::testing::run_until(solver, 60.0, [&](const hp::Solver& s) {
    for (int j = 0; j <= s.cell_count(); ++j) {
      for (int k = 0; k < s.layer_count(); ++k) max_u = std::max(max_u, std::abs(s.u(j, k)));
    }
    for (int i = 0; i < s.cell_count(); ++i) {
      if (s.depth(i) > 0.0) max_eta = std::max(max_eta, std::abs(s.eta(i)));
    }
  });
  std::printf("well-balanced: max |u| = %.3e m/s, max |eta| (wet) = %.3e m over %ld steps\n", max_u, max_eta,
              solver.step_count());
  EXPECT_LT(max_u, 1e-10);
  EXPECT_LT(max_eta, 1e-10);
}

TEST(DamBreak, DryBedFrontRunsAtRitterSpeed) {
  // The tip of the front is where the first-order upwind transport of
  // momentum smears the velocity maximum, so the front speed converges slowly
  // with the grid: -11.4% at dx = h0/10, -8.2% at h0/20, -6.0% at h0/40,
  // -4.4% at h0/160 (measured with this test). The 5% is met at h0/160.
  const double h0 = 1.0, dam = 20.0;
  hp::ModelSetup setup = hp::testing::flat_basin(60.0, h0, h0 / 160.0, 1, /*nonhydrostatic=*/false);
  setup.physics.wetting_drying = true;
  hp::Solver solver(setup, nullptr);
  std::vector<double> eta(solver.cell_count());
  for (int i = 0; i < solver.cell_count(); ++i) eta[i] = solver.cell_x(i) < dam ? 0.0 : -h0;
  solver.set_state(eta, {}, {});
  // The front: the last cell deeper than 1e-4 h0. In Ritter's solution the
  // depth h/h0 = (2 - x/(c0 t))^2 / 9 is self-similar, so this contour moves at
  // c0 (2 - 3 sqrt(1e-4)) = 0.985 * 2 c0; the speed between two times after the
  // start-up removes the offset of the smeared start.
  auto front = [&](const hp::Solver& s) {
    double x = dam;
    for (int i = 0; i < s.cell_count(); ++i) {
      if (s.depth(i) > 1e-4 * h0) x = s.cell_x(i);
    }
    return x;
  };
  hp::testing::run_until(solver, 2.0, [](const hp::Solver&) {});
  const double x1 = front(solver), t1 = solver.time();
  hp::testing::run_until(solver, 6.0, [](const hp::Solver&) {});
  const double x2 = front(solver), t2 = solver.time();
  const double speed = (x2 - x1) / (t2 - t1);
  const double ritter = 2.0 * std::sqrt(kGravity * h0);
  std::printf("dam break: front speed %.3f m/s, Ritter 2 sqrt(g h0) = %.3f m/s (%+.2f%%)\n", speed, ritter,
              100.0 * (speed / ritter - 1.0));
  EXPECT_NEAR(speed / ritter, 1.0, 0.05);
}

}  // namespace

namespace {

// A constant horizontal eddy viscosity nu damps a long standing wave: with
// du/dt = ... + nu d2u/dx2 acting on the velocity only (half the energy), the
// amplitude decays as exp(-nu k^2 t / 2). The scheme itself (forward-backward,
// linear regime) adds no damping of its own, so the measured rate is the
// viscosity's.
TEST(Viscosity, ConstantEddyViscosityDampsStandingWaveAtTheoreticalRate) {
  const double depth = 1.0, length = 20.0, nu = 0.05, amplitude = 1e-4;
  hp::ModelSetup setup = hp::testing::flat_basin(length, depth, 0.1, 1, /*nonhydrostatic=*/false);
  setup.physics.viscosity = hp::ViscosityModel::constant;
  setup.physics.eddy_viscosity = nu;
  hp::Solver solver(setup, nullptr);
  const double k = 2.0 * M_PI / length;
  std::vector<double> eta(solver.cell_count());
  for (int i = 0; i < solver.cell_count(); ++i) eta[i] = amplitude * std::cos(k * solver.cell_x(i));
  solver.set_state(eta, {}, {});
  const double period = length / std::sqrt(kGravity * depth);
  // Amplitude = the largest |eta| at the wall over the last period of the run:
  // the crest at t = 9 T, the earliest (least damped) of the last period's extremes.
  double late = 0.0;
  const double end = 10.0 * period;
  hp::testing::run_until(solver, end, [&](const hp::Solver& s) {
    if (s.time() > end - period) late = std::max(late, std::abs(s.eta(0)));
  });
  const double expected = std::exp(-nu * k * k * (end - period) / 2.0);
  const double measured = late / (amplitude * std::cos(k * solver.cell_x(0)));
  std::printf("viscosity: amplitude ratio after 10 periods %.4f, theory exp(-nu k^2 t / 2) = %.4f\n", measured,
              expected);
  EXPECT_NEAR(std::log(measured) / std::log(expected), 1.0, 0.05);
}

}  // namespace

namespace {

// Bottom friction on a uniform current U0 in a long flat basin: far from the
// walls (before their waves arrive, t < L / (2 sqrt(g d))) the flow obeys
// dU/dt = -c_f U |U| / h, so U(t) = U0 / (1 + c_f U0 t / h), with
// c_f = g n^2 / h^(1/3) (Manning) or g / C^2 (Chezy).
void check_friction_decay(hp::FrictionLaw law, double coefficient, double expected_cf) {
  const double depth = 1.0, length = 200.0, u0 = 0.5, t_end = 20.0;
  hp::ModelSetup setup = hp::testing::flat_basin(length, depth, 0.5, 2, /*nonhydrostatic=*/false);
  setup.physics.friction = law;
  setup.physics.manning_n = coefficient;
  setup.physics.chezy = coefficient;
  hp::Solver solver(setup, nullptr);
  const int N = solver.cell_count(), K = solver.layer_count();
  std::vector<double> u((N + 1) * K, u0);
  for (int k = 0; k < K; ++k) u[k] = u[N * K + k] = 0.0;  // walls
  solver.set_state(std::vector<double>(N, 0.0), u, {});
  hp::testing::run_until(solver, t_end, [](const hp::Solver&) {});
  const double measured = solver.depth_averaged_u(N / 2);
  const double theory = u0 / (1.0 + expected_cf * u0 * t_end / depth);
  std::printf("friction: U(%.0f s) = %.5f m/s, theory %.5f m/s (%+.3f%%)\n", t_end, measured, theory,
              100.0 * (measured / theory - 1.0));
  EXPECT_NEAR(measured / theory, 1.0, 0.005);
}

TEST(Friction, ManningDecayOfUniformCurrent) {
  check_friction_decay(hp::FrictionLaw::manning, 0.03, kGravity * 0.03 * 0.03 / std::cbrt(1.0));
}

TEST(Friction, ChezyDecayOfUniformCurrent) {
  check_friction_decay(hp::FrictionLaw::chezy, 30.0, kGravity / (30.0 * 30.0));
}

}  // namespace

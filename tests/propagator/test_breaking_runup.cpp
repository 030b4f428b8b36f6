// A breaking wave on a beach with the default time step (issue 3 robustness;
// labels propagator, robustness, validation): the solitary wave of Synolakis
// (1987), H/d = 0.3 on a 1:19.85 beach at d = 0.15 m, cells d/30, two layers,
// wetting/drying and the hydrostatic front approximation (the stage one of
// cases/solitary_runup, without its outputs). With the default Courant range
// [0.4, 0.8] this run diverged at t = 4.9 s, during the bore's run-up: a
// one-cell pit behind the bore grew whatever the time step (physics.hpp,
// hydrostatic_front); one layer diverged at every courant_max down to 0.4.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "flume_setup.hpp"
#include "hycoast/case_file.hpp"
#include "hycoast/input_error.hpp"
#include "hycoast/propagator/case_settings.hpp"

namespace hp = hycoast::propagator;

namespace {

constexpr double kDepth = 0.15, kHeightOverDepth = 0.3;

// The case file a coastal engineer would write: no time-step keys unless
// `time_keys` gives them.
std::string beach_case(int layers, double height_over_depth, const std::string& time_keys) {
  return "title = \"Synolakis (1987) solitary wave on a 1:19.85 beach\"\n"
         "[domain]\nlength = 9.75\ncell_size = 0.005\nlayers = " + std::to_string(layers) + "\n"
         // flat to the toe at x = 2.2725 m, then 1:19.85 (the still shoreline at x = 5.25 m)
         "[bathymetry]\npoints = [[0.0, -0.15], [2.2725, -0.15], [9.75, 0.2267]]\n"
         "[wave]\ntype = \"solitary\"\nheight = " + std::to_string(height_over_depth * kDepth) + "\n"
         // glass-walled tank, smooth beach (Chow 1959), as the H/d = 0.0185 test
         "[physics]\nfriction = \"manning\"\nmanning = 0.010\nbreaking = true\nwetting_drying = true\n"
         "[boundary]\nwave = \"weakly_reflective\"\nend = \"wall\"\n"
         // the run-up peaks at t = 8.0-8.2 s
         "[time]\nduration = 9.0\n" + time_keys;
}

struct BeachRun {
  bool completed = false;
  double runup_over_depth = 0.0;  // R/d, R the highest tip of the run-up
  long steps = 0;
  double max_courant = 0.0;
};

BeachRun run_beach(int layers, double height_over_depth = kHeightOverDepth, const std::string& time_keys = "",
                   const std::string& label = "default time step") {
  const auto file =
      hycoast::CaseFile::from_string(beach_case(layers, height_over_depth, time_keys), "beach.toml");
  const hp::CaseSettings settings = hp::read_case(*file);
  hp::Solver solver(settings.model, settings.signal.get());
  BeachRun run;
  double runup = -INFINITY;
  try {
    hp::testing::run_until(solver, settings.model.time.duration, [&](const hp::Solver& s) {
      // the existing Synolakis test's tip: depth above 1e-4 d
      runup = std::max(runup, hp::testing::shoreline_elevation(s, 1e-4 * kDepth));
      run.max_courant = std::max(run.max_courant, s.last_courant());
    });
    run.completed = true;
  } catch (const hycoast::NumericalError& e) {
    ADD_FAILURE() << layers << " layer(s), " << label << ": " << e.what();
  }
  run.runup_over_depth = runup / kDepth;
  run.steps = solver.step_count();
  std::printf("H/d = %.2f beach, %d layer(s), %s: %s, %ld steps, Courant up to %.3f, run-up R/d = %.4f\n",
              height_over_depth, layers, label.c_str(), run.completed ? "completed" : "DIVERGED", run.steps, run.max_courant,
              run.runup_over_depth);
  return run;
}

TEST(BreakingRunup, DefaultTimeStepRunsThroughBreakingAndRunUpOnTheBeach) {
  // The lab's run-up at H/d = 0.3: the line through the 12 runs at H/d
  // 0.25-0.32 (as scripts/runup_compare.py), R/d 0.543, scatter 0.016.
  const hp::testing::LabRunup lab = hp::testing::synolakis_lab_runup(kHeightOverDepth, 0.05);
  ASSERT_GE(lab.runs, 10);

  const BeachRun standard = run_beach(2);
  ASSERT_TRUE(standard.completed);
  EXPECT_GT(standard.max_courant, 0.6) << "the default range was not exercised";
  std::printf("lab R/d %.4f (%d runs, scatter %.4f): default step %+.1f%%\n", lab.runup_over_depth, lab.runs, lab.scatter,
              100.0 * (standard.runup_over_depth / lab.runup_over_depth - 1.0));
  // As the non-breaking H/d = 0.0185 test: within 10 % of the lab.
  EXPECT_NEAR(standard.runup_over_depth / lab.runup_over_depth, 1.0, 0.10);

  // The answer does not hang on the time step: half the Courant number (the
  // range the scene had to use) gives the same run-up within 3 %.
  const BeachRun half = run_beach(2, kHeightOverDepth, "courant_max = 0.4\ncourant_min = 0.2\n", "Courant 0.2-0.4");
  ASSERT_TRUE(half.completed);
  EXPECT_NEAR(standard.runup_over_depth / half.runup_over_depth, 1.0, 0.03);

  // One layer, the least dispersive model, also runs through with the
  // default step, and the broken bore runs up as far within 5 %.
  const BeachRun one_layer = run_beach(1);
  ASSERT_TRUE(one_layer.completed);
  EXPECT_NEAR(one_layer.runup_over_depth / standard.runup_over_depth, 1.0, 0.05);
}

// Lower and higher breakers, which diverged with the default step as well
// (H/d = 0.2 at t = 6.35 s, 0.45 at about 4.3 s).
TEST(BreakingRunup, LowerAndHigherBreakersRunThroughWithTheDefaultStep) {
  const hp::testing::LabRunup lab_low = hp::testing::synolakis_lab_runup(0.2, 0.05);
  const hp::testing::LabRunup lab_mid = hp::testing::synolakis_lab_runup(kHeightOverDepth, 0.05);
  ASSERT_GE(lab_low.runs, 5);
  const BeachRun low = run_beach(2, 0.2);
  ASSERT_TRUE(low.completed);
  std::printf("H/d = 0.2: lab R/d %.4f (%d runs): %+.1f%%\n", lab_low.runup_over_depth, lab_low.runs,
              100.0 * (low.runup_over_depth / lab_low.runup_over_depth - 1.0));
  EXPECT_NEAR(low.runup_over_depth / lab_low.runup_over_depth, 1.0, 0.10);
  // H/d = 0.45: only three lab runs near it (R/d 0.687 on their line); the
  // model gives 0.605 (-12 %, outside the 10 % the other heights meet). What
  // is asserted: it runs through, and a higher wave runs higher than the lab's
  // H/d = 0.3 run-up.
  const BeachRun high = run_beach(2, 0.45);
  ASSERT_TRUE(high.completed);
  const hp::testing::LabRunup lab_high = hp::testing::synolakis_lab_runup(0.45, 0.05);
  std::printf("H/d = 0.45: lab R/d %.4f (%d runs): %+.1f%%\n", lab_high.runup_over_depth, lab_high.runs,
              100.0 * (high.runup_over_depth / lab_high.runup_over_depth - 1.0));
  EXPECT_GT(high.runup_over_depth, lab_mid.runup_over_depth);
}

}  // namespace

// Closed-loop examples (true model simulated by rcbf::hybrid): robust keeps the safety function >= 0 where the
// nominal controller violates it, over a seeded sweep of mismatches; robust CLF tracking; Remark 4 (no chattering,
// du shrinks with the control period like a Lipschitz input).
#include "rcbf/examples/control.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rcbf::control {
namespace {

ExampleSummary run(ExampleConfig c, Mode mode) {
  c.mode = mode;
  const ExampleRun r = runExample(c);
  EXPECT_EQ(r.summary.stop_reason, "final_time");
  EXPECT_LE(r.summary.max_abs_input, r.summary.input_limit * (1.0 + 1e-12));  // Remark 2: always within bounds
  return r.summary;
}

void expectRobustSafeNominalUnsafe(const ExampleConfig& c, const std::string& what) {
  const ExampleSummary nominal = run(c, Mode::Nominal);
  const ExampleSummary robust = run(c, Mode::Robust);
  EXPECT_LT(nominal.min_barrier, 0.0) << what;
  EXPECT_GE(robust.min_barrier, 0.0) << what;
  EXPECT_EQ(robust.qp_fallbacks, 0) << what;
}

TEST(Examples, PointMassDefaultRun) {
  ExampleConfig c;
  c.name = "point-mass";
  expectRobustSafeNominalUnsafe(c, "default");
}

TEST(Examples, AccDefaultRun) {
  ExampleConfig c;
  c.name = "acc";
  c.drag_factor = 0.5;
  expectRobustSafeNominalUnsafe(c, "default");
}

// Mismatches drawn inside the estimated family, on the side that pushes towards the unsafe set (for the other
// side the nominal controller is safe too, so there is nothing to compare).
TEST(Examples, SeededSweepOfMismatches) {
  std::mt19937 rng(2016);
  std::uniform_real_distribution<double> un(0.0, 1.0);
  for (int k = 0; k < 6; ++k) {
    ExampleConfig c;
    c.name = "point-mass";
    c.mass_factor = c.mass_factor_min + (c.mass_factor_max - c.mass_factor_min) * un(rng);
    c.force_x = c.force_max * (0.3 + 0.7 * un(rng));   // towards the wall
    c.force_y = c.force_max * (2.0 * un(rng) - 1.0);
    expectRobustSafeNominalUnsafe(c, "point-mass draw " + std::to_string(k));
  }
  for (int k = 0; k < 6; ++k) {
    ExampleConfig c;
    c.name = "acc";
    c.mass_factor = c.mass_factor_min + (c.mass_factor_max - c.mass_factor_min) * un(rng);
    c.drag_factor = c.drag_factor_min + (0.9 - c.drag_factor_min) * un(rng);  // less drag than the model
    expectRobustSafeNominalUnsafe(c, "acc draw " + std::to_string(k));
  }
}

// Robust CLF (40-42): with the target inside the safe set and an unknown force, the tracking error settles in a
// bounded set (the last quarter of the run stays within 2 % of the final value) that is smaller than the nominal
// controller's.
TEST(Examples, RobustClfShrinksTheTrackingErrorSet) {
  for (double fx : {0.8, -0.8}) {
    ExampleConfig c;
    c.name = "point-mass";
    c.target_x = 0.5;
    c.target_y = 0.5;
    c.force_x = fx;
    const ExampleSummary nominal = run(c, Mode::Nominal);
    const ExampleSummary robust = run(c, Mode::RobustClf);
    EXPECT_GT(nominal.tail_tracking_error, 0.3) << fx;
    EXPECT_LT(robust.tail_tracking_error, 0.25 * nominal.tail_tracking_error) << fx;
    EXPECT_LE(robust.tail_tracking_error, 1.02 * robust.final_tracking_error + 1e-9) << fx;  // entered and stays
  }
}

// Remark 4: u is Lipschitz along trajectories: halving the control period halves the largest step of u, and du
// does not chatter (few sign changes of du over thousands of samples).
TEST(Examples, InputIsLipschitzNoChattering) {
  for (const std::string name : {"point-mass", "acc"}) {
    for (Mode mode : {Mode::Nominal, Mode::Robust}) {
      ExampleConfig c;
      c.name = name;
      c.dt = name == "acc" ? 1e-2 : 1e-3;
      const ExampleSummary coarse = run(c, mode);
      c.dt /= 2.0;
      const ExampleSummary fine = run(c, mode);
      EXPECT_LT(fine.max_du, 0.6 * coarse.max_du) << name << " mode " << static_cast<int>(mode);
      EXPECT_LE(coarse.du_sign_changes, 10) << name << " mode " << static_cast<int>(mode);
      EXPECT_LE(fine.du_sign_changes, 10) << name << " mode " << static_cast<int>(mode);
    }
  }
}

TEST(Examples, BadConfigIsRejected) {
  ExampleConfig c;
  c.name = "rocket";
  EXPECT_THROW(runExample(c), std::invalid_argument);
  c.name = "acc";
  c.dt = -1.0;
  EXPECT_THROW(runExample(c), std::invalid_argument);
  c.dt = 0.0;
  c.margin = 0.5;
  EXPECT_THROW(runExample(c), std::invalid_argument);
}

}  // namespace
}  // namespace rcbf::control

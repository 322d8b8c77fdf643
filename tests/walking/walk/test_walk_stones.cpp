// The paper's experiment end to end on one draw (section V): the committed config (gait library, post-impact
// correction, footstep barriers, contact rows) and bounds file. The robust CBF-CLF-QP (59) carries an unknown
// 15 kg load over the 10 stones of seed 3 keeping every constraint on the true plant; the nominal CBF-CLF-QP
// (18) fails on the same draw. A regression test of the tuned experiment: if a retuning changes these outcomes,
// docs/results.md must change with it.
#include "../../common/data_root.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace rcbf::walking;

const ExperimentConfig& config() {
  static const ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  return c;
}

WalkResult walk(ControllerKind kind, double load, bool record = false, bool correction = true) {
  ExperimentConfig c = config();
  c.controller.post_impact_correction = correction;
  Walker w(c);
  WalkOptions o;
  o.controller = kind;
  o.load = load;
  o.seed = 3;
  o.record = record;
  return w.walk(o);
}

TEST(WalkStones, RobustCarries15kgOverTenStonesWithinEveryConstraint) {
  const WalkResult r = walk(ControllerKind::Robust, 15.0);
  ASSERT_TRUE(r.success) << (r.failure ? r.failure->detail : "");
  ASSERT_EQ(r.landings.size(), 10u);
  for (const Landing& l : r.landings) {
    EXPECT_TRUE(l.inside) << "step " << l.step;
    EXPECT_TRUE(l.impact_valid) << "step " << l.step;
    EXPECT_GE(l.foot_x, l.stone_lo);
    EXPECT_LE(l.foot_x, l.stone_hi);
  }
  // The failure criteria, on the true (loaded) plant at every control sample.
  EXPECT_GE(r.extremes.min_normal_ratio, 0.1);
  EXPECT_LE(r.extremes.max_friction_ratio, 0.8);
  EXPECT_LE(r.extremes.max_abs_u, 150.0 + 1e-9);
  EXPECT_GE(r.extremes.samples, r.control_steps - 1);  // every sample but the final one is checked
  EXPECT_EQ(r.step_gaits.size(), 10u);
}

TEST(WalkStones, NominalFailsOnTheSameDraw) {
  const WalkResult r = walk(ControllerKind::Nominal, 15.0);
  EXPECT_FALSE(r.success);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_LT(r.landings.size(), 10u);
}

// After every impact the step's gait starts at the post-impact state, so the CLF restarts from ~0 (the first
// sample after the impact is up to one control period later); without the correction it restarts from the
// error the impact left.
TEST(WalkStones, PostImpactCorrectionRestartsTheClfNearZero) {
  auto firstVAfterImpacts = [](const WalkResult& r) {
    std::vector<double> v;
    for (std::size_t i = 1; i < r.trajectory.size(); ++i)
      if (r.trajectory[i].step != r.trajectory[i - 1].step) v.push_back(r.trajectory[i].V);
    return v;
  };
  const WalkResult with = walk(ControllerKind::Nominal, 0.0, true, true);
  const WalkResult without = walk(ControllerKind::Nominal, 0.0, true, false);
  const std::vector<double> a = firstVAfterImpacts(with), b = firstVAfterImpacts(without);
  ASSERT_GE(a.size(), 2u);
  ASSERT_GE(b.size(), 1u);
  const double worst_with = *std::max_element(a.begin(), a.end());
  const double least_without = *std::min_element(b.begin(), b.end());
  EXPECT_LT(worst_with, 1e-2);
  EXPECT_GT(least_without, 1.0);
  EXPECT_TRUE(with.success) << (with.failure ? with.failure->detail : "");
}

}  // namespace

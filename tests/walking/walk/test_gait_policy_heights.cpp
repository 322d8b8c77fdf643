// The step-height gait policy (gait_policy.hpp): on a terrain with heights each step's gait is the step-height
// library's blend for the previewed stone; with height_gaits.transition, the transition from the previous step's
// gait (its first Bezier coefficients, theta+ and post-impact phase velocity) to the next one's (its last
// coefficients, theta-), coefficient k weighted k/M.
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/walk/gait_policy.hpp"
#include "rcbf/walking/walk/walk_setup.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace rcbf::walking;

namespace {

FootstepWindow window(double l_min, double height) {
  FootstepWindow w{l_min, l_min + 0.05};
  w.height = height;
  w.stance_front = 0.025;
  return w;
}

std::shared_ptr<const WalkSetup> setup(bool transition) {
  ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/terrain/heights.yaml"));
  c.height_gaits.transition = transition;
  return loadWalkSetup(c, {ControllerKind::Robust});
}

}  // namespace

TEST(GaitPolicyHeights, EachStepTracksTheLibrarysBlendForThePreviewedStone) {
  const auto s = setup(false);
  ASSERT_TRUE(s->heights.has_value());
  const auto policy = makeGaitPolicy(GaitPolicyKind::Library, *s, {0.0, 0.0});
  for (const auto& [L, dh] : {std::pair{0.45, 0.05}, std::pair{0.40, -0.075}}) {
    double dtp = 0.0, want_dtp = 0.0;
    const Gait g = policy->stepGait(0.0, L, window(L - 0.025, dh), dtp);
    const Gait want = s->heights->gaitFor(L, dh, want_dtp);
    EXPECT_EQ(g.alpha, want.alpha);
    EXPECT_EQ(g.phase.theta_plus, want.phase.theta_plus);
    EXPECT_EQ(dtp, want_dtp);
  }
  // On flat ground (stance_front infinite) the step-length library, as without height gaits.
  double dtp = 0.0, flat_dtp = 0.0;
  const Gait flat = policy->stepGait(0.0, 0.45, FootstepWindow{0.425, 0.475}, dtp);
  EXPECT_EQ(flat.alpha, s->library.gaitFor(0.45, flat_dtp).alpha);
}

TEST(GaitPolicyHeights, TransitionStartsAsThePreviousStepsGaitAndEndsAsTheNextOnes) {
  const auto s = setup(true);
  const auto policy = makeGaitPolicy(GaitPolicyKind::Library, *s, {0.0, 0.0});
  double dtp = 0.0;
  const Gait first = policy->stepGait(0.0, 0.50, window(0.475, 0.08), dtp);  // no previous step: the gait itself
  double d0 = 0.0;
  EXPECT_EQ(first.alpha, s->heights->gaitFor(0.50, 0.08, d0).alpha);
  const Gait g = policy->stepGait(0.7, 0.40, window(0.375, -0.06), dtp);
  double dp = 0.0, dn = 0.0;
  const Gait prev = s->heights->gaitFor(0.50, 0.08, dp), next = s->heights->gaitFor(0.40, -0.06, dn);
  const int M = g.degree();
  ASSERT_EQ(M, next.degree());
  EXPECT_EQ(g.alpha.col(0), prev.alpha.col(0));
  EXPECT_EQ(g.alpha.col(M), next.alpha.col(M));
  for (int k = 1; k < M; ++k) {
    const double w = static_cast<double>(k) / M;
    EXPECT_LT((g.alpha.col(k) - ((1 - w) * prev.alpha.col(k) + w * next.alpha.col(k))).cwiseAbs().maxCoeff(), 1e-15);
  }
  EXPECT_EQ(g.phase.theta_plus, prev.phase.theta_plus);
  EXPECT_EQ(g.phase.theta_minus, next.phase.theta_minus);
  EXPECT_EQ(dtp, dp);
  EXPECT_NE(dp, dn);  // a real transition: the two gaits differ
}

namespace {

std::shared_ptr<const WalkSetup> adaptiveSetup(bool oracle) {
  ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/terrain/heights.yaml"));
  c.adaptive.oracle = oracle;
  return loadWalkSetup(c, {ControllerKind::Adaptive});
}

}  // namespace

// The adaptive controller on a terrain with heights: the step-height grid's blend for its load (here the true load
// through the oracle ablation, and the design load before any sample), with the transition from the previous
// step's (distance, height, load) gait; on flat ground its flat grid as before.
TEST(GaitPolicyHeights, AdaptiveTracksTheStepHeightGridsBlendForItsLoad) {
  const auto s = adaptiveSetup(true);
  ASSERT_TRUE(s->height_grid.has_value());
  ASSERT_TRUE(s->grid.has_value());
  const double position = s->config.load_position.value_or(s->description.torso.com);
  const auto policy = makeGaitPolicy(GaitPolicyKind::LoadEstimate, *s, {12.5, position});
  double dtp = 0.0, d0 = 0.0, d1 = 0.0;
  const Gait first = policy->stepGait(0.0, 0.45, window(0.425, 0.05), dtp);
  const Gait want = s->height_grid->gaitFor(0.45, 0.05, 12.5, d0);
  EXPECT_EQ(first.alpha, want.alpha);
  EXPECT_EQ(dtp, d0);
  // 12.5 kg is halfway between the grid's 10 and 15 kg libraries.
  const auto& m = s->height_grid->masses();
  const auto at = [&](double mass) { return static_cast<int>(std::find(m.begin(), m.end(), mass) - m.begin()); };
  ASSERT_LT(at(15.0), static_cast<int>(m.size()));
  double da = 0.0, db = 0.0;
  const Gait a = s->height_grid->library(at(10.0)).gaitFor(0.45, 0.05, da);
  const Gait b = s->height_grid->library(at(15.0)).gaitFor(0.45, 0.05, db);
  EXPECT_LT((first.alpha - 0.5 * (a.alpha + b.alpha)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(dtp, 0.5 * (da + db), 1e-15);
  // The next step: the transition from the first step's gait.
  const Gait second = policy->stepGait(0.8, 0.40, window(0.375, -0.05), dtp);
  const Gait next = s->height_grid->gaitFor(0.40, -0.05, 12.5, d1);
  const int M = second.degree();
  EXPECT_EQ(second.alpha.col(0), want.alpha.col(0));
  EXPECT_EQ(second.alpha.col(M), next.alpha.col(M));
  EXPECT_EQ(second.phase.theta_plus, want.phase.theta_plus);
  EXPECT_EQ(second.phase.theta_minus, next.phase.theta_minus);
  EXPECT_EQ(dtp, d0);
  // Flat ground: the flat grid's blend, as without height gaits.
  double df = 0.0, dg = 0.0;
  const Gait flat = policy->stepGait(1.6, 0.45, FootstepWindow{0.425, 0.475}, df);
  EXPECT_EQ(flat.alpha, s->grid->gaitFor(0.45, 12.5, position, dg).alpha);
}

// Before any sample the adaptive controller tracks the design load's gaits (designLoad: the declared set's lightest,
// 5 kg).
TEST(GaitPolicyHeights, AdaptiveStartsOnTheDesignLoadsStepHeightGaits) {
  const auto s = adaptiveSetup(false);
  const auto policy = makeGaitPolicy(GaitPolicyKind::LoadEstimate, *s, {15.0, 0.24});
  double dtp = 0.0, want_dtp = 0.0;
  const Gait g = policy->stepGait(0.0, 0.50, window(0.475, -0.08), dtp);
  const Gait want = s->height_grid->gaitFor(0.50, -0.08, designLoad(s->config, s->description.torso.com).first,
                                            want_dtp);
  EXPECT_EQ(g.alpha, want.alpha);
  EXPECT_EQ(dtp, want_dtp);
  EXPECT_EQ(designLoad(s->config, s->description.torso.com).first, 5.0);
}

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

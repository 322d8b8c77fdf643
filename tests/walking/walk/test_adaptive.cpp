// The adaptive controller on the experiment (walk.hpp ControllerKind::Adaptive): its load estimate from the
// simulated, sampled motion converges within the first step, and it carries a heavy load placed high on the torso
// where the paper's robust controller fails (docs/results.md, "Adaptive controller").
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

namespace {

using namespace rcbf::walking;

// On the simulated walk (the true plant, sampled at 1 kHz, ddq by the midpoint rule) the adaptive controller's
// estimate of a 12 kg load at 0.5 m is within 1 % at the first switch (estimate_after) and at every later choice.
TEST(LoadEstimator, ConvergesWithinTheFirstStepOfAWalk) {
  ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  c.load_position = 0.5;
  Walker w(c);
  WalkOptions o;
  o.controller = ControllerKind::Adaptive;
  o.load = 12.0;
  o.seed = 3;
  const WalkResult r = w.walk(o);
  ASSERT_GE(r.load_choices.size(), 3u);
  EXPECT_EQ(r.load_choices[0].samples, 0);
  EXPECT_EQ(r.load_choices[0].mass, c.load_min);  // the design load: the lightest of the set
  for (std::size_t k = 1; k < r.load_choices.size(); ++k) {
    EXPECT_NEAR(r.load_choices[k].mass, 12.0, 0.12) << "choice " << k;
    EXPECT_NEAR(r.load_choices[k].position, 0.5, 0.005) << "choice " << k;
  }
  EXPECT_NEAR(r.load_choices[1].t, c.adaptive.estimate_after, 1e-9);
  EXPECT_TRUE(r.success) << (r.failure ? r.failure->detail : "");
}

// 15 kg at 0.55 m, terrain seed 2: the robust CBF-CLF-QP on the unloaded model's gaits fails; the adaptive one,
// the same QP on the estimate's gaits, crosses the ten stones within every constraint.
TEST(Adaptive, CarriesAHighHeavyLoadWhereTheRobustControllerFails) {
  ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  c.load_position = 0.55;
  Walker w(c);
  WalkOptions o;
  o.load = 15.0;
  o.seed = 2;
  o.controller = ControllerKind::Robust;
  const WalkResult robust = w.walk(o);
  EXPECT_FALSE(robust.success);
  o.controller = ControllerKind::Adaptive;
  const WalkResult adaptive = w.walk(o);
  ASSERT_TRUE(adaptive.success) << (adaptive.failure ? adaptive.failure->detail : "");
  EXPECT_EQ(adaptive.landings.size(), 10u);
  EXPECT_GE(adaptive.extremes.min_normal_ratio, 0.1);
  EXPECT_LE(adaptive.extremes.max_friction_ratio, 0.8);
  EXPECT_LE(adaptive.extremes.max_abs_u, 150.0 + 1e-9);
}

}  // namespace

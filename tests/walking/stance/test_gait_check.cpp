// The committed default gait file under the gait check (orbit, Poincare data, the optimiser's constraints).
#include "../../common/data_root.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/gait_check.hpp"

#include <gtest/gtest.h>

namespace {

using namespace rcbf::walking;

TEST(Gait, DefaultGaitHasTheRequiredStepAndItsRecordedProperties) {
  const GaitFile f = loadGait(defaultGaitPath());
  EXPECT_NEAR(f.properties.step_length, 0.45, 0.002);
  GaitCheckSettings cs;
  cs.tracking = false;
  const GaitCheck c = checkGait(Rabbit::load(defaultModelPath()), f, cs);
  ASSERT_TRUE(c.orbit.exists) << c.orbit.reason;
  EXPECT_NEAR(c.orbit.properties.step_length, 0.45, 0.002);
  EXPECT_LT(c.max_recorded_difference, 1e-9) << c.worst_recorded;
  EXPECT_LT(c.integration_error, 1e-6);  // 400 vs 800 RK4 steps: 7e-8 for this gait
  // The constraints the optimiser imposed, re-evaluated.
  const GaitProperties& p = c.orbit.properties;
  EXPECT_LE(p.max_abs_torque, 150.0);
  EXPECT_GE(p.min_normal_force, 0.2 - 1e-5);
  EXPECT_LE(p.max_friction_ratio, 0.6 + 1e-5);
  EXPECT_GE(p.min_clearance_mid, 0.05 - 1e-6);
  EXPECT_GT(p.liftoff_velocity, 0.0);
  EXPECT_LT(p.impact_friction_ratio, 0.6);
  EXPECT_GT(p.zero_dynamics_eigenvalue, 0.0);
  EXPECT_LT(p.zero_dynamics_eigenvalue, 0.9 + 1e-6);
  EXPECT_TRUE(c.orbit.impact.valid) << c.orbit.impact.reason;
}

}  // namespace

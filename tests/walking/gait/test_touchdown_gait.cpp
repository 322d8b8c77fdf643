// Gaits whose swing foot lands with no forward speed over the ground (GaitOptimizerSettings::touchdown_forward,
// `rcbf gait library --touchdown-forward`): the optimiser's row is the swing foot's dl/dtheta at theta-, and the
// committed library gaits/touchdown meets it: the foot velocity at theta- from swingFoot (J dq) equals the finite
// difference of the foot's position along the gait's surface, and its forward part is 0 where the project's library
// lands at well over 1 m/rad.
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/gait/gait_optimizer.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace {

using namespace rcbf::walking;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(defaultModelPath());
  return r;
}

// The swing foot's position at phase theta on the gait's surface (relative to the stance foot).
Vec2 footAt(RabbitWorkspace& ws, const Gait& g, double theta) { return swingFoot(rabbit(), ws, surfaceState(g, theta, 1.0)).p; }

// d(foot)/d(theta) at theta- (m/rad): J dq with dtheta = 1, and by central differences of the position.
struct Rate {
  Vec2 jacobian, difference;
};
Rate touchdownRate(const Gait& g) {
  RabbitWorkspace ws(rabbit());
  const double t = g.phase.theta_minus, h = 1e-6;
  return {swingFoot(rabbit(), ws, surfaceState(g, t, 1.0)).v, (footAt(ws, g, t + h) - footAt(ws, g, t - h)) / (2 * h)};
}

}  // namespace

TEST(TouchdownGait, TheCommittedLibraryLandsWithNoForwardFootSpeed) {
  for (const char* L : {"0.30", "0.45", "0.60"}) {
    const GaitFile td = loadGait(rcbf::resolveDataPath(std::string("gaits/touchdown/rabbit_") + L + ".yaml"));
    const GaitFile lib = loadGait(rcbf::resolveDataPath(std::string("gaits/library/rabbit_") + L + ".yaml"));
    const Rate r = touchdownRate(td.gait), b = touchdownRate(lib.gait);
    std::printf("step %s m: swing foot dl/dtheta at impact %.3g m/rad (gaits/touchdown), %.3g m/rad (gaits/library); "
                "times dtheta+ %.3g, %.3g m/s\n", L, r.jacobian(0), b.jacobian(0),
                r.jacobian(0) * td.properties.dtheta_plus, b.jacobian(0) * lib.properties.dtheta_plus);
    // J dq is the derivative of the position along the surface (the closed form of the foot's velocity).
    EXPECT_NEAR(r.jacobian(0), r.difference(0), 1e-6) << L;
    EXPECT_NEAR(r.jacobian(1), r.difference(1), 1e-6) << L;
    EXPECT_NEAR(b.jacobian(0), b.difference(0), 1e-6) << L;
    // Forward: at most 0 (the optimiser's tolerance 1e-6 on the row scaled by the descent rate 0.1 m/rad).
    EXPECT_LE(r.jacobian(0), 1e-6) << L;
    EXPECT_GT(r.jacobian(0), -0.05) << L;  // the row binds: the foot stops, it does not retract fast
    EXPECT_GT(b.jacobian(0), 1.0) << L;    // the project's library: its foot still swings forward at touch-down
    // Both still come down at least at the descent rate 0.1 m/rad, and land at their step length.
    EXPECT_LE(r.jacobian(1), -0.1 + 1e-6) << L;
    RabbitWorkspace ws(rabbit());
    EXPECT_NEAR(footAt(ws, td.gait, td.gait.phase.theta_minus)(0), std::stod(L), 1e-9) << L;
    EXPECT_NEAR(footAt(ws, td.gait, td.gait.phase.theta_minus)(1), 0.0, 1e-9) << L;
  }
}

TEST(TouchdownGait, TheOptimiserRowIsTheForwardRateAtImpact) {
  const GaitFile lib = loadGait(rcbf::resolveDataPath("gaits/library/rabbit_0.45.yaml"));
  GaitOptimizerSettings s;
  s.step_length = 0.45;
  s.clearance_floor = 0.06;
  s.descent_rate = 0.1;
  RabbitWorkspace ws(rabbit());
  const Eigen::VectorXd p = gaitParameters(lib.gait, lib.properties.dtheta_plus);
  auto row = [&](const GaitEvaluation& e) -> const ConstraintValue* {
    for (const auto& c : e.rows)
      if (c.name == "touchdown_forward") return &c;
    return nullptr;
  };
  EXPECT_EQ(row(evaluateGaitParameters(rabbit(), ws, s, p, s.steps)), nullptr);  // none unless set
  s.touchdown_forward = 0.25;
  const GaitEvaluation e = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  ASSERT_NE(row(e), nullptr);
  const Rate r = touchdownRate(gaitFromParameters(rabbit(), ws, s, p));
  EXPECT_NEAR(row(e)->value, (r.jacobian(0) - 0.25) / 0.1, 1e-12);
  EXPECT_GT(row(e)->value, 0.0);  // violated by the project's gait
}

// The row that bounds the landing's vertical speed (GaitOptimizerSettings::descent_max, `--descent-max`): the swing
// foot's dh/dtheta at theta- against -descent_max, scaled by the descent rate; absent unless set; refused at or
// below the descent rate (the two rows would leave no slope).
TEST(TouchdownGait, TheDescentMaxRowIsTheVerticalRateAtImpact) {
  const GaitFile lib = loadGait(rcbf::resolveDataPath("gaits/touchdown/rabbit_0.45.yaml"));
  GaitOptimizerSettings s;
  s.step_length = 0.45;
  s.clearance_floor = 0.06;
  s.descent_rate = 0.1;
  s.touchdown_forward = 0.0;
  RabbitWorkspace ws(rabbit());
  const Eigen::VectorXd p = gaitParameters(lib.gait, lib.properties.dtheta_plus);
  auto row = [&](const GaitEvaluation& e) -> const ConstraintValue* {
    for (const auto& c : e.rows)
      if (c.name == "swing_descent_max") return &c;
    return nullptr;
  };
  EXPECT_EQ(row(evaluateGaitParameters(rabbit(), ws, s, p, s.steps)), nullptr);
  s.descent_max = 0.15;
  const GaitEvaluation e = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  ASSERT_NE(row(e), nullptr);
  const Rate r = touchdownRate(gaitFromParameters(rabbit(), ws, s, p));
  std::printf("gaits/touchdown 0.45 m: swing foot dh/dtheta at impact %.3f m/rad\n", r.jacobian(1));
  EXPECT_NEAR(row(e)->value, (-0.15 - r.jacobian(1)) / 0.1, 1e-12);
  EXPECT_GT(row(e)->value, 0.0);  // the shipped library comes down faster than 0.15 m/rad
  s.descent_max = 0.1;
  EXPECT_THROW(s.validate(), rcbf::InputError);
}

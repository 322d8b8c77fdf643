// startGaitAt (virtual_constraints.hpp): the transition gait that starts at an actual post-impact state has
// y = 0, y' = 0 and s = 0 there, keeps alpha_2..alpha_M and theta-, changes nothing on the periodic orbit of a
// hybrid-invariant gait, and refuses states with no forward step left.
#include "../../common/data_root.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace rcbf::walking;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(rcbf::walking::defaultModelPath());
  return r;
}

const GaitFile& gaitFile() {
  static const GaitFile g = loadGait(defaultGaitPath());
  return g;
}


// x + amplitude * a fixed pattern (velocities 5x the positions).
Vec10 perturbed(const Vec10& x, double amplitude) {
  Vec10 d;
  for (int i = 0; i < kNx; ++i) d(i) = amplitude * (i < 5 ? 1.0 : 5.0) * std::sin(1.7 * i + 0.4);
  return x + d;
}

void expectStartsAt(const Gait& before, const Vec10& x_plus, const char* what) {
  Gait g = before;
  ASSERT_TRUE(startGaitAt(g, x_plus)) << what;
  OutputTerms o;
  outputKinematics(g, x_plus.head<5>(), x_plus.tail<5>(), o);
  EXPECT_LE(o.y.cwiseAbs().maxCoeff(), 1e-12) << what;
  EXPECT_LE(o.dy.cwiseAbs().maxCoeff(), 1e-12) << what;
  EXPECT_LE(std::abs(o.phase.s), 1e-15) << what;
  EXPECT_EQ(g.phase.theta_plus, phaseAngle(g.phase, x_plus.head<5>())) << what;
  // The rest of the gait is untouched (bit-identical), so the step still ends on `before`.
  ASSERT_EQ(g.degree(), before.degree());
  for (int j = 2; j <= g.degree(); ++j)
    for (int i = 0; i < kNu; ++i) EXPECT_EQ(g.alpha(i, j), before.alpha(i, j)) << what << " alpha(" << i << "," << j << ")";
  EXPECT_EQ(g.phase.theta_minus, before.phase.theta_minus) << what;
  EXPECT_EQ(g.phase.femur_length, before.phase.femur_length) << what;
  EXPECT_EQ(g.phase.tibia_length, before.phase.tibia_length) << what;
  EXPECT_LE((surfacePoint(g, g.phase.theta_minus).q - surfacePoint(before, before.phase.theta_minus).q)
                .cwiseAbs()
                .maxCoeff(),
            1e-15)
      << what;
  // The old gait does not start there (so the test above is not trivially satisfied).
  OutputTerms old;
  outputKinematics(before, x_plus.head<5>(), x_plus.tail<5>(), old);
  EXPECT_GT(std::max(old.y.cwiseAbs().maxCoeff(), old.dy.cwiseAbs().maxCoeff()), 1e-3) << what;
}

TEST(StartGait, PerturbedPostImpactStateIsOnTheNewSurface) {
  const Gait& gait = gaitFile().gait;
  RabbitWorkspace ws(rabbit());
  const double dtheta_minus = gaitFile().properties.dtheta_plus * 1.1;
  const Vec10 x_plus = impactMap(rabbit(), ws, surfaceState(gait, gait.phase.theta_minus, dtheta_minus)).x_plus;
  for (double a : {0.005, 0.02}) expectStartsAt(gait, perturbed(x_plus, a), "perturbed x+");
}

TEST(StartGait, ImpactOfAPerturbedPreImpactState) {
  const Gait& gait = gaitFile().gait;
  RabbitWorkspace ws(rabbit());
  const Vec10 x_minus = surfaceState(gait, gait.phase.theta_minus - 0.01, 0.9 * gaitFile().properties.dtheta_plus);
  for (double a : {0.01, -0.02}) {
    const ImpactResult imp = impactMap(rabbit(), ws, perturbed(x_minus, a));
    expectStartsAt(gait, imp.x_plus, "impact of perturbed x-");
  }
}

TEST(StartGait, PeriodicOrbitLeavesTheGaitUnchanged) {
  const Gait& gait = gaitFile().gait;
  // The gait's own post-impact point of Z: startGaitAt must reproduce theta+, alpha_0, alpha_1.
  const Vec10 x_plus = surfaceState(gait, gait.phase.theta_plus, gaitFile().properties.dtheta_plus);
  Gait g = gait;
  ASSERT_TRUE(startGaitAt(g, x_plus));
  EXPECT_NEAR(g.phase.theta_plus, gait.phase.theta_plus, 1e-12);
  EXPECT_LE((g.alpha - gait.alpha).cwiseAbs().maxCoeff(), 1e-12);
  // The impact of the end of Z (any theta-' > 0): the gait is hybrid invariant (residual ~1e-12, test_gait),
  // so the transition gait is the same gait (measured: 1e-17).
  RabbitWorkspace ws(rabbit());
  const double dtheta_minus = 1.3;
  const Vec10 x_imp = impactMap(rabbit(), ws, surfaceState(gait, gait.phase.theta_minus, dtheta_minus)).x_plus;
  Gait h = gait;
  ASSERT_TRUE(startGaitAt(h, x_imp));
  EXPECT_NEAR(h.phase.theta_plus, gait.phase.theta_plus, 1e-12);
  EXPECT_LE((h.alpha - gait.alpha).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(StartGait, RefusesStatesWithoutAForwardStep) {
  const Gait& gait = gaitFile().gait;
  const double w = gaitFile().properties.dtheta_plus;
  const Vec10 start = surfaceState(gait, gait.phase.theta_plus, w);
  Vec10 backwards = start, still = start;
  backwards.tail<5>() *= -1.0;  // theta' < 0
  still.tail<5>().setZero();    // theta' = 0
  const Vec10 at_end = surfaceState(gait, gait.phase.theta_minus, w);        // theta = theta-
  const Vec10 past_end = surfaceState(gait, gait.phase.theta_minus + 0.05, w);  // theta > theta-
  ASSERT_GE(phaseAngle(gait.phase, at_end.head<5>()), gait.phase.theta_minus);
  for (const Vec10& x : {backwards, still, at_end, past_end}) {
    Gait g = gait;
    EXPECT_FALSE(startGaitAt(g, x));
    EXPECT_TRUE((g.alpha.array() == gait.alpha.array()).all());
    EXPECT_EQ(g.phase.theta_plus, gait.phase.theta_plus);
    EXPECT_EQ(g.phase.theta_minus, gait.phase.theta_minus);
  }
}

}  // namespace

// The online load estimate of the adaptive controller (load_estimator.hpp): the regressor against an independent
// evaluation (the loaded model's inverse dynamics), exact recovery from exact accelerations, the clamp. Its
// convergence on a simulated walk: tests/walking/walk/test_adaptive.cpp.
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/robot/load_estimator.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace rcbf::walking;

const Description& description() {
  static const Description d = loadModel(defaultModelPath());
  return d;
}

Vec5 randomVector(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vec5 v;
  for (int i = 0; i < 5; ++i) v(i) = u(rng);
  return v;
}

// Y phi equals the loaded model's inverse dynamics minus the unloaded one, for any load on the torso.
TEST(LoadEstimator, RegressorMatchesTheLoadedInverseDynamics) {
  LoadEstimator est(description(), false);
  const Rabbit base(description());
  RabbitWorkspace wb(base);
  std::mt19937_64 rng(5);
  for (int k = 0; k < 50; ++k) {
    const double m = 20.0 * std::uniform_real_distribution<double>(0, 1)(rng);
    const double d = 0.63 * std::uniform_real_distribution<double>(0, 1)(rng);
    const Rabbit loaded(description(), Options{m, d, false});
    RabbitWorkspace wl(loaded);
    const Vec5 q = randomVector(rng, 0.8), dq = randomVector(rng, 2.0), ddq = randomVector(rng, 5.0);
    Eigen::Matrix<double, 5, 3> Y;
    Vec5 r;
    est.regressor(q, dq, ddq, Vec4::Zero(), Y, r);
    pinnedDynamics(loaded, wl, q, dq);
    const Vec5 id_loaded = wl.D * ddq + wl.H;
    pinnedDynamics(base, wb, q, dq);
    const Vec5 id_base = wb.D * ddq + wb.H;
    const Vec5 expected = id_loaded - id_base;
    EXPECT_LT((Y * Eigen::Vector3d(m, m * d, m * d * d) - expected).norm(), 1e-9 * (1.0 + expected.norm()));
    EXPECT_LT((r + id_base).norm(), 1e-12 * (1.0 + id_base.norm()));  // r = B u - ID0 with u = 0
  }
}

// With exact accelerations (the loaded model's forward dynamics at random states and torques) the estimate is
// the true load.
TEST(LoadEstimator, RecoversTheLoadFromExactAccelerations) {
  std::mt19937_64 rng(11);
  for (const auto& [m, d] : {std::pair{15.0, 0.55}, std::pair{5.0, 0.0}, std::pair{20.0, 0.63}, std::pair{0.0, 0.3}}) {
    const Rabbit loaded(description(), Options{m, d, false});
    RabbitWorkspace ws(loaded);
    LoadEstimator est(description(), false);
    for (int k = 0; k < 30; ++k) {
      Vec10 x;
      x << randomVector(rng, 0.6), randomVector(rng, 1.5);
      Vec4 u;
      u << randomVector(rng, 60.0).head<4>();
      const Vec5 ddq = acceleration(loaded, ws, x, u);
      est.add(x.head<5>(), x.tail<5>(), ddq, u);
    }
    const LoadEstimate e = est.estimate(0.0, 30.0);
    EXPECT_NEAR(e.mass, m, 1e-6) << m << " kg at " << d;
    if (m > 0) {
      EXPECT_NEAR(e.position, d, 1e-6) << m << " kg at " << d;
    }
    EXPECT_NEAR(e.phi(2), m * d * d, 1e-6);
    EXPECT_LT(e.residual_rms, 1e-5);  // N m, against torques of tens of N m (round-off of the normal equations)
    EXPECT_EQ(e.samples, 30);
  }
}

// The clamp keeps the estimate inside the declared mass range; no samples give the lower bound and the COM.
TEST(LoadEstimator, ClampsToTheDeclaredRange) {
  LoadEstimator est(description(), false);
  LoadEstimate e = est.estimate(2.0, 20.0);
  EXPECT_EQ(e.samples, 0);
  EXPECT_EQ(e.mass, 2.0);
  EXPECT_EQ(e.position, description().torso.com);
  const Rabbit loaded(description(), Options{25.0, 0.4, false});
  RabbitWorkspace ws(loaded);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 10; ++k) {
    Vec10 x;
    x << randomVector(rng, 0.6), randomVector(rng, 1.5);
    const Vec4 u = Vec4::Constant(10.0);
    est.add(x.head<5>(), x.tail<5>(), acceleration(loaded, ws, x, u), u);
  }
  e = est.estimate(0.0, 20.0);
  EXPECT_EQ(e.mass, 20.0);
  EXPECT_NEAR(e.phi(0), 25.0, 1e-6);
}

}  // namespace

// Centre-of-mass Jacobian and J_c' v: central differences of centerOfMass, and the momentum identity
// d/dt (m v_com) = m (J_c a + J_c' v) checked against linearMomentum along a step of the motion.
#include "five_link_tree.hpp"
#include "rcbf/model/planar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace {

using namespace rcbf::model;
using namespace rcbf::model::testing;

Eigen::VectorXd randomVector(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(rng);
  return x;
}

TEST(ComKinematics, JacobianMatchesCentralDifferences) {
  TreeOptions loaded;
  loaded.load_mass = 15.0;
  for (const TreeOptions& o : {TreeOptions{}, loaded}) {
    const Planar p = fiveLinkTree(o);
    Workspace ws(p);
    std::mt19937 rng(5);
    const double e = std::sqrt(std::numeric_limits<double>::epsilon());
    for (int k = 0; k < 20; ++k) {
      const Eigen::VectorXd q = randomVector(rng, p.nq(), 1.5);
      const Eigen::MatrixXd J = comJacobian(p, ws, q);
      for (int j = 0; j < p.nv(); ++j) {
        const Eigen::VectorXd dq = e * Eigen::VectorXd::Unit(p.nq(), j);
        const Vec2 fd = (centerOfMass(p, ws, q + dq) - centerOfMass(p, ws, q - dq)) / (2 * e);
        EXPECT_LE((fd - J.col(j)).norm(), 1e-7) << "column " << j;
      }
    }
  }
}

TEST(ComKinematics, JdotQdotMatchesCentralDifferencesAndMomentumRate) {
  const Planar p = fiveLinkTree();
  Workspace ws(p);
  std::mt19937 rng(6);
  const double e = 1e-6;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomVector(rng, p.nq(), 1.5), v = randomVector(rng, p.nv(), 3.0);
    const Eigen::VectorXd a = randomVector(rng, p.nv(), 5.0);
    const Vec2 jd = comJdotQdot(p, ws, q, v);
    const Eigen::MatrixXd Jp = comJacobian(p, ws, q + e * v), Jm = comJacobian(p, ws, q - e * v);
    const Vec2 fd = (Jp - Jm) * v / (2 * e);
    EXPECT_LE((fd - jd).norm(), 1e-6 * std::max(1.0, jd.norm()));
    // d/dt linearMomentum along (q + t v + t^2/2 a, v + t a) at t = 0, by central differences.
    const Vec2 pp = linearMomentum(p, ws, q + e * v + 0.5 * e * e * a, v + e * a);
    const Vec2 pm = linearMomentum(p, ws, q - e * v + 0.5 * e * e * a, v - e * a);
    const Vec2 rate = (pp - pm) / (2 * e);
    const Eigen::MatrixXd J = comJacobian(p, ws, q);
    const Vec2 model_rate = p.totalMass() * (J * a + jd);
    EXPECT_LE((rate - model_rate).norm(), 1e-5 * std::max(1.0, model_rate.norm()));
  }
}

}  // namespace

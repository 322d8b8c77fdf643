// Planar dynamics: closed-form pendulums, forward/inverse consistency, symmetry and definiteness, finite-difference
// Jacobians and J'v, and the energy balance dE/dt = v' tau.
#include "five_link_tree.hpp"
#include "rcbf/model/planar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using namespace rcbf::model;
using namespace rcbf::model::testing;

const double kSqrtEps = std::sqrt(std::numeric_limits<double>::epsilon());

struct Random {
  std::mt19937 rng{11};
  Eigen::VectorXd vec(int n, double scale) {
    std::uniform_real_distribution<double> u(-scale, scale);
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x[i] = u(rng);
    return x;
  }
};

Planar biped(const TreeOptions& o = {}) { return fiveLinkTree(o); }

// A double pendulum hanging from the origin (links point down): closed-form M and h (Spong's textbook form).
TEST(PlanarDynamics, DoublePendulumClosedForm) {
  const double m1 = 2.0, m2 = 1.5, l1 = 0.7, c1 = 0.3, c2 = 0.4, I1 = 0.05, I2 = 0.03, g = 9.81;
  Planar p(Base::Fixed, Vec2(0, -g));
  p.addLink({"a", -1, Vec2::Zero(), m1, Vec2(0, -c1), I1, 0.0});
  p.addLink({"b", 0, Vec2(0, -l1), m2, Vec2(0, -c2), I2, 0.0});
  Workspace ws(p);
  Random r;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = r.vec(2, 3.0), v = r.vec(2, 3.0);
    const double cq2 = std::cos(q[1]), sq2 = std::sin(q[1]);
    Eigen::Matrix2d M;
    M(0, 0) = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * cq2);
    M(0, 1) = M(1, 0) = I2 + m2 * (c2 * c2 + l1 * c2 * cq2);
    M(1, 1) = I2 + m2 * c2 * c2;
    // Angles from the downward vertical, rotation about +y: the COM height is -c cos(phi), so G = dV/dq.
    const double hc = m2 * l1 * c2 * sq2;
    Eigen::Vector2d h;
    h[0] = -hc * (2 * v[0] * v[1] + v[1] * v[1]) + (m1 * c1 + m2 * l1) * g * std::sin(q[0]) +
           m2 * c2 * g * std::sin(q[0] + q[1]);
    h[1] = hc * v[0] * v[0] + m2 * c2 * g * std::sin(q[0] + q[1]);
    EXPECT_LE((massMatrix(p, ws, q) - M).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LE((biasForces(p, ws, q, v) - h).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(PlanarDynamics, ForwardThenInverseReturnsTheTorque) {
  for (bool rotor : {false, true}) {
    TreeOptions o;
    o.rotor_inertia = rotor;
    o.load_mass = 10.0;
    const Planar p = biped(o);
    Workspace ws(p);
    Random r;
    for (int k = 0; k < 100; ++k) {
      const Eigen::VectorXd q = r.vec(7, 1.5), v = r.vec(7, 3.0), tau = r.vec(7, 150.0);
      const Eigen::MatrixXd M = massMatrix(p, ws, q);
      const Eigen::VectorXd h = biasForces(p, ws, q, v);
      const Eigen::VectorXd a = M.llt().solve(tau - h);
      EXPECT_LE((rnea(p, ws, q, v, a) - tau).norm() / tau.norm(), 1e-10);
    }
  }
}

TEST(PlanarDynamics, MassMatrixSymmetricPositiveDefiniteAndMatchesRnea) {
  TreeOptions o;
  o.rotor_inertia = true;
  const Planar p = biped(o);
  Workspace ws(p);
  Random r;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  for (int k = 0; k < 100; ++k) {
    const Eigen::VectorXd q = r.vec(7, 2.0);
    const Eigen::MatrixXd M = massMatrix(p, ws, q);
    EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 1e-3);
    // Column j of M from inverse dynamics: rnea(q, 0, e_j) - rnea(q, 0, 0).
    const Eigen::VectorXd g = rnea(p, ws, q, zero, zero);
    for (int j = 0; j < 7; ++j) {
      const Eigen::VectorXd col = rnea(p, ws, q, zero, Eigen::VectorXd::Unit(7, j)) - g;
      EXPECT_LE((col - M.col(j)).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(PlanarDynamics, KineticEnergyIsHalfVtMv) {
  TreeOptions o;
  o.rotor_inertia = true;
  o.load_mass = 15.0;
  const Planar p = biped(o);
  Workspace ws(p);
  Random r;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = r.vec(7, 2.0), v = r.vec(7, 3.0);
    const double T = 0.5 * v.dot(massMatrix(p, ws, q) * v);
    EXPECT_NEAR(kineticEnergy(p, ws, q, v), T, 1e-12 * T);
  }
}

TEST(PlanarDynamics, PointJacobianMatchesCentralDifferences) {
  const Planar p = biped();
  Workspace ws(p);
  Random r;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = r.vec(7, 1.5);
    for (int pt = 0; pt < p.pointCount(); ++pt) {
      const Eigen::MatrixXd J = pointJacobian(p, ws, q, pt);
      for (int j = 0; j < 7; ++j) {
        const double e = kSqrtEps;
        const Eigen::VectorXd dq = e * Eigen::VectorXd::Unit(7, j);
        const Vec2 fd = (pointPosition(p, ws, q + dq, pt) - pointPosition(p, ws, q - dq, pt)) / (2 * e);
        EXPECT_LE((fd - J.col(j)).norm(), 1e-7) << p.point(pt).name << " column " << j;
      }
    }
  }
}

TEST(PlanarDynamics, JdotQdotMatchesCentralDifferences) {
  const Planar p = biped();
  Workspace ws(p);
  Random r;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = r.vec(7, 1.5), v = r.vec(7, 3.0);
    for (int pt = 0; pt < p.pointCount(); ++pt) {
      // d/dt (J(q) v) at constant v along q' = v.
      const double e = kSqrtEps;
      const Eigen::MatrixXd Jp = pointJacobian(p, ws, q + e * v, pt);
      const Eigen::MatrixXd Jm = pointJacobian(p, ws, q - e * v, pt);
      const Vec2 fd = (Jp - Jm) * v / (2 * e);
      const Vec2 jd = pointJdotQdot(p, ws, q, v, pt);
      EXPECT_LE((fd - jd).norm(), 1e-6 * std::max(1.0, jd.norm())) << p.point(pt).name;
    }
  }
}

// dE/dt = v' tau along a = M^-1 (tau - h): the Coriolis matrix does no work (M' - 2C skew-symmetric).
TEST(PlanarDynamics, EnergyRateEqualsPowerOfTheTorques) {
  for (bool rotor : {false, true}) {
    TreeOptions o;
    o.rotor_inertia = rotor;
    o.load_mass = 5.0;
    const Planar p = biped(o);
    Workspace ws(p);
    Random r;
    auto energy = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
      return kineticEnergy(p, ws, q, v) + potentialEnergy(p, ws, q);
    };
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd q = r.vec(7, 1.5), v = r.vec(7, 3.0), tau = r.vec(7, 100.0);
      const Eigen::VectorXd a = massMatrix(p, ws, q).llt().solve(tau - biasForces(p, ws, q, v));
      const double e = 1e-5;
      const double dEdt = (energy(q + e * v, v + e * a) - energy(q - e * v, v - e * a)) / (2 * e);
      const double power = v.dot(tau);
      EXPECT_NEAR(dEdt, power, 1e-6 * std::max(1.0, std::abs(power)));
    }
  }
}

TEST(PlanarDynamics, PotentialEnergyGradientIsTheGravityTerm) {
  const Planar p = biped();
  Workspace ws(p);
  Random r;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = r.vec(7, 1.5);
    const Eigen::VectorXd G = biasForces(p, ws, q, zero);
    for (int j = 0; j < 7; ++j) {
      // V is O(300 J): a step of cbrt(eps) balances rounding (eps V / e) and truncation (e^2 V''').
      const double e = 1e-5;
      const Eigen::VectorXd d = e * Eigen::VectorXd::Unit(7, j);
      const double fd = (potentialEnergy(p, ws, q + d) - potentialEnergy(p, ws, q - d)) / (2 * e);
      EXPECT_NEAR(fd, G[j], 1e-6 * std::max(1.0, std::abs(G[j])));
    }
  }
}

TEST(PlanarDynamics, BadLinksAreRejected) {
  Planar p(Base::Floating, Vec2(0, -9.81));
  EXPECT_THROW(p.addLink({"a", 0, Vec2::Zero(), 1.0, Vec2::Zero(), 0.1, 0.0}), std::invalid_argument);
  p.addLink({"a", -1, Vec2::Zero(), 1.0, Vec2::Zero(), 0.1, 0.0});
  EXPECT_THROW(p.addLink({"b", 0, Vec2::Zero(), -1.0, Vec2::Zero(), 0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(p.addLink({"b", 3, Vec2::Zero(), 1.0, Vec2::Zero(), 0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(p.addLink({"a", 0, Vec2::Zero(), 1.0, Vec2::Zero(), 0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(p.pointIndex("foot"), std::invalid_argument);
}

}  // namespace

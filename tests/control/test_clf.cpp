// RES-CLF: the CARE solution (residual, closed form for Q = I), the bounds (7), and the Lie derivatives (10-11)
// against a finite difference of V along eta' = F eta + G mu.
#include "rcbf/control/clf.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace rcbf::control {
namespace {

TEST(Care, ClosedFormForIdentityWeight) {
  for (int m = 1; m <= 4; ++m) {
    const CareResult c = solveCare(transverseF(m), transverseG(m), Eigen::MatrixXd::Identity(2 * m, 2 * m));
    Eigen::MatrixXd P(2 * m, 2 * m);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m, m);
    P << std::sqrt(3.0) * I, I, I, std::sqrt(3.0) * I;  // double integrator, Q = I, R = I
    EXPECT_LE((c.P - P).cwiseAbs().maxCoeff(), 1e-12) << m;
    EXPECT_LE(c.residual, 1e-12) << m;
  }
}

TEST(Care, ResidualForRandomSystems) {
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int nx = 2 + trial % 5, nu = 1 + trial % 3;
    Eigen::MatrixXd F(nx, nx), G(nx, nu), L(nx, nx);
    for (Eigen::Index i = 0; i < F.size(); ++i) F(i) = n(rng);
    for (Eigen::Index i = 0; i < G.size(); ++i) G(i) = n(rng);
    for (Eigen::Index i = 0; i < L.size(); ++i) L(i) = n(rng);
    const Eigen::MatrixXd Q = L * L.transpose() + 0.5 * Eigen::MatrixXd::Identity(nx, nx);
    const CareResult c = solveCare(F, G, Q);
    // Residual recomputed here from the raw data, relative to the size of the terms.
    const Eigen::MatrixXd R = F.transpose() * c.P + c.P * F - c.P * G * G.transpose() * c.P + Q;
    const double scale = 1.0 + Q.cwiseAbs().maxCoeff() + (c.P * G * G.transpose() * c.P).cwiseAbs().maxCoeff();
    // Random unstable F with few inputs can be nearly unstabilisable (P up to 1e5): relative accuracy.
    EXPECT_LE(R.cwiseAbs().maxCoeff(), 1e-10 * scale) << trial;
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c.P).eigenvalues().minCoeff(), 0.0);
    EXPECT_LT((F - G * G.transpose() * c.P).eigenvalues().real().maxCoeff(), 0.0);  // stabilising
  }
}

// The CAREs the controllers solve: transverse dynamics (6) with random SPD weights Q: absolute residual <= 1e-12.
TEST(Care, TransverseDynamicsWithRandomWeights) {
  std::mt19937 rng(8);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int m = 1; m <= 6; ++m) {
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::MatrixXd L(2 * m, 2 * m);
      for (Eigen::Index i = 0; i < L.size(); ++i) L(i) = n(rng);
      const Eigen::MatrixXd Q = L * L.transpose() / (2.0 * m) + 0.1 * Eigen::MatrixXd::Identity(2 * m, 2 * m);
      const ResClf clf = makeResClf(m, 0.2, Q);
      const Eigen::MatrixXd F = transverseF(m), G = transverseG(m);
      const Eigen::MatrixXd R = F.transpose() * clf.P + clf.P * F - clf.P * G * G.transpose() * clf.P + Q;
      EXPECT_LE(R.cwiseAbs().maxCoeff(), 1e-12) << m << " " << trial;
      EXPECT_LE(clf.care_residual, 1e-12);
      const Eigen::VectorXd lq = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Q).eigenvalues();
      EXPECT_NEAR(clf.c3, lq.minCoeff() / clf.c2, 1e-14);
    }
  }
}

TEST(Care, RejectsBadInput) {
  const Eigen::MatrixXd F = transverseF(1), G = transverseG(1);
  EXPECT_THROW(solveCare(F, G, -Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
  EXPECT_THROW(solveCare(F, G, Eigen::MatrixXd::Identity(3, 3)), std::invalid_argument);
  EXPECT_THROW(solveCare(F, Eigen::MatrixXd::Zero(2, 1), Eigen::MatrixXd::Identity(2, 2)), std::invalid_argument);
  Eigen::MatrixXd Qns = Eigen::MatrixXd::Identity(2, 2);
  Qns(0, 1) = 0.5;
  EXPECT_THROW(solveCare(F, G, Qns), std::invalid_argument);
}

TEST(ResClf, BoundsSevenHoldOnRandomEta) {
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int m : {1, 2, 4}) {
    for (double eps : {0.05, 0.2, 0.5, 0.9}) {
      const ResClf clf = makeResClf(m, eps);
      EXPECT_LE(clf.care_residual, 1e-12);
      EXPECT_NEAR(clf.c3, 1.0 / clf.c2, 1e-15);  // Q = I
      ClfTerms t;
      for (int trial = 0; trial < 500; ++trial) {
        Eigen::VectorXd eta(2 * m);
        for (int i = 0; i < 2 * m; ++i) eta(i) = n(rng) * std::pow(10.0, n(rng));
        evaluateClf(clf, eta, 0.0, t);
        const double e2 = eta.squaredNorm();
        EXPECT_GE(t.V, clf.c1 * e2 * (1.0 - 1e-12));                      // eq. (7) left
        EXPECT_LE(t.V, clf.c2 / (eps * eps) * e2 * (1.0 + 1e-12));        // eq. (7) right
        EXPECT_NEAR(t.V, eta.dot(clf.P_eps * eta), 1e-12 * (1.0 + t.V));  // eq. (9)
      }
    }
  }
  EXPECT_THROW(makeResClf(2, 0.0), std::invalid_argument);
  EXPECT_THROW(makeResClf(2, 1.0), std::invalid_argument);
  EXPECT_THROW(makeResClf(2, -0.3), std::invalid_argument);
  EXPECT_THROW(makeResClf(2, std::nan("")), std::invalid_argument);
}

// eq. (10-11): V' = LfV + LgV mu along eta' = F eta + G mu (central finite difference); the RES condition (8)
// holds for the eps-rescaled LQR law mu = -(1/eps) G'P diag(I/eps, I) eta ([3]); the robust term of (41).
TEST(ResClf, LieDerivativesMatchFiniteDifference) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  const int m = 3;
  const ResClf clf = makeResClf(m, 0.25);
  const Eigen::MatrixXd F = transverseF(m), G = transverseG(m);
  ClfTerms t, tp, tm;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd eta(2 * m), mu(m);
    for (int i = 0; i < 2 * m; ++i) eta(i) = n(rng);
    for (int i = 0; i < m; ++i) mu(i) = n(rng);
    evaluateClf(clf, eta, 0.0, t);
    const double h = 1e-6;
    const Eigen::VectorXd deta = F * eta + G * mu;
    evaluateClf(clf, eta + h * deta, 0.0, tp);
    evaluateClf(clf, eta - h * deta, 0.0, tm);
    const double fd = (tp.V - tm.V) / (2 * h);
    EXPECT_NEAR(t.LfV + t.LgV.dot(mu), fd, 1e-6 * (1.0 + std::abs(fd)));
    EXPECT_NEAR(t.psi0, t.LfV + clf.c3 / clf.eps * t.V, 1e-12 * (1.0 + std::abs(t.psi0)));
    Eigen::VectorXd scale = Eigen::VectorXd::Ones(2 * m);
    scale.head(m).setConstant(1.0 / clf.eps);
    const Eigen::VectorXd mu_lqr = -(1.0 / clf.eps) * G.transpose() * clf.P * scale.asDiagonal() * eta;
    EXPECT_LE(t.psi0 + t.LgV.dot(mu_lqr), 1e-9 * (1.0 + t.V));
    // Robust term (41): the worst case of 2 eta'P_eps [0; dH] over |dH| <= 1 is |LgV|.
    ClfTerms tr;
    evaluateClf(clf, eta, 1.0, tr);
    const Eigen::VectorXd dH = t.LgV.transpose().normalized();
    EXPECT_NEAR(tr.psi0_max - tr.psi0, 2.0 * eta.dot(clf.P_eps * G * dH), 1e-10 * (1.0 + std::abs(tr.psi0_max)));
  }
}

}  // namespace
}  // namespace rcbf::control

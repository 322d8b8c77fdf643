// Uncertainty: eq. (23-24) as an identity, Remark 1, the VIOL split of barrier / constraint rows (49) as a bound
// over the input box, and the estimator's maxima and margin.
#include "random_terms.hpp"
#include "rcbf/control/io_linearization.hpp"
#include "rcbf/control/uncertainty.hpp"

#include <gtest/gtest.h>

#include <random>

namespace rcbf::control {
namespace {

using testing::perturbedTerms;
using testing::randomDims;
using testing::randomTerms;

TEST(Uncertainty, OutputIdentityTwentyThree) {
  std::mt19937 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  const Dimensions d = randomDims();
  for (int trial = 0; trial < 100; ++trial) {
    const AffineTerms t = randomTerms(d, rng);
    const AffineTerms tt = perturbedTerms(t, rng, 0.3, 1.0);
    const PointUncertainty pu = pointUncertainty(t, tt, d);
    IoLinearization io(3);
    io.compute(t.LgLfy, t.Lf2y);
    Eigen::VectorXd mu(3), u(3);
    for (int i = 0; i < 3; ++i) mu(i) = n(rng);
    io.input(mu, u);
    const Eigen::VectorXd ydd_true = tt.Lf2y + tt.LgLfy * u;  // eq. (2) on the true model
    EXPECT_LE((ydd_true - (mu + pu.delta1 + pu.delta2 * mu)).cwiseAbs().maxCoeff(), 1e-12 * (1 + ydd_true.norm()));
    // Remark 1: no mismatch, no uncertainty.
    const PointUncertainty zero = pointUncertainty(t, t, d);
    EXPECT_LE(zero.delta1.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(zero.delta2.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(zero.barrier_delta1.maxCoeff() + zero.barrier_delta2.maxCoeff(), 1e-12);
    EXPECT_LE(zero.constraint_delta1.maxCoeff() + zero.constraint_delta2.maxCoeff(), 1e-12);
  }
}

// For every u in the box: |h'_true(u) - mu_h| <= d1 + d2 |mu_h| with mu_h the nominal rate (eq. 49), and
// likewise for the constraint rows; at a box vertex the bound is attained up to the d2 term.
TEST(Uncertainty, ViolSplitBoundsTheTrueRate) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> un(0.0, 1.0);
  const Dimensions d = randomDims();
  const Eigen::VectorXd umin = Eigen::VectorXd::Constant(3, -5.0), umax = Eigen::VectorXd::Constant(3, 4.0);
  for (int trial = 0; trial < 100; ++trial) {
    const AffineTerms t = randomTerms(d, rng);
    const AffineTerms tt = perturbedTerms(t, rng, 0.2, 0.5);
    const PointUncertainty pu = pointUncertainty(t, tt, d, umin, umax);
    for (int s = 0; s < 50; ++s) {
      Eigen::VectorXd u(3);
      for (int i = 0; i < 3; ++i) u(i) = umin(i) + (umax(i) - umin(i)) * un(rng);
      for (int j = 0; j < d.n_barriers; ++j) {
        const double nominal = t.Lfh(j) + t.Lgh.row(j).dot(u), truth = tt.Lfh(j) + tt.Lgh.row(j).dot(u);
        EXPECT_LE(std::abs(truth - nominal), pu.barrier_delta1(j) + pu.barrier_delta2(j) * std::abs(nominal) + 1e-12);
      }
      for (int i = 0; i < d.n_constraints; ++i) {
        const double nominal = t.Acu.row(i).dot(u) - t.bcu(i), truth = tt.Acu.row(i).dot(u) - tt.bcu(i);
        EXPECT_LE(std::abs(truth - nominal), pu.constraint_delta1(i) + pu.constraint_delta2(i) * std::abs(nominal) + 1e-12);
      }
    }
  }
  // Without an input box the direction part of the mismatch cannot be bounded: +inf.
  const AffineTerms t = randomTerms(d, rng);
  const PointUncertainty pu = pointUncertainty(t, perturbedTerms(t, rng, 0.2, 0.5), d);
  EXPECT_TRUE(std::isinf(pu.barrier_delta1(0)));
}

// A one-output family: the true model scales the input gain by s and adds a drift a. Closed-form maxima below.
class Scaled final : public AffineSystem {
 public:
  Scaled(double s, double a) : s_(s), a_(a) {}
  Dimensions dimensions() const override { return {2, 1, 1, 1, 0}; }
  void evaluate(SystemData&, const Eigen::VectorXd& x, AffineTerms& out) const override {
    out.y(0) = x(0);
    out.dy(0) = x(1);
    out.LgLfy(0, 0) = 2.0 * s_;
    out.Lf2y(0) = -x(0) + a_;
    out.h(0) = 1.0 - x(0);
    out.Lfh(0) = -x(1) + a_;
    out.Lgh(0, 0) = -s_;
  }

 private:
  double s_, a_;
};

TEST(Uncertainty, EstimatorMaximaAndMargin) {
  const Scaled nominal(1.0, 0.0);
  const Scaled t1(1.2, 0.1), t2(0.9, -0.3);
  std::vector<Eigen::VectorXd> states;
  for (double p : {-1.0, 0.0, 0.5})
    for (double v : {-1.0, 1.0}) states.push_back((Eigen::VectorXd(2) << p, v).finished());
  EstimatorSettings es;
  es.margin = 1.5;
  es.u_min = Eigen::VectorXd::Constant(1, -2.0);
  es.u_max = Eigen::VectorXd::Constant(1, 2.0);
  const UncertaintyEstimate e = estimateUncertainty(nominal, {&t1, &t2}, states, es);
  // eq. (24): u* = x0/2, D2 = s - 1, D1 = (-x0 + a) + 2 s x0/2 = a + (s - 1) x0.  Over x0 in {-1, 0, 0.5}:
  // t1: |0.1 + 0.2 x0| <= 0.2,  t2: |-0.3 - 0.1 x0| <= 0.35.
  EXPECT_NEAR(e.raw.delta_G_max, 0.2, 1e-14);
  EXPECT_NEAR(e.raw.delta_H_max, 0.35, 1e-14);
  EXPECT_NEAR(e.bounds.delta_G_max, 0.3, 1e-14);
  EXPECT_NEAR(e.bounds.delta_H_max, 0.525, 1e-14);
  // Barrier: Lgh parallel (1 input) so r = 0: d2 = s - 1, d1 = |b_t - s b| with b = -v + (-1) x0/2, b_t = -v + a - s x0/2
  // -> d1 = |a - v + s v| = |a + (s - 1) v|: t1 max 0.3 (v = 1), t2 max |-0.3 - 0.1 v| = 0.4 (v = 1).
  EXPECT_NEAR(e.raw.barrier_delta2(0), 0.2, 1e-14);
  EXPECT_NEAR(e.raw.barrier_delta1(0), 0.4, 1e-14);
  EXPECT_NEAR(e.bounds.barrier_delta1(0), 0.6, 1e-14);
  EXPECT_EQ(e.n_states, 6);
  EXPECT_EQ(e.n_models, 2);
  EXPECT_DOUBLE_EQ(e.bounds.margin, 1.5);
  // Bad input.
  EXPECT_THROW(estimateUncertainty(nominal, {}, states, es), std::invalid_argument);
  EXPECT_THROW(estimateUncertainty(nominal, {&t1}, {}, es), std::invalid_argument);
  EXPECT_THROW(estimateUncertainty(nominal, {&t1}, {Eigen::VectorXd::Zero(3)}, es), std::invalid_argument);
  EXPECT_THROW(estimateUncertainty(nominal, {&t1}, {Eigen::VectorXd::Constant(2, NAN)}, es), std::invalid_argument);
  es.margin = 0.5;
  EXPECT_THROW(estimateUncertainty(nominal, {&t1}, states, es), std::invalid_argument);
}

}  // namespace
}  // namespace rcbf::control

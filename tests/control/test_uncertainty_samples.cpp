// Row bounds fitted to closed-loop samples (uncertainty.hpp, eq. 49/51): fitRowBound against hand-solved cases
// and an independent brute-force minimisation of Delta_1 / (1 - Delta_2), and SampleEstimator on a one-output
// double integrator whose true models scale and shift each row, with closed-form bounds.
#include "rcbf/control/uncertainty.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace rcbf::control {
namespace {

// fitRowBound searches 400 points of [0, max_delta2], then 400 intervals of [best - h, best + h] (h =
// max_delta2 / 400). The objective Delta_1(D2) / (1 - D2) is quasi-convex (convex numerator, positive affine
// denominator), so the refined minimiser is within one fine step 2 h / 400 of a true minimiser.
double fineStep(double max_delta2) { return 2.0 * max_delta2 / (400.0 * 400.0); }

// Independent reference: Delta_1(D2) = max(0, max_i e_i - D2 r_i) over all samples (no Pareto pruning), minimised
// over 1e5 + 1 equally spaced D2 (first minimiser).
struct Brute {
  double d1 = 0.0, d2 = 0.0, value = 0.0;
};
double delta1At(const std::vector<double>& e, const std::vector<double>& r, double d2) {
  double d1 = 0.0;
  for (std::size_t i = 0; i < e.size(); ++i) d1 = std::max(d1, e[i] - d2 * r[i]);
  return d1;
}
Brute bruteForce(const std::vector<double>& e, const std::vector<double>& r, double max_delta2) {
  Brute b;
  b.value = std::numeric_limits<double>::infinity();
  const int n = 100000;
  for (int i = 0; i <= n; ++i) {
    const double d2 = max_delta2 * i / n;
    const double d1 = delta1At(e, r, d2);
    if (d1 / (1.0 - d2) < b.value) b = {d1, d2, d1 / (1.0 - d2)};
  }
  return b;
}

TEST(UncertaintySamples, PureMultiplicativeErrorIsADelta2) {
  std::vector<double> e, r;
  for (int i = 0; i < 20; ++i) {
    r.push_back(0.5 + 0.37 * i);
    e.push_back(0.3 * r.back());
  }
  double d1 = -1, d2 = -1;
  fitRowBound(e, r, 0.9, d1, d2);
  EXPECT_EQ(d1, 0.0);
  // Every D2 >= 0.3 gives tightening 0, and the search keeps the first coarse grid point with it
  // (0.9 * 134 / 400 = 0.3015): the tolerance is one coarse step here, not the fine step.
  EXPECT_GE(d2, 0.3 - fineStep(0.9));
  EXPECT_LE(d2, 0.3 + 0.9 / 400.0);
  for (std::size_t i = 0; i < e.size(); ++i) EXPECT_LE(e[i], d1 + d2 * r[i] + 1e-15);
}

TEST(UncertaintySamples, PureAdditiveErrorIsADelta1) {
  // Constant error 2 with rates in [0, 1.9]: Delta_1(D2) = 2 - D2 r_min, tightening (2 - D2 r_min) / (1 - D2)
  // has derivative sign 2 - r_min > 0, so D2 = 0 and Delta_1 = 2 exactly.
  for (double r_min : {0.0, 0.5}) {
    std::vector<double> e(15, 2.0), r;
    for (int i = 0; i < 15; ++i) r.push_back(r_min + 0.1 * i);
    double d1 = -1, d2 = -1;
    fitRowBound(e, r, 0.9, d1, d2);
    EXPECT_EQ(d2, 0.0) << r_min;
    EXPECT_EQ(d1, 2.0) << r_min;
  }
  // With every rate above the error (r_min = 3 > 2) the tightening decreases in D2: the fit takes D2 =
  // max_delta2, Delta_1 = 2 - 0.5 * 3 = 0.5 (tightening 1 instead of 2).
  std::vector<double> e(10, 2.0), r;
  for (int i = 0; i < 10; ++i) r.push_back(3.0 + i);
  double d1 = -1, d2 = -1;
  fitRowBound(e, r, 0.5, d1, d2);
  EXPECT_DOUBLE_EQ(d2, 0.5);
  EXPECT_DOUBLE_EQ(d1, 0.5);
}

TEST(UncertaintySamples, MixedDataOptimumAtTheBreakpoint) {
  // Points (rate, error): (0, 1), (10, 4), plus dominated ones. Delta_1 = max(1, 4 - 10 D2): for D2 < 0.3 the
  // tightening (4 - 10 D2) / (1 - D2) decreases (4 - 10 < 0), for D2 > 0.3 it is 1 / (1 - D2), increasing.
  // Optimum D2 = 0.3, Delta_1 = 1, tightening 1 / 0.7.
  const std::vector<double> e = {1.0, 4.0, 0.5, 2.0, -3.0, 3.9}, r = {0.0, 10.0, 1.0, 8.0, 2.0, 10.0};
  double d1 = -1, d2 = -1;
  fitRowBound(e, r, 0.9, d1, d2);
  EXPECT_NEAR(d2, 0.3, fineStep(0.9));
  EXPECT_NEAR(d1, 1.0, 10.0 * fineStep(0.9));
  const Brute b = bruteForce(e, r, 0.9);
  EXPECT_NEAR(b.d2, 0.3, 0.9e-5);
  // Tightening: slope of the objective at most (10 + 4) / 0.1^2 in D2, times the fit's fine step.
  EXPECT_NEAR(d1 / (1.0 - d2), 1.0 / 0.7, 1400.0 * fineStep(0.9));
  EXPECT_NEAR(b.value, 1.0 / 0.7, 1400.0 * 0.9e-5);
}

TEST(UncertaintySamples, RandomDataEnvelopeAndOptimality) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> un(0.0, 1.0);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 5 + trial * 3;
    const double max_delta2 = 0.2 + 0.06 * trial;  // up to 0.86
    std::vector<double> e(n), r(n);
    for (int i = 0; i < n; ++i) {
      r[i] = 20.0 * un(rng);
      // Errors of both signs, growing with the rate in half of the trials.
      e[i] = (trial % 2 ? 0.4 * r[i] * un(rng) : 0.0) + 3.0 * (un(rng) - 0.4);
    }
    double d1 = -1, d2 = -1;
    fitRowBound(e, r, max_delta2, d1, d2);
    ASSERT_GE(d1, 0.0);
    ASSERT_GE(d2, 0.0);
    ASSERT_LE(d2, max_delta2);
    for (int i = 0; i < n; ++i) EXPECT_LE(e[i], d1 + d2 * r[i] + 1e-12) << "trial " << trial << " sample " << i;
    // Delta_1 is the smallest that works for this Delta_2 (some sample touches, or Delta_1 = 0).
    EXPECT_NEAR(d1, delta1At(e, r, d2), 1e-12);
    // Tightening against the brute-force minimum: the objective's slope in D2 is at most
    // (max r + max e) / (1 - max_delta2)^2; the fit is within its fine step of the true minimiser, the brute
    // force within its step max_delta2 / 1e5, and both are >= the true minimum.
    const Brute b = bruteForce(e, r, max_delta2);
    const double value = d1 / (1.0 - d2);
    const double slope = (20.0 + 11.0) / std::pow(1.0 - max_delta2, 2);
    EXPECT_LE(value, b.value + slope * fineStep(max_delta2)) << "trial " << trial;
    EXPECT_GE(value, b.value - slope * max_delta2 / 1e5) << "trial " << trial;
    if (b.value > 0.0) {
      EXPECT_NEAR(d2, b.d2, 2.0 * fineStep(max_delta2) + max_delta2 / 1e5) << "trial " << trial;
    } else {
      // Zero tightening is reached on [b.d2, max_delta2]: the fit returns the first coarse grid point there
      // (not the smallest Delta_2), i.e. up to one coarse step max_delta2 / 400 above it.
      EXPECT_EQ(d1, 0.0) << "trial " << trial;
      EXPECT_GE(d2, b.d2 - max_delta2 / 1e5) << "trial " << trial;
      EXPECT_LE(d2, b.d2 + max_delta2 / 400.0) << "trial " << trial;
    }
  }
}

TEST(UncertaintySamples, OneSidedNegativeErrorsNeedNoBound) {
  const std::vector<double> e = {-0.1, -5.0, -2.0, -1e-9}, r = {0.0, 3.0, 10.0, 1.0};
  double d1 = -1, d2 = -1;
  fitRowBound(e, r, 0.9, d1, d2);
  EXPECT_EQ(d1, 0.0);
  EXPECT_EQ(d2, 0.0);
}

TEST(UncertaintySamples, FitRowBoundRejectsBadInput) {
  double d1 = 0, d2 = 0;
  const std::vector<double> two = {1.0, 2.0}, one = {1.0};
  EXPECT_THROW(fitRowBound(two, one, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound({}, {}, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound(two, {1.0, -0.1}, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound({1.0, NAN}, two, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound(two, {1.0, NAN}, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound({1.0, INFINITY}, two, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound(two, {INFINITY, 1.0}, 0.5, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound(two, two, 1.0, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound(two, two, -0.1, d1, d2), std::invalid_argument);
  EXPECT_THROW(fitRowBound(two, two, NAN, d1, d2), std::invalid_argument);
  EXPECT_NO_THROW(fitRowBound(two, two, 0.0, d1, d2));
  EXPECT_EQ(d2, 0.0);  // max_delta2 = 0 allows only D2 = 0: Delta_1 = max error = 2
  EXPECT_EQ(d1, 2.0);
}

// ---------------------------------------------------------------------------------------------------------------
// A double integrator x = (p, v), output y = p, nominal y'' = -p + u, one barrier h = 1 - p - v with nominal
// h' = -v - u, one constraint row u <= 2 (nominal value nu_c = u - 2). A true model is given per row:
//   y''_t = -p + c + (1 + k) u,   h'_t = (1 - kb) h' - cb,   nu_c,t = (1 + kc) nu_c + cc.
// Then (eq. 24, u* = p):  D1 = c + k p,  D2 = k;  barrier error h' - h'_t = kb h' + cb;  constraint error
// nu_c,t - nu_c = kc nu_c + cc.
struct RowModel {
  double k = 0, c = 0, kb = 0, cb = 0, kc = 0, cc = 0;
};

class Integrator final : public AffineSystem {
 public:
  explicit Integrator(RowModel m) : m_(m) {}
  Dimensions dimensions() const override { return {2, 1, 1, 1, 1}; }
  void evaluate(SystemData&, const Eigen::VectorXd& x, AffineTerms& out) const override {
    const double p = x(0), v = x(1);
    out.y(0) = p;
    out.dy(0) = v;
    out.Lf2y(0) = -p + m_.c;
    out.LgLfy(0, 0) = 1.0 + m_.k;
    out.h(0) = 1.0 - p - v;
    out.Lfh(0) = (1.0 - m_.kb) * (-v) - m_.cb;
    out.Lgh(0, 0) = (1.0 - m_.kb) * (-1.0);
    out.Acu(0, 0) = 1.0 + m_.kc;
    out.bcu(0) = (1.0 + m_.kc) * 2.0 - m_.cc;
  }

 private:
  RowModel m_;
};

// Samples with nominal h' = {3, 0, -4, 1, -1} and nu_c = u - 2 = {-4, -1, 0, 1, 3}: u = {-2, 1, 2, 3, 5},
// v = -u - h'.
std::vector<InputSample> integratorSamples() {
  const double p[] = {0.5, -1.0, 0.0, 2.0, -0.3}, u[] = {-2.0, 1.0, 2.0, 3.0, 5.0}, hd[] = {3.0, 0.0, -4.0, 1.0, -1.0};
  std::vector<InputSample> s;
  for (int i = 0; i < 5; ++i)
    s.push_back({(Eigen::VectorXd(2) << p[i], -u[i] - hd[i]).finished(), Eigen::VectorXd::Constant(1, u[i]), {}, {}});
  return s;
}

const std::vector<double> kBarrierRate = {3.0, 0.0, 4.0, 1.0, 1.0};     // |h'|
const std::vector<double> kBarrierValue = {3.0, 0.0, -4.0, 1.0, -1.0};  // h'

TEST(UncertaintySamples, EstimatorMatchesTheClosedForm) {
  const Integrator nominal({});
  // Barrier errors 0.2 h' + 0.3 at h' = {3, 0, -4, 1, -1}: the front is (0, 0.3), (1, 0.5), (3, 0.9).
  // For D2 < 0.2, Delta_1 = 0.9 - 3 D2 and the tightening falls (0.9 - 3 < 0); for D2 > 0.2 it is 0.3 / (1 - D2).
  // Optimum (0.3, 0.2). Constraint: errors 0.25 nu + 0.5 at nu = {-4, -1, 0, 1, 3}, the same argument: (0.5, 0.25).
  const Integrator truth({0.1, 0.2, 0.2, 0.3, 0.25, 0.5});
  const std::vector<InputSample> samples = integratorSamples();
  SampleEstimatorSettings s;
  s.margin = 1.2;
  const UncertaintyEstimate est = estimateUncertaintyFromSamples(nominal, {&truth}, samples, s);
  // eq. (24): max |c + k p| over p = {0.5, -1, 0, 2, -0.3} is 0.2 + 0.1 * 2 = 0.4; |D2| = 0.1.
  EXPECT_NEAR(est.raw.delta_H_max, 0.4, 1e-15);
  EXPECT_NEAR(est.raw.delta_G_max, 0.1, 1e-15);
  const double tol = fineStep(s.max_delta2);
  EXPECT_NEAR(est.raw.barrier_delta2(0), 0.2, tol);
  EXPECT_NEAR(est.raw.barrier_delta1(0), 0.3, 3.0 * tol);
  EXPECT_NEAR(est.raw.constraint_delta2(0), 0.25, tol);
  EXPECT_NEAR(est.raw.constraint_delta1(0), 0.5, 4.0 * tol);
  EXPECT_EQ(est.n_states, 5);
  EXPECT_EQ(est.n_models, 1);
  // The hand-derived envelope holds at every sample: error <= Delta_1 + Delta_2 |rate|.
  for (int i = 0; i < 5; ++i) {
    EXPECT_LE(0.2 * kBarrierValue[i] + 0.3, est.raw.barrier_delta1(0) + est.raw.barrier_delta2(0) * kBarrierRate[i] + 1e-14);
    const double nu = samples[i].u(0) - 2.0;
    EXPECT_LE(0.25 * nu + 0.5, est.raw.constraint_delta1(0) + est.raw.constraint_delta2(0) * std::abs(nu) + 1e-14);
  }
  // Margin: every bound times 1.2 (0.3 and 0.24 stay below max_delta2).
  EXPECT_DOUBLE_EQ(est.bounds.margin, 1.2);
  EXPECT_DOUBLE_EQ(est.bounds.delta_H_max, 1.2 * est.raw.delta_H_max);
  EXPECT_DOUBLE_EQ(est.bounds.delta_G_max, 1.2 * est.raw.delta_G_max);
  EXPECT_DOUBLE_EQ(est.bounds.barrier_delta1(0), 1.2 * est.raw.barrier_delta1(0));
  EXPECT_DOUBLE_EQ(est.bounds.barrier_delta2(0), 1.2 * est.raw.barrier_delta2(0));
  EXPECT_DOUBLE_EQ(est.bounds.constraint_delta1(0), 1.2 * est.raw.constraint_delta1(0));
  EXPECT_DOUBLE_EQ(est.bounds.constraint_delta2(0), 1.2 * est.raw.constraint_delta2(0));
  EXPECT_NO_THROW(est.bounds.validate(nominal.dimensions()));
  // Margin 4: barrier Delta_2 0.8 stays, constraint Delta_2 1.0 is capped at max_delta2 = 0.9; Delta_1 not capped.
  s.margin = 4.0;
  const UncertaintyEstimate big = estimateUncertaintyFromSamples(nominal, {&truth}, samples, s);
  EXPECT_DOUBLE_EQ(big.bounds.barrier_delta2(0), 4.0 * big.raw.barrier_delta2(0));
  EXPECT_LT(big.bounds.barrier_delta2(0), 0.9);
  EXPECT_EQ(big.bounds.constraint_delta2(0), 0.9);
  EXPECT_DOUBLE_EQ(big.bounds.constraint_delta1(0), 4.0 * big.raw.constraint_delta1(0));
  EXPECT_NEAR(big.bounds.delta_H_max, 1.6, 1e-14);
}

TEST(UncertaintySamples, BarrierSignConvention) {
  const Integrator nominal({});
  const std::vector<InputSample> samples = integratorSamples();
  SampleEstimatorSettings s;
  // A truth whose h' is larger than nominal (h'_t = h' + 0.4) never makes the barrier row worse.
  const Integrator larger({0, 0, 0, -0.4, 0, 0});
  const UncertaintyEstimate one = estimateUncertaintyFromSamples(nominal, {&larger}, samples, s);
  EXPECT_EQ(one.raw.barrier_delta1(0), 0.0);
  EXPECT_EQ(one.raw.barrier_delta2(0), 0.0);
  EXPECT_EQ(one.raw.constraint_delta1(0), 0.0);
  EXPECT_EQ(one.raw.constraint_delta2(0), 0.0);
  // Two-sided (eq. 51): |error| = 0.4 everywhere, a sample has h' = 0, so Delta_1 = 0.4 for every D2: (0.4, 0).
  s.one_sided = false;
  const UncertaintyEstimate two = estimateUncertaintyFromSamples(nominal, {&larger}, samples, s);
  EXPECT_NEAR(two.raw.barrier_delta1(0), 0.4, 1e-15);
  EXPECT_EQ(two.raw.barrier_delta2(0), 0.0);
  // h'_t = h' - 0.4 (smaller: worse for h >= 0) gives (0.4, 0) one-sided.
  s.one_sided = true;
  const Integrator smaller({0, 0, 0, 0.4, 0, 0});
  const UncertaintyEstimate worse = estimateUncertaintyFromSamples(nominal, {&smaller}, samples, s);
  EXPECT_NEAR(worse.raw.barrier_delta1(0), 0.4, 1e-15);
  EXPECT_EQ(worse.raw.barrier_delta2(0), 0.0);
  // Constraint rows: the opposite sign. nu_t = nu - 0.5 (more satisfied) needs nothing one-sided, 0.5 two-sided.
  const Integrator looser({0, 0, 0, 0, 0, -0.5});
  EXPECT_EQ(estimateUncertaintyFromSamples(nominal, {&looser}, samples, s).raw.constraint_delta1(0), 0.0);
  s.one_sided = false;
  EXPECT_NEAR(estimateUncertaintyFromSamples(nominal, {&looser}, samples, s).raw.constraint_delta1(0), 0.5, 1e-15);
  // Two-sided on the mixed truth equals the brute-force fit of |0.2 h' + 0.3|.
  const Integrator mixed({0.1, 0.2, 0.2, 0.3, 0.25, 0.5});
  const UncertaintyEstimate m = estimateUncertaintyFromSamples(nominal, {&mixed}, samples, s);
  std::vector<double> abs_err;
  for (double hd : kBarrierValue) abs_err.push_back(std::abs(0.2 * hd + 0.3));
  const Brute b = bruteForce(abs_err, kBarrierRate, s.max_delta2);
  EXPECT_NEAR(m.raw.barrier_delta1(0) / (1.0 - m.raw.barrier_delta2(0)), b.value, 1e-4);
  EXPECT_NEAR(m.raw.barrier_delta2(0), b.d2, 1e-4);
  EXPECT_NEAR(m.raw.barrier_delta1(0), b.d1, 1e-4);
}

TEST(UncertaintySamples, TwoFamiliesEqualOneFamily) {
  const Integrator nominal({});
  const Integrator t1({0.1, 0.2, 0.2, 0.3, 0.25, 0.5}), t2({-0.2, 0.1, -0.1, 0.6, 0.1, -0.2});
  const std::vector<InputSample> all = integratorSamples();
  const std::vector<InputSample> a(all.begin(), all.begin() + 2), b(all.begin() + 2, all.end());
  SampleEstimator split(nominal.dimensions());
  split.add(nominal, {&t1, &t2}, a);
  split.add(nominal, {&t1, &t2}, b);
  EXPECT_EQ(split.samples(), 5);
  const UncertaintyEstimate x = split.estimate(), y = estimateUncertaintyFromSamples(nominal, {&t1, &t2}, all);
  EXPECT_EQ(x.raw.delta_H_max, y.raw.delta_H_max);
  EXPECT_EQ(x.raw.delta_G_max, y.raw.delta_G_max);
  EXPECT_EQ(x.bounds.barrier_delta1, y.bounds.barrier_delta1);
  EXPECT_EQ(x.bounds.barrier_delta2, y.bounds.barrier_delta2);
  EXPECT_EQ(x.bounds.constraint_delta1, y.bounds.constraint_delta1);
  EXPECT_EQ(x.bounds.constraint_delta2, y.bounds.constraint_delta2);
  EXPECT_EQ(x.n_states, y.n_states);
  EXPECT_EQ(x.n_models, 2);
  // delta_G_max = max |k| = 0.2 (t2); delta_H_max = max |c + k p| = max(0.4 (t1, p = 2), |0.1 - 0.2 * 2| = 0.3).
  EXPECT_NEAR(y.raw.delta_G_max, 0.2, 1e-15);
  EXPECT_NEAR(y.raw.delta_H_max, 0.4, 1e-15);
  // The pooled barrier fit covers both truths: errors kb h' + cb of t1 and t2 at every sample.
  for (const RowModel m : {RowModel{0, 0, 0.2, 0.3, 0, 0}, RowModel{0, 0, -0.1, 0.6, 0, 0}})
    for (int i = 0; i < 5; ++i)
      EXPECT_LE(m.kb * kBarrierValue[i] + m.cb, y.raw.barrier_delta1(0) + y.raw.barrier_delta2(0) * kBarrierRate[i] + 1e-14);
}

// Samples of a controller that reads an estimate and commands u while the plant is at x_true and receives u_true
// (InputSample): the constraint row's error is the true row at (x_true, u_true) against the nominal row at (x, u).
// The same state and torque fit the same bounds; a torque 0.5 above the command moves every constraint error by
// 0.5 (1 + kc) (the row A u - b with A = 1 + kc), which the fitted bound covers; the barrier rows stay at one state.
TEST(UncertaintySamples, MeasuredSamplesFitTheConstraintRowAtThePlantsTorque) {
  const Integrator nominal({}), truth({0.1, 0.2, 0.2, 0.3, 0.25, 0.5});
  const std::vector<InputSample> plain = integratorSamples();
  std::vector<InputSample> same = plain, more = plain;
  for (InputSample& x : same) {
    x.x_true = x.x;
    x.u_true = x.u;
  }
  for (InputSample& x : more) x.u_true = x.u.array() + 0.5;
  SampleEstimatorSettings one;
  one.margin = 1.0;
  const UncertaintyEstimate a = estimateUncertaintyFromSamples(nominal, {&truth}, plain, one);
  const UncertaintyEstimate b = estimateUncertaintyFromSamples(nominal, {&truth}, same, one);
  const UncertaintyEstimate c = estimateUncertaintyFromSamples(nominal, {&truth}, more, one);
  EXPECT_EQ(b.raw.constraint_delta1, a.raw.constraint_delta1);
  EXPECT_EQ(b.raw.constraint_delta2, a.raw.constraint_delta2);
  EXPECT_EQ(c.raw.barrier_delta1, a.raw.barrier_delta1);
  EXPECT_EQ(c.raw.barrier_delta2, a.raw.barrier_delta2);
  for (const InputSample& x : more) {  // every shifted error within the fitted bound
    const double nu = x.u(0) - 2.0;
    const double nu_t = (1.0 + 0.25) * x.u_true(0) - ((1.0 + 0.25) * 2.0 - 0.5);  // kc = 0.25, cc = 0.5
    EXPECT_LE(nu_t - nu, c.raw.constraint_delta1(0) + c.raw.constraint_delta2(0) * std::abs(nu) + 1e-12);
  }
  EXPECT_GT(c.raw.constraint_delta1(0) / (1 - c.raw.constraint_delta2(0)),
            a.raw.constraint_delta1(0) / (1 - a.raw.constraint_delta2(0)));
  std::vector<InputSample> bad = plain;
  bad[0].x_true = Eigen::VectorXd::Zero(3);
  SampleEstimator est(nominal.dimensions());
  EXPECT_THROW(est.add(nominal, {&truth}, bad), std::invalid_argument);
}

TEST(UncertaintySamples, EstimatorRejectsBadInput) {
  const Integrator nominal({}), truth({0.1, 0.2, 0.2, 0.3, 0.25, 0.5});
  SampleEstimator est(nominal.dimensions());
  EXPECT_THROW(est.estimate(), std::invalid_argument);  // no samples
  EXPECT_THROW(est.add(nominal, {}, integratorSamples()), std::invalid_argument);
  EXPECT_THROW(est.add(nominal, {&truth}, {{Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(1), {}, {}}}),
               std::invalid_argument);
  EXPECT_THROW(est.add(nominal, {&truth}, {{Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2), {}, {}}}),
               std::invalid_argument);
  EXPECT_THROW(est.add(nominal, {&truth}, {{Eigen::VectorXd::Constant(2, NAN), Eigen::VectorXd::Zero(1), {}, {}}}),
               std::invalid_argument);
  est.add(nominal, {&truth}, integratorSamples());
  SampleEstimatorSettings s;
  s.margin = 0.9;
  EXPECT_THROW(est.estimate(s), std::invalid_argument);
  s.margin = 1.0;
  s.max_delta2 = 1.0;
  EXPECT_THROW(est.estimate(s), std::invalid_argument);
  s.max_delta2 = 0.5;
  EXPECT_NO_THROW(est.estimate(s));
}

// The coverage check (RowCoverage): counts by hand on the integrator's five samples. Barrier errors
// 0.2 h' + 0.3 = {0.9, 0.3, -0.5, 0.5, 0.1} at |h'| = {3, 0, 4, 1, 1}; constraint errors 0.25 nu + 0.5 =
// {-0.5, 0.25, 0.5, 0.75, 1.25} at |nu| = {4, 1, 0, 1, 3}; |D1| = |0.2 + 0.1 p| = {0.25, 0.1, 0.2, 0.4, 0.17};
// |D2| = 0.1 (no ties with the thresholds below, so round-off cannot move a count).
TEST(UncertaintySamples, CoverageCountsTheSamplesBeyondEachBound) {
  const Integrator nominal({});
  const Integrator truth({0.1, 0.2, 0.2, 0.3, 0.25, 0.5});
  SampleEstimator est(nominal.dimensions());
  est.add(nominal, {&truth}, integratorSamples());
  UncertaintyBounds b = UncertaintyBounds::zero(nominal.dimensions());
  b.delta_H_max = 0.22;              // exceeded by 0.25 and 0.4
  b.delta_G_max = 0.05;              // exceeded by all five
  b.barrier_delta1(0) = 0.35;        // thresholds {0.65, 0.35, 0.75, 0.45, 0.45}: 0.9 and 0.5 exceed
  b.barrier_delta2(0) = 0.1;
  b.constraint_delta1(0) = 0.45;     // thresholds {1.25, 0.65, 0.45, 0.65, 1.05}: 0.5, 0.75, 1.25 exceed
  b.constraint_delta2(0) = 0.2;
  const std::vector<RowCoverage> c = est.coverage(b);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].row, "delta_H");
  EXPECT_EQ(c[1].row, "delta_G");
  EXPECT_EQ(c[2].row, "barrier_0");
  EXPECT_EQ(c[3].row, "constraint_0");
  const long expected[] = {2, 5, 2, 3};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(c[static_cast<std::size_t>(i)].pairs, 5) << c[static_cast<std::size_t>(i)].row;
    EXPECT_EQ(c[static_cast<std::size_t>(i)].exceeded, expected[i]) << c[static_cast<std::size_t>(i)].row;
  }
  EXPECT_DOUBLE_EQ(c[3].fraction(), 0.6);
  // Two-sided: |-0.5| = 0.5 > 0.75 at |h'| = 4? no; the constraint's |-0.5| = 0.5 > 1.25? no: the same counts.
  // Looser G bound: none. Two truths double the pairs.
  b.delta_G_max = 0.15;
  EXPECT_EQ(est.coverage(b)[1].exceeded, 0);
  EXPECT_EQ(est.coverage(b, true)[2].exceeded, 2);
  SampleEstimator two(nominal.dimensions());
  two.add(nominal, {&truth, &truth}, integratorSamples());
  EXPECT_EQ(two.coverage(b)[3].pairs, 10);
  EXPECT_EQ(two.coverage(b)[3].exceeded, 6);
  // A bound of the wrong size is an error, not a count.
  UncertaintyBounds wrong = b;
  wrong.barrier_delta1.resize(2);
  EXPECT_THROW(est.coverage(wrong), std::invalid_argument);
}

TEST(UncertaintySamples, RowCoverageIsStrict) {
  const RowCoverage c = rowCoverage("r", {0.5, 1.0, 1.5, 3.0, -2.0}, {1.0, 1.0, 1.0, 1.0, 0.0}, 0.5, 0.5);
  EXPECT_EQ(c.pairs, 5);
  EXPECT_EQ(c.exceeded, 2);  // 1.5 and 3.0 exceed 0.5 + 0.5; 1.0 equals it
  EXPECT_DOUBLE_EQ(c.fraction(), 0.4);
  EXPECT_EQ(rowCoverage("e", {}, {}, 0, 0).fraction(), 0.0);
  EXPECT_THROW(rowCoverage("bad", {1.0}, {}, 0, 0), std::invalid_argument);
}

}  // namespace
}  // namespace rcbf::control

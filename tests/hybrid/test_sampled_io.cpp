// The sampled-data signal models (hybrid/sampled_io.hpp) against their closed forms: the quantiser's error, the
// filtered difference's steady-state error on a sinusoid, the delay line's shift, the first-order lag's step
// response and held mean, the alpha-beta gains' double root.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "rcbf/hybrid/sampled_io.hpp"

namespace rcbf::hybrid {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Quantise, NearestCountWithinHalfACount) {
  const double step = 2.0 * kPi / 16384.0;  // a 14-bit encoder
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const double x = -1.7 + 3.4 * i / 9999.0;
    const double q = quantise(x, step);
    worst = std::max(worst, std::abs(q - x));
    EXPECT_NEAR(q / step, std::nearbyint(q / step), 1e-9);  // a whole number of counts
  }
  EXPECT_LE(worst, 0.5 * step + 1e-15);
  EXPECT_GT(worst, 0.49 * step);  // the bound is reached
  EXPECT_EQ(quantise(0.123, 0.0), 0.123);
  EXPECT_DOUBLE_EQ(quantise(7 * step + 0.4 * step, step), 7 * step);
}

// y = sin(w t) sampled at T: after the transient the estimate's error oscillates with the closed-form amplitude
// |H(e^(jwT)) - jw| (differenceFilterErrorGain).
void checkSinusoid(double w, double T, double T_f) {
  DifferenceFilter<1> f(T_f);
  Eigen::Matrix<double, 1, 1> y, v;
  y << 0.0;
  v << w;  // the true rate at t = 0
  f.reset(y, v);
  const double bound = differenceFilterErrorGain(w, T, T_f);
  double worst = 0.0;
  const int n = static_cast<int>(std::round(6.0 / T));
  for (int k = 1; k <= n; ++k) {
    const double t = k * T;
    y << std::sin(w * t);
    const double e = f.update(y, T)(0) - w * std::cos(w * t);
    if (t > 3.0) worst = std::max(worst, std::abs(e));  // 3 s >> T_f: the transient is gone
  }
  EXPECT_LE(worst, bound * (1 + 1e-9)) << "w " << w << " T_f " << T_f;
  EXPECT_GE(worst, bound * 0.98) << "w " << w << " T_f " << T_f;  // reached over a period
}

TEST(DifferenceFilter, ErrorOnASinusoidIsTheClosedForm) {
  checkSinusoid(2 * kPi * 2.0, 1e-3, 5e-3);   // a 2 Hz gait motion, 5 ms filter
  checkSinusoid(2 * kPi * 2.0, 1e-3, 0.0);    // the raw difference: the half-sample lag only
  checkSinusoid(2 * kPi * 10.0, 1e-3, 2e-3);
  // The raw difference's error on a slow sinusoid: w |sinc(wT/2) e^(-jwT/2) - 1| ~ w^2 T / 2.
  const double w = 2 * kPi;
  EXPECT_NEAR(differenceFilterErrorGain(w, 1e-3, 0.0), w * w * 1e-3 / 2, 1e-4 * w * w * 1e-3);
}

TEST(DelayLine, ShiftsByExactlyDSamples) {
  for (int d = 0; d <= 3; ++d) {
    DelayLine<2> line(d);
    Eigen::Vector2d first(-1.0, 2.0);
    line.fill(first);
    for (int k = 0; k < 30; ++k) {
      const Eigen::Vector2d u(k, 10.0 * k);
      const Eigen::Vector2d out = line.push(u);
      if (k >= d)
        EXPECT_EQ(out, Eigen::Vector2d(k - d, 10.0 * (k - d))) << "d " << d << " k " << k;
      else
        EXPECT_EQ(out, first);
    }
  }
  EXPECT_THROW(DelayLine<1>(11), std::invalid_argument);
  EXPECT_THROW(DelayLine<1>(-1), std::invalid_argument);
}

TEST(FirstOrderLag, StepResponseAndHeldMean) {
  const double Ta = 3e-3, h = 1e-3;
  FirstOrderLag<1> lag(Ta);
  Eigen::Matrix<double, 1, 1> zero, one;
  zero << 0.0;
  one << 1.0;
  lag.reset(zero);
  for (int k = 1; k <= 20; ++k) {
    const double before = lag.output()(0);
    const double mean = lag.hold(one, h)(0);
    // The mean of 1 - (1 - y0) exp(-t / Ta) over [0, h], by Simpson's rule on 2000 panels.
    double integral = 0.0;
    const int n = 2000;
    for (int i = 0; i <= n; ++i) {
      const double t = h * i / n, wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      integral += wgt * (1.0 - (1.0 - before) * std::exp(-t / Ta));
    }
    integral *= h / n / 3.0;
    EXPECT_NEAR(mean, integral / h, 1e-12);
    lag.advance(one, h);
    EXPECT_NEAR(lag.output()(0), 1.0 - std::exp(-k * h / Ta), 1e-14) << "k " << k;  // the step response
  }
  FirstOrderLag<1> none(0.0);
  EXPECT_EQ(none.hold(one, h)(0), 1.0);
}

TEST(AlphaBeta, ErrorDynamicsHaveTheDoubleRoot) {
  const double w = 100.0, T = 1e-3, p = std::exp(-w * T);
  const AlphaBeta g = alphaBetaGains(w, T);
  Eigen::Matrix2d A;
  A << 1 - g.alpha, (1 - g.alpha) * T, -g.beta / T, 1 - g.beta;
  EXPECT_NEAR(A.trace(), 2 * p, 1e-14);
  EXPECT_NEAR(A.determinant(), p * p, 1e-14);
  // A double root: A^k = p^(k-1) (k A - (k - 1) p I), the error's closed form after k samples.
  Eigen::Matrix2d Ak = Eigen::Matrix2d::Identity();
  const int k = 200;
  for (int i = 0; i < k; ++i) Ak = A * Ak;
  const Eigen::Matrix2d closed = std::pow(p, k - 1) * (k * A - (k - 1) * p * Eigen::Matrix2d::Identity());
  EXPECT_LT((Ak - closed).norm(), 1e-12 * closed.norm() + 1e-300);
  EXPECT_LT(Ak.norm(), 1e-4);
}

}  // namespace
}  // namespace rcbf::hybrid

// Barriers: eq. (20) against finite differences on a mechanical example, the reciprocal (16-17) and exponential
// rows, and the exponential fallback of a reciprocal barrier outside the safe set.
#include "rcbf/control/barrier.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rcbf::control {
namespace {

// A pendulum q'' = (u - b q' - m g l sin q) / (m l^2) with the position barrier g(q) = l cos q - c (tip above c).
struct Pendulum {
  double m = 1.3, l = 0.7, b = 0.2, grav = 9.81, c = -0.2;
  double qdd(double q, double qd, double u) const { return (u - b * qd - m * grav * l * std::sin(q)) / (m * l * l); }
  double g(double q) const { return l * std::cos(q) - c; }
};

TEST(Barrier, PositionBarrierMatchesFiniteDifference) {
  const Pendulum p;
  const double gamma_b = 3.0;
  for (double q : {-1.0, 0.2, 0.9}) {
    for (double qd : {-2.0, 0.5}) {
      for (double u : {-3.0, 1.0}) {
        // Lie derivatives of g along x' = f + g u, x = (q, qd):  Lfg = -l sin q qd,
        // Lf2g = -l cos q qd^2 - l sin q (-(b qd + m g l sin q)/(m l^2)),  LgLfg = -l sin q / (m l^2).
        const double Lfg = -p.l * std::sin(q) * qd;
        const double Lf2g = -p.l * std::cos(q) * qd * qd - p.l * std::sin(q) * p.qdd(q, qd, 0.0);
        const double LgLfg = -p.l * std::sin(q) / (p.m * p.l * p.l);
        Eigen::VectorXd h(1), Lfh(1);
        Eigen::MatrixXd Lgh(1, 1);
        setPositionBarrier(gamma_b, p.g(q), Lfg, Lf2g, Eigen::RowVectorXd::Constant(1, LgLfg), 0, h, Lfh, Lgh);
        // h(t) = gamma_b g + g' along the flow: central difference of h over a small step of the ODE.
        auto hOf = [&](double qq, double qqd) { return gamma_b * p.g(qq) - p.l * std::sin(qq) * qqd; };
        const double dt = 1e-6, a = p.qdd(q, qd, u);
        const double hp = hOf(q + dt * qd + 0.5 * dt * dt * a, qd + dt * a);
        const double hm = hOf(q - dt * qd + 0.5 * dt * dt * a, qd - dt * a);
        EXPECT_NEAR(h(0), hOf(q, qd), 1e-14);
        EXPECT_NEAR(Lfh(0) + Lgh(0, 0) * u, (hp - hm) / (2 * dt), 1e-6);
      }
    }
  }
  EXPECT_THROW(positionBarrier(0.0, 1.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(positionBarrier(-1.0, 1.0, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(positionBarrierValue(0.0, 1.0, 0.0), std::invalid_argument);
}

// The value helper is the h of positionBarrier, bit for bit (the footstep barriers and the walk monitor use it).
TEST(Barrier, PositionBarrierValueIsTheRowsH) {
  EXPECT_EQ(positionBarrierValue(800.0, 0.03, -1.5), 800.0 * 0.03 + -1.5);
  for (double g : {-0.2, 1e-7, 0.31})
    for (double gd : {-3.3, 0.0, 0.7}) EXPECT_EQ(positionBarrierValue(7.5, g, gd), positionBarrier(7.5, g, gd, 2.0).h);
  EXPECT_EQ(positionBarrier(7.5, 0.1, 0.7, 2.0).Lfh, 7.5 * 0.7 + 2.0);
}

TEST(Barrier, ReciprocalAndExponentialRows) {
  const Eigen::RowVectorXd Lgh = (Eigen::RowVectorXd(2) << 0.5, -2.0).finished();
  Eigen::RowVectorXd LgB(2);
  const double h = 0.4, Lfh = -0.3, gamma = 2.5;
  // Reciprocal: B = 1/h, B' = -h'/h^2, condition B' <= gamma / B, eqs. (16-17).
  BarrierRow r = barrierRow({BarrierKind::Reciprocal, gamma, 1e-9}, h, Lfh, Lgh, LgB);
  EXPECT_DOUBLE_EQ(r.B, 1.0 / h);
  EXPECT_DOUBLE_EQ(r.kappa, gamma / r.B);
  EXPECT_DOUBLE_EQ(r.LfB, -Lfh / (h * h));
  EXPECT_LE((LgB + Lgh / (h * h)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_FALSE(r.used_exponential_fallback);
  // Exponential: -h' <= gamma h.
  r = barrierRow({BarrierKind::Exponential, gamma, 1e-9}, h, Lfh, Lgh, LgB);
  EXPECT_DOUBLE_EQ(r.B, -h);
  EXPECT_DOUBLE_EQ(r.LfB, -Lfh);
  EXPECT_DOUBLE_EQ(r.kappa, gamma * h);
  EXPECT_LE((LgB + Lgh).cwiseAbs().maxCoeff(), 0.0);
  // Reciprocal outside the safe set: the exponential row is used and flagged.
  r = barrierRow({BarrierKind::Reciprocal, gamma, 1e-9}, -0.1, Lfh, Lgh, LgB);
  EXPECT_TRUE(r.used_exponential_fallback);
  EXPECT_DOUBLE_EQ(r.B, 0.1);
  EXPECT_DOUBLE_EQ(r.scale, -1.0);
}

}  // namespace
}  // namespace rcbf::control

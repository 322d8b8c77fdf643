// Footstep barriers: geometry (docs/rabbit.md section 6), derivatives by finite differences, and the eq. (20) row
// against a numerical derivative of h along a simulated motion of a 3-link chain with configuration-dependent inertia.
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace rcbf::walking;

namespace {

const FootstepBarrierShape kShape{0.5, 0.02, 1.0471975511965976, 0.0};
const FootstepWindow kWin{0.40, 0.45};

void expectDerivatives(const std::function<PositionBarrier(const Eigen::Vector2d&)>& f, const Eigen::Vector2d& r) {
  const double e = 1e-6;
  const PositionBarrier b = f(r);
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d rp = r, rm = r;
    rp[i] += e;
    rm[i] -= e;
    const PositionBarrier bp = f(rp), bm = f(rm);
    EXPECT_NEAR(b.dg[i], (bp.g - bm.g) / (2 * e), 1e-8);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(b.d2g(j, i), (bp.dg[j] - bm.dg[j]) / (2 * e), 1e-6);
  }
}

}  // namespace

TEST(FootstepBarriers, CirclesMeetTheGroundAtTheWindowEdges) {
  EXPECT_NEAR(footstepG1(kWin, kShape, {kWin.l_max, 0.0}).g, 0.0, 1e-15);
  EXPECT_NEAR(footstepG2(kWin, kShape, {kWin.l_min, 0.0}).g, 0.0, 1e-15);
  // Apex of O2 above its centre: the clearance.
  const Circle c = footstepCircle2(kWin, kShape);
  EXPECT_NEAR(c.center.y() + c.radius, kShape.clearance, 1e-15);
  EXPECT_NEAR(footstepG2(kWin, kShape, {c.center.x(), kShape.clearance}).g, 0.0, 1e-15);
  EXPECT_LT(footstepG2(kWin, kShape, {c.center.x(), 0.99 * kShape.clearance}).g, 0.0);
  // O2's wall meets the ground at angle2: the gradient of g2 at (l_min, 0) is the wall's outward normal.
  const Eigen::Vector2d n = footstepG2(kWin, kShape, {kWin.l_min, 0.0}).dg;
  EXPECT_NEAR(std::atan2(n.y(), n.x()), 0.5 * M_PI - kShape.angle2, 1e-12);
  // O1's wall is vertical at l_max: the gradient points along -x.
  const Eigen::Vector2d n1 = footstepG1(kWin, kShape, {kWin.l_max, 0.0}).dg;
  EXPECT_NEAR(n1.x(), -1.0, 1e-15);
  EXPECT_NEAR(n1.y(), 0.0, 1e-15);
}

TEST(FootstepBarriers, RabbitMdCircleIsTheShallowSpecialCase) {
  // The usual O2 (docs/rabbit.md section 6) passes through (0,0) and (l_min,0): angle2 = atan(a / R2),
  // R2 = (a^2 - c^2) / (2c), a = l_min/2.
  const double a = 0.5 * kWin.l_min, c = 0.02, R2 = (a * a - c * c) / (2 * c);
  FootstepBarrierShape s = kShape;
  s.angle2 = std::atan(a / R2);
  EXPECT_NEAR(footstepG2(kWin, s, {0.0, 0.0}).g, 0.0, 1e-12);
  EXPECT_NEAR(footstepCircle2(kWin, s).center.x(), a, 1e-12);
  // Its g2 at a touchdown in the middle of the window is tiny compared with the steep construction's.
  const Eigen::Vector2d mid(0.5 * (kWin.l_min + kWin.l_max), 0.0);
  EXPECT_LT(footstepG2(kWin, s, mid).g, 0.3 * footstepG2(kWin, kShape, mid).g);
  EXPECT_GT(footstepG2(kWin, kShape, mid).g, 0.02);
}

TEST(FootstepBarriers, AtTouchdownBothHoldExactlyInsideTheWindow) {
  for (double x = -0.4495; x <= 0.8; x += 0.001) {
    const bool inside = x >= kWin.l_min && x <= kWin.l_max;
    const bool safe = footstepG1(kWin, kShape, {x, 0.0}).g >= -1e-14 &&
                      footstepG2(kWin, kShape, {x, 0.0}).g >= -1e-14 && footstepG3(kWin, kShape, {x, 0.0}).g >= -1e-14;
    if (std::abs(x - kWin.l_min) > 1e-9 && std::abs(x - kWin.l_max) > 1e-9 && std::abs(x) > 1e-9) {
      EXPECT_EQ(inside || x < 0.0, safe) << "x = " << x;
    }
  }
  // Behind the stance foot on the ground (lift-off) all three barriers are positive.
  EXPECT_GT(footstepG1(kWin, kShape, {-0.45, 0.0}).g, 0.0);
  EXPECT_GT(footstepG2(kWin, kShape, {-0.45, 0.0}).g, 0.0);
  EXPECT_GT(footstepG3(kWin, kShape, {-0.45, 0.0}).g, 0.0);
  // O3 passes through the stance foot and through the abscissa of O2's centre (where O2 is at its apex).
  EXPECT_NEAR(footstepG3(kWin, kShape, {0.0, 0.0}).g, 0.0, 1e-15);
  EXPECT_NEAR(footstepG3(kWin, kShape, {footstepCircle2(kWin, kShape).center.x(), 0.0}).g, 0.0, 1e-14);
}

TEST(FootstepBarriers, InsetShrinksTheWindowAndRejectsEmptyOnes) {
  FootstepBarrierShape s = kShape;
  s.inset = 0.005;
  const FootstepWindow w = barrierWindow({0.40, 0.45}, s);
  EXPECT_DOUBLE_EQ(w.l_min, 0.405);
  EXPECT_DOUBLE_EQ(w.l_max, 0.445);
  EXPECT_THROW(barrierWindow({0.40, 0.409}, s), std::invalid_argument);
  s.R1 = -1.0;
  EXPECT_THROW(barrierWindow({0.40, 0.45}, s), std::invalid_argument);
  s = kShape;
  s.angle2 = 1.6;
  EXPECT_THROW(barrierWindow({0.40, 0.45}, s), std::invalid_argument);
}

TEST(FootstepBarriers, GradientAndHessianMatchFiniteDifferences) {
  for (const Eigen::Vector2d& r : {Eigen::Vector2d(-0.3, 0.05), Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.42, 0.01),
                                  Eigen::Vector2d(0.6, -0.02)}) {
    expectDerivatives([](const Eigen::Vector2d& x) { return footstepG1(kWin, kShape, x); }, r);
    expectDerivatives([](const Eigen::Vector2d& x) { return footstepG2(kWin, kShape, x); }, r);
    expectDerivatives([](const Eigen::Vector2d& x) { return footstepG3(kWin, kShape, x); }, r);
  }
}

namespace {

// A planar 3-link chain: r(q) = sum_i l_i (sin phi_i, cos phi_i), phi_i = q_1 + ... + q_i, with a made-up
// configuration-dependent SPD inertia D(q), bias H(q, dq) and input matrix B (3 x 2). Only the chain rule matters.
struct Chain {
  Eigen::Vector3d l{0.4, 0.4, 0.3};
  Eigen::Vector3d phi(const Eigen::Vector3d& q) const { return {q[0], q[0] + q[1], q[0] + q[1] + q[2]}; }
  Eigen::Vector2d r(const Eigen::Vector3d& q) const {
    const Eigen::Vector3d p = phi(q);
    Eigen::Vector2d out = Eigen::Vector2d::Zero();
    for (int i = 0; i < 3; ++i) out += l[i] * Eigen::Vector2d(std::sin(p[i]), std::cos(p[i]));
    return out;
  }
  Eigen::Matrix<double, 2, 3> J(const Eigen::Vector3d& q) const {
    const Eigen::Vector3d p = phi(q);
    Eigen::Matrix<double, 2, 3> out = Eigen::Matrix<double, 2, 3>::Zero();
    for (int j = 0; j < 3; ++j)
      for (int i = j; i < 3; ++i) out.col(j) += l[i] * Eigen::Vector2d(std::cos(p[i]), -std::sin(p[i]));
    return out;
  }
  Eigen::Vector2d Jdot_dq(const Eigen::Vector3d& q, const Eigen::Vector3d& dq) const {
    const Eigen::Vector3d p = phi(q), w = phi(dq);
    Eigen::Vector2d out = Eigen::Vector2d::Zero();
    for (int i = 0; i < 3; ++i) out += l[i] * w[i] * w[i] * Eigen::Vector2d(-std::sin(p[i]), -std::cos(p[i]));
    return out;
  }
  Eigen::Matrix3d D(const Eigen::Vector3d& q) const {
    Eigen::Matrix3d M;
    M << 2.0 + std::cos(q[1]), 0.3 * std::sin(q[2]), 0.1, 0.3 * std::sin(q[2]), 1.5, 0.2 * std::cos(q[0]), 0.1,
        0.2 * std::cos(q[0]), 1.0;
    return M;
  }
  Eigen::Vector3d H(const Eigen::Vector3d& q, const Eigen::Vector3d& dq) const {
    return {9.81 * std::sin(q[0]) + 0.5 * dq[1] * dq[1], 0.3 * dq[0] * dq[2], -std::cos(q[2]) + 0.2 * dq[0]};
  }
  Eigen::Matrix<double, 3, 2> B() const { return (Eigen::Matrix<double, 3, 2>() << 1, 0, 0, 1, 0.5, -0.5).finished(); }
  Eigen::Vector3d ddq(const Eigen::Vector3d& q, const Eigen::Vector3d& dq, const Eigen::Vector2d& u) const {
    return D(q).ldlt().solve(B() * u - H(q, dq));
  }
  SwingFootState state(const Eigen::Vector3d& q, const Eigen::Vector3d& dq) const {
    SwingFootState s;
    s.r = r(q);
    s.J = J(q);
    s.r_dot = s.J * dq;
    s.Jdot_dq = Jdot_dq(q, dq);
    const auto ldlt = D(q).ldlt();
    s.Dinv_B = ldlt.solve(Eigen::MatrixXd(B()));
    s.Dinv_H = ldlt.solve(H(q, dq));
    return s;
  }
};

}  // namespace

TEST(FootstepBarriers, ChainKinematicsMatchFiniteDifferences) {
  const Chain c;
  const Eigen::Vector3d q(0.3, -0.7, 0.4), dq(1.1, -0.6, 2.0);
  const double e = 1e-6;
  Eigen::Matrix<double, 2, 3> Jfd;
  for (int j = 0; j < 3; ++j) {
    Eigen::Vector3d dqj = Eigen::Vector3d::Unit(j) * e;
    Jfd.col(j) = (c.r(q + dqj) - c.r(q - dqj)) / (2 * e);
  }
  EXPECT_LT((Jfd - c.J(q)).norm(), 1e-8);
  const Eigen::Vector2d jd = (c.J(q + e * dq) - c.J(q - e * dq)) / (2 * e) * dq;
  EXPECT_LT((jd - c.Jdot_dq(q, dq)).norm(), 1e-7);
}

TEST(FootstepBarriers, RowMatchesTheDerivativeOfHAlongSimulatedMotion) {
  const Chain c;
  const double gamma_b = 50.0;
  const FootstepWindow win{0.45, 0.50};
  Eigen::Vector3d q(0.9, -1.2, 0.5), dq(0.8, -0.4, 1.5);
  const Eigen::Vector2d u(3.0, -2.0);
  // h(t) along an RK4 integration with constant u; compare (h(t+dt)-h(t-dt))/(2dt) with Lf_h + Lg_h u.
  auto hOf = [&](int which, const Eigen::Vector3d& qq, const Eigen::Vector3d& vv) {
    const SwingFootState s = c.state(qq, vv);
    const PositionBarrier g = which == 1   ? footstepG1(win, kShape, s.r)
                              : which == 2 ? footstepG2(win, kShape, s.r)
                                           : footstepG3(win, kShape, s.r);
    BarrierRow row;
    relativeDegreeTwoRow(g, s, gamma_b, row);
    return row;
  };
  auto rk4 = [&](Eigen::Vector3d& qq, Eigen::Vector3d& vv, double h) {
    const auto f = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return c.ddq(a, b, u); };
    const Eigen::Vector3d k1q = vv, k1v = f(qq, vv);
    const Eigen::Vector3d k2q = vv + 0.5 * h * k1v, k2v = f(qq + 0.5 * h * k1q, vv + 0.5 * h * k1v);
    const Eigen::Vector3d k3q = vv + 0.5 * h * k2v, k3v = f(qq + 0.5 * h * k2q, vv + 0.5 * h * k2v);
    const Eigen::Vector3d k4q = vv + h * k3v, k4v = f(qq + h * k3q, vv + h * k3v);
    qq += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    vv += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  };
  const double dt = 1e-4;
  for (int sample = 0; sample < 5; ++sample) {
    for (int i = 0; i < 500; ++i) rk4(q, dq, dt);  // move along the motion between checks
    Eigen::Vector3d qm = q, vm = dq, qp = q, vp = dq;
    rk4(qm, vm, -dt);
    rk4(qp, vp, dt);
    for (int which : {1, 2, 3}) {
      const BarrierRow row = hOf(which, q, dq);
      const double hdot_fd = (hOf(which, qp, vp).h - hOf(which, qm, vm).h) / (2 * dt);
      const double hdot = row.Lf_h + row.Lg_h.dot(u.transpose());
      EXPECT_NEAR(hdot, hdot_fd, 1e-5 * (1.0 + std::abs(hdot))) << "barrier " << which << " sample " << sample;
      // g_dot is the time derivative of g along the motion.
      const double gdot_fd = (hOf(which, qp, vp).g - hOf(which, qm, vm).g) / (2 * dt);
      EXPECT_NEAR(row.g_dot, gdot_fd, 1e-7 * (1.0 + std::abs(gdot_fd)));
      EXPECT_NEAR(row.h, gamma_b * row.g + row.g_dot, 1e-12);
    }
  }
}

// The row goes through the control layer's eq. (20) helper with the operations of the sum written out, in the
// same order: bit-identical to  h = gamma_b g + g_dot  and
// Lf_h = gamma_b g_dot + dg Jdot_dq - dg J Dinv_H + r_dot' d2g r_dot  (the code before the helper).
TEST(FootstepBarriers, RowIsTheWrittenOutSumBitForBit) {
  const Chain c;
  const FootstepWindow win{0.45, 0.50};
  for (const double gamma_b : {50.0, 800.0}) {
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.9, -1.2, 0.5), Eigen::Vector3d(0.2, -0.3, 1.1)}) {
      const Eigen::Vector3d dq(0.8, -0.4, 1.5);
      const SwingFootState s = c.state(q, dq);
      for (int which : {1, 2, 3}) {
        const PositionBarrier g = which == 1   ? footstepG1(win, kShape, s.r)
                                  : which == 2 ? footstepG2(win, kShape, s.r)
                                               : footstepG3(win, kShape, s.r);
        BarrierRow row;
        relativeDegreeTwoRow(g, s, gamma_b, row);
        const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 16> dgJ = g.dg.transpose() * s.J;
        const double g_dot = g.dg.dot(s.r_dot);
        EXPECT_EQ(row.h, gamma_b * g.g + g_dot) << which;
        EXPECT_EQ(row.Lf_h, gamma_b * g_dot + g.dg.dot(s.Jdot_dq) - dgJ.dot(s.Dinv_H.transpose()) +
                                s.r_dot.dot(g.d2g * s.r_dot))
            << which;
      }
    }
  }
}

// exit_line (footstep_barriers.hpp): g3 = max(O3's circle barrier, l_f - x_c2). The ground it forbids is O3's, the
// line is chosen low and past x_c2 (where the shallow circle gives ~1 mm), the circle behind and high.
TEST(FootstepBarriers, ExitLineKeepsTheForbiddenGroundAndReplacesTheShallowWallNearTheLanding) {
  FootstepBarrierShape circle = kShape, line = kShape;
  circle.clearance = line.clearance = 0.005;  // the config's shallow O3
  circle.exit_line = false;
  line.exit_line = true;
  const FootstepWindow win{0.45, 0.5};
  const double x_c2 = footstepCircle2(win, line).center.x();
  EXPECT_NEAR(2.0 * footstepCircle3(win, line).center.x(), x_c2, 1e-15);
  for (double x = 0.0005; x <= 0.8; x += 0.0005) {
    const double gc = footstepG3(win, circle, {x, 0.0}).g, gl = footstepG3(win, line, {x, 0.0}).g;
    EXPECT_GE(gl, gc);
    if (std::abs(x - x_c2) > 1e-9) {
      EXPECT_EQ(gc >= 0.0, gl >= 0.0) << "x = " << x;
    }
  }
  // 2 cm past x_c2, 0.5 mm up: the circle gives ~1.6 mm, the line 2 cm with gradient (1, 0) and no curvature.
  const Eigen::Vector2d land(x_c2 + 0.02, 0.0005);
  const PositionBarrier c = footstepG3(win, circle, land), l = footstepG3(win, line, land);
  EXPECT_LT(c.g, 0.003);
  EXPECT_GT(c.g, 0.0005);
  EXPECT_DOUBLE_EQ(l.g, land.x() - x_c2);
  EXPECT_EQ(l.dg, Eigen::Vector2d(1.0, 0.0));
  EXPECT_TRUE(l.d2g.isZero(0.0));
  // Behind the stance foot and high in the swing: the circle, unchanged bit for bit.
  for (const Eigen::Vector2d& r : {Eigen::Vector2d(-0.3, 0.05), Eigen::Vector2d(0.2, 0.08), Eigen::Vector2d(0.1, 0.01)}) {
    const PositionBarrier a = footstepG3(win, circle, r), b = footstepG3(win, line, r);
    EXPECT_EQ(a.g, b.g);
    EXPECT_EQ(a.dg, b.dg);
    EXPECT_EQ(a.d2g, b.d2g);
  }
  // Away from the switch (where the two are equal) the derivatives are the chosen branch's.
  expectDerivatives([&](const Eigen::Vector2d& x) { return footstepG3(win, line, x); }, land);
}

// Footstep placement barriers g1, g2, g3 (docs/rabbit.md section 6) and their eq. (20) rows.
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include "rcbf/control/barrier.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::walking {
namespace {

// Distance barrier s * (|r - c| - rho) with its gradient and Hessian (s = +1 outside, -1 inside the circle).
PositionBarrier circleBarrier(const Eigen::Vector2d& r, const Eigen::Vector2d& c, double rho, double s) {
  const Eigen::Vector2d d = r - c;
  const double n = d.norm();
  if (!(n > 1e-12)) throw std::invalid_argument("footstep barrier: swing foot at a circle centre (undefined gradient)");
  PositionBarrier b;
  b.g = s * (n - rho);
  b.dg = s * d / n;
  b.d2g = s * (Eigen::Matrix2d::Identity() - d * d.transpose() / (n * n)) / n;
  return b;
}

}  // namespace

FootstepWindow barrierWindow(const FootstepWindow& stone, const FootstepBarrierShape& shape) {
  if (!(shape.inset >= 0.0)) throw std::invalid_argument("footstep barriers: inset must be >= 0, got " + std::to_string(shape.inset));
  if (!(shape.R1 > 0.0)) throw std::invalid_argument("footstep barriers: R1 must be > 0, got " + std::to_string(shape.R1));
  FootstepWindow w = stone;
  w.l_min = stone.l_min + shape.inset;
  w.l_max = stone.l_max - shape.inset;
  if (!(w.l_max > w.l_min))
    throw std::invalid_argument("footstep barriers: window [" + std::to_string(stone.l_min) + ", " +
                                std::to_string(stone.l_max) + "] is empty after inset " + std::to_string(shape.inset));
  footstepCircle3(w, shape);  // validates clearance, angle2 and the room for O3
  return w;
}

Circle footstepCircle2(const FootstepWindow& window, const FootstepBarrierShape& shape) {
  if (!(shape.clearance > 0.0))
    throw std::invalid_argument("footstep barriers: clearance must be > 0, got " + std::to_string(shape.clearance));
  if (!(shape.angle2 > 0.0 && shape.angle2 < 1.5707963267948966))
    throw std::invalid_argument("footstep barriers: angle2 must be in (0, pi/2) rad, got " + std::to_string(shape.angle2));
  const double cs = std::cos(shape.angle2);
  const double d = shape.clearance * cs / (1.0 - cs);
  Circle c;
  c.center = Eigen::Vector2d(window.l_min - d * std::tan(shape.angle2), window.height - d);
  c.radius = d / cs;
  return c;
}

PositionBarrier footstepG1(const FootstepWindow& window, const FootstepBarrierShape& shape, const Eigen::Vector2d& r) {
  return circleBarrier(r, Eigen::Vector2d(-shape.R1, window.height), shape.R1 + window.l_max, -1.0);
}

PositionBarrier footstepG2(const FootstepWindow& window, const FootstepBarrierShape& shape, const Eigen::Vector2d& r) {
  const Circle c = footstepCircle2(window, shape);
  return circleBarrier(r, c.center, c.radius, 1.0);
}

bool hasHeights(const FootstepWindow& window) { return window.stance_front < 1e299; }

double footstepCorner(const FootstepWindow& window) {
  return hasHeights(window) && window.height < 0.0 ? window.stance_front : 0.0;
}

Circle footstepCircle3(const FootstepWindow& window, const FootstepBarrierShape& shape) {
  const double c = shape.clearance;
  if (hasHeights(window)) {
    // The arc of sagitta c from p = (p0, 0) to q = (x_c2, dh): radius (a^2 + c^2) / (2 c) for the half chord a,
    // centre on the chord's bisector, below the chord.
    const Eigen::Vector2d p(footstepCorner(window), 0.0);
    const Eigen::Vector2d q(footstepCircle2(window, shape).center.x(), window.height);
    const double a = 0.5 * (q - p).norm();
    if (!(q.x() - p.x() > 2.0 * c))
      throw std::invalid_argument("footstep barriers: circle O3 needs the target's near edge more than 2 clearance "
                                  "beyond the stance stone's corner; got " + std::to_string(q.x() - p.x()) + " m");
    const Eigen::Vector2d u = (q - p) / (2.0 * a);     // along the chord
    const Eigen::Vector2d down(u.y(), -u.x());          // its normal away from the apex (x forward: z < 0 side)
    Circle o;
    o.radius = (a * a + c * c) / (2.0 * c);
    o.center = 0.5 * (p + q) + (o.radius - c) * down;
    return o;
  }
  const double a = 0.5 * footstepCircle2(window, shape).center.x();
  if (!(a > c))
    throw std::invalid_argument("footstep barriers: circle O3 needs l_min - clearance-dependent offset > 2 clearance; "
                                "got l_min " + std::to_string(window.l_min) + ", clearance " + std::to_string(c));
  const double R3 = (a * a - c * c) / (2.0 * c);
  Circle o;
  o.center = Eigen::Vector2d(a, -R3);
  o.radius = std::sqrt(R3 * R3 + a * a);
  return o;
}

PositionBarrier footstepG3(const FootstepWindow& window, const FootstepBarrierShape& shape, const Eigen::Vector2d& r) {
  const Circle c = footstepCircle3(window, shape);
  PositionBarrier b = circleBarrier(r, c.center, c.radius, 1.0);
  // The exit line l_f - x_c2 (x_c2 = 2 a3: O3's right crossing), where it is the larger (header comment).
  const double exit = hasHeights(window) ? footstepCircle2(window, shape).center.x() : 2.0 * c.center.x();
  const double line = r.x() - exit;
  if (shape.exit_line && line > b.g) {
    b.g = line;
    b.dg = Eigen::Vector2d(1.0, 0.0);
    b.d2g.setZero();
  }
  if (hasHeights(window)) {
    const double behind = footstepCorner(window) - r.x();
    if (behind > b.g) {
      b.g = behind;
      b.dg = Eigen::Vector2d(-1.0, 0.0);
      b.d2g.setZero();
    }
  }
  return b;
}

void relativeDegreeTwoRow(const PositionBarrier& g, const SwingFootState& s, double gamma_b, BarrierRow& out) {
  const auto n = s.J.cols();
  if (s.J.rows() != 2 || s.Dinv_B.rows() != n || s.Dinv_H.size() != n || s.Dinv_B.cols() > 8 || n > 16)
    throw std::invalid_argument("footstep barrier row: SwingFootState sizes must be J 2 x n, Dinv_B n x m (n <= 16, m <= 8), Dinv_H n");
  const Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 16> dgJ = g.dg.transpose() * s.J;
  out.g = g.g;
  out.g_dot = g.dg.dot(s.r_dot);
  // eq. (20) through the control layer's helper: h = gamma_b g + g_dot, h_dot = gamma_b g_dot + Lf2g with
  // Lf2g = dg Jdot_dq - dg J Dinv_H + r_dot' d2g r_dot. The helper gets Lf2g's first term and the other two are
  // added after it, left to right: the same operations in the same order as the sum written out.
  const control::PositionBarrier pb = control::positionBarrier(gamma_b, out.g, out.g_dot, g.dg.dot(s.Jdot_dq));
  out.h = pb.h;
  out.Lf_h = pb.Lfh - dgJ.dot(s.Dinv_H.transpose()) + s.r_dot.dot(g.d2g * s.r_dot);
  out.Lg_h.noalias() = dgJ * s.Dinv_B;
}

}  // namespace rcbf::walking

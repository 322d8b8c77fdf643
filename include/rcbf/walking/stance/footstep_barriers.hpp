#pragma once
// Footstep placement barriers h1, h2, h3 for walking on stepping stones (paper section V, its ref. [14];
// geometry: docs/rabbit.md section 6; choices and measurements: docs/experiment.md).
//
// r = (l_f, h_f): swing foot position relative to the stance foot, in the world frame (x forward, z up), m.
// The next stone spans l_min <= l_f <= l_max at touchdown (h_f = 0).
//   g1(r) = R1 + l_max - || r - (-R1, 0) ||  >= 0   inside circle O1 (centre on the ground), whose wall meets the
//                                                  ground vertically at l_max;
//   g2(r) = || r - c2 || - rho2              >= 0   outside circle O2 through (l_min, 0), with its apex
//                                                  `clearance` above the ground and its wall meeting the ground at
//                                                  `angle2` from the horizontal: c2 = (l_min - d tan(angle2), -d),
//                                                  rho2 = d / cos(angle2), d = clearance cos(angle2) / (1 - cos(angle2)).
// The usual O2 (through (0,0) and (l_min,0)) is the special case tan(angle2) = (l_min/2) / R2: its wall meets the
// ground at a shallow angle (2 atan(2 clearance / l_min), ~3 deg for 5 mm), so that g2 ~ 1 mm at a touchdown
// inside the window and h2 = gamma_b g2 + g2' >= 0 forbids any touchdown speed. A steep wall (60 deg by default
// here, 75 deg in config/experiment.yaml) keeps g2 of the order of the distance from l_min and lets the foot come
// down (docs/experiment.md; docs/rabbit.md section 6).
// A steep O2 alone would leave the ground between the stance foot and O2's left crossing open, so a third circle
// covers it:
//   g3(r) = || r - (a3, -R3) || - sqrt(R3^2 + a3^2) >= 0   outside circle O3 through (0,0) and (x_c2, 0), the
//                                                  abscissa of O2's centre, apex `clearance`:
//                                                  a3 = x_c2 / 2, R3 = (a3^2 - c^2) / (2c)  (the usual O2's shape).
// Inside O2 or O3 covers the ground on (0, l_min); at touchdown (h_f = 0, l_f > 0) the three give
// l_min <= l_f <= l_max.
// O3's wall meets the ground at a shallow angle, so at a touchdown inside the window g3 is small and
// h3 = gamma_b g3 + g3' reaches 0 in the last part of the descent (what that does to the QP, measured:
// docs/results.md "The footstep barrier's exit line"). With exit_line (default) the barrier is the union of
// "outside O3" and "beyond O3's right crossing":
//   g3(r) = max( || r - (a3, -R3) || - sqrt(R3^2 + a3^2),  l_f - x_c2 )
// a nonsmooth barrier of the max kind (the row of the larger one); on the ground (h_f = 0) both are >= 0 exactly
// where l_f >= x_c2, so the forbidden ground (0, x_c2) is unchanged; past x_c2 and low, the line replaces the circle.
// Stones at different heights (window.height = dh, the target top above the stance top; window.stance_front finite):
// the landing is at (l, dh), so O1 is centred at (-R1, dh) (its wall meets the target's top at l_max) and O2 is
// raised by dh (it passes through (l_min, dh), its apex `clearance` above the target's top). O3 becomes the arc of
// sagitta `clearance` from the corner the swing foot must pass, p = (p0, 0), to O2's centre abscissa at the target
// height, q = (x_c2, dh): p0 = 0 (the stance foot; a step up: the arc rises to the target's near corner, so the foot
// cannot stub the higher stone's face) or, stepping down, p0 = stance_front (the stance stone's front edge: the foot
// cannot scuff it before it descends); the safe set is "outside O3, or behind p0, or past x_c2":
//   g3(r) = max( || r - c3 || - rho3,  p0 - l_f,  l_f - x_c2 ).
// "Behind p0" lets the trailing foot start below the arc (it lifts off a lower stone); on flat ground (stance_front
// infinite) every formula above is the flat one, operation for operation. Stepping up, the target's near face is
// reached only under the ramp O3 or through O2 (the pocket of the safe set below O2, right of x_c2, has no other way
// in), so the barriers keep a foot that starts on the walk's side off it. The stance stone's back corner (the
// trailing foot of a step up onto it) has no barrier row: the gaits clear it by design (docs/gait.md), the plant
// detects a stub.
// Each g has relative degree two; the barrier used by the QP is h = gamma_b g + g_dot (eq. 20).
#include <Eigen/Dense>

namespace rcbf::walking {

// The allowed landing interval of one step, swing foot x relative to the stance foot, m.
struct FootstepWindow {
  double l_min = 0.0;
  double l_max = 0.0;
  // m, the target stone's top above the stance stone's top (0 on flat ground; > 0 a step up).
  double height = 0.0;
  // m, where the stance stone's top ends in front of the stance foot (its front edge, the corner a step down must
  // clear); infinite on flat ground, where no corner stands between the feet.
  double stance_front = 1e300;
};

// Shape of the three barrier circles O1, O2, O3.
//   R1: radius offset of O1 (its centre is at (-R1, 0)); larger R1 makes the wall at l_max more vertical.
//   clearance: apex height of O2 and of O3 above the ground, m.
//   angle2: angle between O2's wall and the ground at (l_min, 0), rad, in (0, pi/2).
//   inset: the window used by the barriers is [l_min + inset, l_max - inset] (a controller design margin
//          against sampling; the failure check always uses the true stone edges).
struct FootstepBarrierShape {
  double R1 = 0.5;
  double clearance = 0.02;
  double angle2 = 1.0471975511965976;  // 60 deg
  double inset = 0.005;
  // exit_line: g3 = max(g3_circle, l_f - x_c2) (see the header comment), false: the circle alone.
  bool exit_line = true;
};

// A position barrier g(r) with its gradient and Hessian with respect to r (units m, 1, 1/m).
struct PositionBarrier {
  double g = 0.0;
  Eigen::Vector2d dg = Eigen::Vector2d::Zero();
  Eigen::Matrix2d d2g = Eigen::Matrix2d::Zero();
};

// The window the barriers enforce: the stone's window shrunk by shape.inset on both sides.
// Throws std::invalid_argument if the shrunk window is empty or the shape is invalid.
FootstepWindow barrierWindow(const FootstepWindow& stone, const FootstepBarrierShape& shape);

// Circle O2 of a window (see the header comment): centre c2 (m, relative to the stance foot) and radius rho2 (m).
struct Circle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
};
Circle footstepCircle2(const FootstepWindow& window, const FootstepBarrierShape& shape);

// g1 and its derivatives at swing foot position r (window already inset).
PositionBarrier footstepG1(const FootstepWindow& window, const FootstepBarrierShape& shape, const Eigen::Vector2d& r);

// g2 and its derivatives at swing foot position r (window already inset).
PositionBarrier footstepG2(const FootstepWindow& window, const FootstepBarrierShape& shape, const Eigen::Vector2d& r);

// g3 and its derivatives at swing foot position r (window already inset). Requires x_c2 > 2 clearance.
PositionBarrier footstepG3(const FootstepWindow& window, const FootstepBarrierShape& shape, const Eigen::Vector2d& r);

// Circle O3 of a window.
Circle footstepCircle3(const FootstepWindow& window, const FootstepBarrierShape& shape);
// The window is on a terrain with heights (stance_front finite).
bool hasHeights(const FootstepWindow& window);
// O3's corner p0 (m, relative to the stance foot): the stance stone's front edge for a step down, else 0.
double footstepCorner(const FootstepWindow& window);

// Swing foot kinematics and the pinned stance dynamics at one state, for n joints and m inputs:
// r, r_dot = J dq, J (2 x n), Jdot_dq = J'(q,dq) dq, and ddq = Dinv_B u - Dinv_H (D ddq + H = B u).
struct SwingFootState {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  Eigen::Vector2d r_dot = Eigen::Vector2d::Zero();
  Eigen::MatrixXd J;        // 2 x n
  Eigen::Vector2d Jdot_dq = Eigen::Vector2d::Zero();
  Eigen::MatrixXd Dinv_B;   // n x m
  Eigen::VectorXd Dinv_H;   // n
};

// One relative-degree-one barrier row h = gamma_b g + g_dot (eq. 20), affine in u: h_dot = Lf_h + Lg_h u.
//   g_dot = dg J dq;  Lf_h = gamma_b g_dot + dg (Jdot_dq - J Dinv_H) + r_dot' d2g r_dot;  Lg_h = dg J Dinv_B.
struct BarrierRow {
  double g = 0.0;
  double g_dot = 0.0;
  double h = 0.0;
  double Lf_h = 0.0;
  Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, 8> Lg_h;  // 1 x m, no heap for m <= 8
};

// The eq. (20) row of position barrier `g` along the swing foot state `s`.
void relativeDegreeTwoRow(const PositionBarrier& g, const SwingFootState& s, double gamma_b, BarrierRow& out);

}  // namespace rcbf::walking

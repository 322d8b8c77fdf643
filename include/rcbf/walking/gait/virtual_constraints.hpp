#pragma once
// Virtual constraints y = H0 q - h_d(s(q)) of a gait, their Lie derivatives along the pinned stance dynamics
// D ddq + H = B u (paper eq. 2: y'' = Lf2y + LgLfy u), the zero dynamics surface Z = {y = 0, y' = 0}, and
// hybrid invariance of Z through the impact map (Westervelt et al. 2007, ch. 6).
#include "rcbf/walking/gait/gait.hpp"

namespace rcbf::walking {

using Mat4 = Eigen::Matrix<double, 4, 4>;
using Mat45 = Eigen::Matrix<double, 4, 5>;

// H0 (4 x 5): selects the actuated joints [q31, q32, q41, q42] of q.
Mat45 outputSelection();

// Outputs and their derivatives at one state.
struct OutputTerms {
  PhaseState phase;
  Vec4 hd, dhd, ddhd;  // h_d(s) and its derivatives in s (rad)
  Vec4 y;              // y = H0 q - h_d(s) (rad)
  Vec4 dy;             // y' = Jy dq (rad/s)
  Mat45 Jy;            // dy/dq = H0 - h_d'(s) dtheta/dq / (theta- - theta+)
  Vec4 Lf2y;           // eq. (2): drift of y'' (rad/s^2)
  Mat4 LgLfy;          // eq. (2): decoupling matrix Jy D^-1 B (rad/s^2 per N m)
};

// y, y', Jy and the phase at (q, dq) (no dynamics; Lf2y, LgLfy left untouched).
void outputKinematics(const Gait& gait, const Vec5& q, const Vec5& dq, OutputTerms& out);

// All terms of eq. (2) given D(q), H(q, dq) of the pinned stance (rabbit.hpp pinnedDynamics):
//   Lf2y = -Jy D^-1 H - h_d''(s) s'^2 - h_d'(s) drift / (theta- - theta+),  LgLfy = Jy D^-1 B.
void outputDynamics(const Gait& gait, const Vec5& q, const Vec5& dq, const Mat5& D, const Vec5& H,
                    OutputTerms& out);
// The same from ddq = Dinv_B u - Dinv_H (D^-1 B and D^-1 H already computed by the caller).
void outputDynamicsFromSolved(const Gait& gait, const Vec5& q, const Vec5& dq, const Mat54& Dinv_B,
                              const Vec5& Dinv_H, OutputTerms& out);

// The point of Z at phase angle theta: q = Phi(theta) (y = 0) and the derivatives Phi', Phi'' in theta, so that
// on Z  dq = Phi' theta'  and  ddq = Phi' theta'' + Phi'' theta'^2.
struct SurfacePoint {
  Vec5 q, dq_dtheta, ddq_dtheta2;
};
SurfacePoint surfacePoint(const Gait& gait, double theta);
// The state x = [q; dq] on Z at phase angle theta with phase velocity dtheta: [Phi(theta); Phi'(theta) dtheta].
Vec10 surfaceState(const Gait& gait, double theta, double dtheta);

// Hybrid invariance by construction: given alpha_{M-1}, alpha_M and theta_minus, sets theta_plus = theta(R q-),
// alpha_0 = H0 R q- (position relabelling) and alpha_1 = alpha_0 + (theta- - theta+)/M H0 dq+ / theta+'
// (post-impact velocity direction), with q- = Phi(theta-) and dq+ the impact map of (q-, Phi'(theta-)).
// Then the impact maps Z at the end of a step into Z at the start of the next. Returns the impact of the unit
// pre-impact phase velocity (theta-' = 1): the impact map is linear in the velocity.
// Throws std::invalid_argument if theta(R q-) >= theta_minus (no forward step) or theta+' <= 0.
ImpactResult imposeHybridInvariance(const Rabbit& rabbit, RabbitWorkspace& ws, Gait& gait);

// max |y|, |y'| (rad, rad/s with theta-' = 1) just after the impact of the end point of Z: ~1e-15 for a gait
// built by imposeHybridInvariance.
double hybridInvarianceResidual(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait);

// A transition gait that starts at the actual post-impact state x+ = [q+; dq+] (post-impact correction, as in
// the HZD literature's gait transitions): theta+ := theta(q+), alpha_0 := q+_a, alpha_1 := alpha_0 +
// (range / M) dq+_a / theta'+, so that y(x+) = 0 and y'(x+) = 0; alpha_2..alpha_M and theta- are kept (the
// step still ends on `gait`). Without it the error left by an off-orbit impact (barriers, a gait switch, an
// unknown load) restarts the CLF far from zero at every step. Returns false and leaves `gait` unchanged when
// theta'+ <= 0 or theta(q+) >= theta- (no forward step left).
bool startGaitAt(Gait& gait, const Vec10& x_plus);

}  // namespace rcbf::walking

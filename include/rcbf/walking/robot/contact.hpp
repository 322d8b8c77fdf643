#pragma once
// Contact force constraints at the stance foot (paper eqs. 60-61) as rows affine in the torque, eq. (12):
//   N >= delta_N,  F <= k_f N,  -F <= k_f N   with  lambda = [F; N] = A_l(x) u + b_l(x)  (rabbit.hpp groundReaction).
#include "rcbf/walking/robot/rabbit.hpp"

#include <Eigen/Dense>

namespace rcbf::walking {

using Mat34 = Eigen::Matrix<double, 3, 4>;

// The limits: delta_N = normal_fraction * m g (N) with m the *nominal* mass (the description's, without any
// load; 32 kg for RABBIT), and the friction coefficient k_f. Paper: 0.1 m g and 0.8; the gait optimiser uses
// margins 0.2 and 0.6.
struct ContactLimits {
  double min_normal = 0.0;  // delta_N, N
  double friction = 0.8;    // k_f
  // kg, m_c: the normal row becomes N >= delta_N + m_c a_c(x), a_c = stanceFootPull (below); 0: the paper's row.
  double pull_mass = 0.0;
};

// m/s^2, the upward velocity-product acceleration of the stance foot (leg 1) in a chain rooted at the hip: the
// stance femur and tibia turning at their absolute rates w_f = dq1 + dq31, w_t = w_f + dq41 with no joint
// accelerations, w_f^2 l_f cos(q1 + q31) + w_t^2 l_t cos(q1 + q31 + q41) (extendedFootJdotQdot's z, any hip
// velocity). A pinned foot's constraint cancels it; MuJoCo's soft contact leaves it out of its constraint and lifts
// a stance foot whose normal force is below about (d / (1 - d)) a_c / A0 (docs/mujoco.md "A turning stance leg on
// the soft contact").
double stanceFootPull(const Rabbit& rabbit, const Vec5& q, const Vec5& dq);
// Throws std::invalid_argument unless normal_fraction >= 0 and friction > 0.
ContactLimits contactLimits(const Rabbit& rabbit, double normal_fraction = 0.1, double friction = 0.8);

// Three rows A_c u <= b_c, eq. (12):
//   row 0:  -N <= -delta_N        ->  -A_N u <= b_N - delta_N
//   row 1:   F - k_f N <= 0       ->  (A_F - k_f A_N) u <= k_f b_N - b_F
//   row 2:  -F - k_f N <= 0       ->  (-A_F - k_f A_N) u <= k_f b_N + b_F
// (A_F, A_N rows of A_l; b_F, b_N entries of b_l; lambda = [F; N]).
struct ContactRows {
  Mat34 A;
  Eigen::Vector3d b;
};
// With limits.pull_mass > 0 row 0 is -A_N u <= b_N - delta_N - m_c pull (pull = a_c at the state, m/s^2).
ContactRows contactRows(const GroundReaction& reaction, const ContactLimits& limits, double pull = 0.0);

// Margins of a force lambda = [F; N]: [N - delta_N, k_f N - F, k_f N + F] (N); all >= 0 when the constraints hold.
// Equal to b_c - A_c u of contactRows.
Eigen::Vector3d contactMargins(const Vec2& lambda, const ContactLimits& limits);

}  // namespace rcbf::walking

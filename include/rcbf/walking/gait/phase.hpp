#pragma once
// The phase variable of RABBIT's gait (docs/rabbit.md section 4): theta(q), the absolute angle of the line from the
// stance foot to the hip, measured from the vertical, positive with the hip ahead of the stance foot (so it
// increases during a step), and its normalisation s = (theta - theta+) / (theta- - theta+) in [0, 1].
//   theta(q) = q1 + q31 + beta(q41),  beta(k) = atan2(lt sin k, lf + lt cos k)
// (lf, lt femur and tibia lengths; beta = k/2 when lf = lt). Coordinates as in rabbit.hpp.
#include "rcbf/walking/robot/rabbit.hpp"

namespace rcbf::walking {

using RowVec5 = Eigen::Matrix<double, 1, 5>;

// Leg geometry and the phase range of one gait (rad): theta_plus at the start of a step (just after impact),
// theta_minus at its end; theta_minus > theta_plus.
struct PhaseVariable {
  double femur_length = 0.0;  // m
  double tibia_length = 0.0;  // m
  double theta_plus = 0.0;
  double theta_minus = 0.0;
  double range() const { return theta_minus - theta_plus; }
};

// The phase variable for RABBIT's leg lengths. Throws std::invalid_argument unless theta_minus > theta_plus.
PhaseVariable makePhaseVariable(const Rabbit& rabbit, double theta_plus, double theta_minus);

// beta(k) of the knee angle k and its first two derivatives (rad, -, 1/rad).
struct KneeOffset {
  double beta = 0.0, dbeta = 0.0, ddbeta = 0.0;
};
KneeOffset kneeOffset(double femur_length, double tibia_length, double knee);

// theta(q), d theta/dq (1 x 5), theta' = dtheta/dq dq, and the drift of theta'':
// theta'' = dtheta/dq ddq + drift,  drift = beta''(q41) dq41^2.
struct PhaseState {
  double theta = 0.0;
  RowVec5 dtheta_dq = RowVec5::Zero();
  double dtheta = 0.0;
  double drift = 0.0;
  double s = 0.0;   // normalised phase
  double ds = 0.0;  // s' (1/s)
};
PhaseState phaseState(const PhaseVariable& phase, const Vec5& q, const Vec5& dq);

// theta(q) alone (rad).
double phaseAngle(const PhaseVariable& phase, const Vec5& q);

}  // namespace rcbf::walking

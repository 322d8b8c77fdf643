#include "rcbf/walking/gait/phase.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

PhaseVariable makePhaseVariable(const Rabbit& rabbit, double theta_plus, double theta_minus) {
  if (!(theta_minus > theta_plus) || !std::isfinite(theta_plus) || !std::isfinite(theta_minus))
    throw std::invalid_argument("phase: expected theta_minus > theta_plus (a strictly increasing phase), got "
                                "theta_plus = " + std::to_string(theta_plus) +
                                ", theta_minus = " + std::to_string(theta_minus));
  PhaseVariable p;
  p.femur_length = rabbit.description().femur.length;
  p.tibia_length = rabbit.description().tibia.length;
  p.theta_plus = theta_plus;
  p.theta_minus = theta_minus;
  return p;
}

KneeOffset kneeOffset(double lf, double lt, double k) {
  // beta = atan2(n, d), n = lt sin k, d = lf + lt cos k;  beta' = (n' d - n d') / (n^2 + d^2).
  const double n = lt * std::sin(k), d = lf + lt * std::cos(k);
  const double r2 = n * n + d * d;  // = lf^2 + lt^2 + 2 lf lt cos k, the squared leg length
  KneeOffset o;
  o.beta = std::atan2(n, d);
  const double num = lt * std::cos(k) * d + lt * std::sin(k) * n;  // = lt (lt + lf cos k)
  o.dbeta = num / r2;
  // d/dk of lt (lt + lf cos k) / r2 with r2' = -2 lf lt sin k.
  const double dnum = -lt * lf * std::sin(k);
  const double dr2 = -2.0 * lf * lt * std::sin(k);
  o.ddbeta = (dnum * r2 - num * dr2) / (r2 * r2);
  return o;
}

double phaseAngle(const PhaseVariable& phase, const Vec5& q) {
  return q(kQ1) + q(kQ31) + kneeOffset(phase.femur_length, phase.tibia_length, q(kQ41)).beta;
}

PhaseState phaseState(const PhaseVariable& phase, const Vec5& q, const Vec5& dq) {
  const KneeOffset k = kneeOffset(phase.femur_length, phase.tibia_length, q(kQ41));
  PhaseState p;
  p.theta = q(kQ1) + q(kQ31) + k.beta;
  p.dtheta_dq.setZero();
  p.dtheta_dq(kQ1) = 1.0;
  p.dtheta_dq(kQ31) = 1.0;
  p.dtheta_dq(kQ41) = k.dbeta;
  p.dtheta = p.dtheta_dq * dq;
  p.drift = k.ddbeta * dq(kQ41) * dq(kQ41);
  p.s = (p.theta - phase.theta_plus) / phase.range();
  p.ds = p.dtheta / phase.range();
  return p;
}

}  // namespace rcbf::walking

#include "rcbf/walking/gait/virtual_constraints.hpp"

#include "rcbf/walking/gait/bezier.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace rcbf::walking {
namespace {

void desired(const Gait& gait, double s, Vec4& hd, Vec4& dhd, Vec4& ddhd) { bezier(gait.alpha, s, hd, dhd, ddhd); }

}  // namespace

Mat45 outputSelection() {
  Mat45 H0 = Mat45::Zero();
  H0.leftCols<4>().setIdentity();
  return H0;
}

void outputKinematics(const Gait& gait, const Vec5& q, const Vec5& dq, OutputTerms& out) {
  out.phase = phaseState(gait.phase, q, dq);
  desired(gait, out.phase.s, out.hd, out.dhd, out.ddhd);
  out.Jy = outputSelection() - (out.dhd / gait.phase.range()) * out.phase.dtheta_dq;
  out.y = q.head<4>() - out.hd;
  out.dy = out.Jy * dq;
}

void outputDynamics(const Gait& gait, const Vec5& q, const Vec5& dq, const Mat5& D, const Vec5& H,
                    OutputTerms& out) {
  const Eigen::LDLT<Mat5> ldlt(D);
  outputDynamicsFromSolved(gait, q, dq, ldlt.solve(inputMatrix()), ldlt.solve(H), out);
}

void outputDynamicsFromSolved(const Gait& gait, const Vec5& q, const Vec5& dq, const Mat54& Dinv_B,
                              const Vec5& Dinv_H, OutputTerms& out) {
  outputKinematics(gait, q, dq, out);
  const double ds = out.phase.ds;
  out.Lf2y = -out.Jy * Dinv_H - out.ddhd * (ds * ds) - out.dhd * (out.phase.drift / gait.phase.range());
  out.LgLfy = out.Jy * Dinv_B;
}

SurfacePoint surfacePoint(const Gait& gait, double theta) {
  const double range = gait.phase.range();
  Vec4 hd, dhd, ddhd;
  desired(gait, (theta - gait.phase.theta_plus) / range, hd, dhd, ddhd);
  const KneeOffset k = kneeOffset(gait.phase.femur_length, gait.phase.tibia_length, hd(kQ41));
  SurfacePoint p;
  p.q.head<4>() = hd;
  p.dq_dtheta.head<4>() = dhd / range;
  p.ddq_dtheta2.head<4>() = ddhd / (range * range);
  // theta = q1 + q31 + beta(q41) solved for q1, differentiated twice in theta.
  p.q(kQ1) = theta - hd(kQ31) - k.beta;
  const double dq41 = p.dq_dtheta(kQ41);
  p.dq_dtheta(kQ1) = 1.0 - p.dq_dtheta(kQ31) - k.dbeta * dq41;
  p.ddq_dtheta2(kQ1) = -p.ddq_dtheta2(kQ31) - k.ddbeta * dq41 * dq41 - k.dbeta * p.ddq_dtheta2(kQ41);
  return p;
}

Vec10 surfaceState(const Gait& gait, double theta, double dtheta) {
  const SurfacePoint p = surfacePoint(gait, theta);
  Vec10 x;
  x << p.q, p.dq_dtheta * dtheta;
  return x;
}

ImpactResult imposeHybridInvariance(const Rabbit& rabbit, RabbitWorkspace& ws, Gait& gait) {
  const int M = gait.degree();
  if (M < kMinGaitDegree)
    throw std::invalid_argument("gait: degree must be >= " + std::to_string(kMinGaitDegree) + ", got " +
                                std::to_string(M));
  const double theta_minus = gait.phase.theta_minus;
  // q- = Phi(theta-) depends only on alpha_M and theta-.
  const KneeOffset k = kneeOffset(gait.phase.femur_length, gait.phase.tibia_length, gait.alpha(kQ41, M));
  Vec5 q_minus;
  q_minus.head<4>() = gait.alpha.col(M);
  q_minus(kQ1) = theta_minus - q_minus(kQ31) - k.beta;
  const Vec5 q_plus = relabel(q_minus);
  const double theta_plus = phaseAngle(gait.phase, q_plus);
  if (!(theta_plus < theta_minus))
    throw std::invalid_argument("gait: the pre-impact configuration gives theta+ = " + std::to_string(theta_plus) +
                                " >= theta- = " + std::to_string(theta_minus) + " (no forward step)");
  gait.phase.theta_plus = theta_plus;
  const SurfacePoint end = surfacePoint(gait, theta_minus);
  Vec10 x_minus;
  x_minus << end.q, end.dq_dtheta;
  ImpactResult impact = impactMap(rabbit, ws, x_minus);
  const Vec5 dq_plus = impact.x_plus.tail<5>();
  const double dtheta_plus = phaseState(gait.phase, q_plus, dq_plus).dtheta;
  if (!(dtheta_plus > 0.0))
    throw std::invalid_argument("gait: the impact reverses the phase velocity (theta+' / theta-' = " +
                                std::to_string(dtheta_plus) + ", expected > 0)");
  gait.alpha.col(0) = q_plus.head<4>();
  gait.alpha.col(1) = gait.alpha.col(0) + (gait.phase.range() / M) * dq_plus.head<4>() / dtheta_plus;
  return impact;
}

double hybridInvarianceResidual(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait) {
  const SurfacePoint end = surfacePoint(gait, gait.phase.theta_minus);
  Vec10 x_minus;
  x_minus << end.q, end.dq_dtheta;
  const ImpactResult impact = impactMap(rabbit, ws, x_minus);
  OutputTerms out;
  outputKinematics(gait, impact.x_plus.head<5>(), impact.x_plus.tail<5>(), out);
  // y' scales with theta+'; normalise so that the residual is a direction error.
  const double dtheta_plus = std::max(std::abs(out.phase.dtheta), 1e-12);
  return std::max({out.y.cwiseAbs().maxCoeff(), out.dy.cwiseAbs().maxCoeff() / dtheta_plus,
                   std::abs(out.phase.s)});
}

bool startGaitAt(Gait& gait, const Vec10& x_plus) {
  const Vec5 q = x_plus.head<5>(), dq = x_plus.tail<5>();
  const PhaseState ph = phaseState(gait.phase, q, dq);
  if (!(ph.dtheta > 0.0) || !(ph.theta < gait.phase.theta_minus)) return false;
  const int M = gait.degree();
  gait.phase.theta_plus = ph.theta;
  gait.alpha.col(0) = q.head<4>();
  gait.alpha.col(1) = gait.alpha.col(0) + (gait.phase.range() / M) * dq.head<4>() / ph.dtheta;
  return true;
}

}  // namespace rcbf::walking

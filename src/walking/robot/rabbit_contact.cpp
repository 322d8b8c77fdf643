// RABBIT's guard, impact map with leg relabelling, and stance-foot ground reaction (docs/rabbit.md section 3).
#include "rabbit_internal.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <cmath>
#include <sstream>

namespace rcbf::walking {
namespace {

// The plastic impulse that brings a foot moving at v (= E dqe) to rest, for the impact map and the pinned
// projection: [De, -E'; E, 0] [dqe+; F] = [De dqe; 0]  =>  F = -(E De^-1 E')^-1 v,  dqe+ - dqe = De^-1 E' F.
struct PlasticImpulse {
  Vec2 impulse;
  Vec7 velocity_change;
};
PlasticImpulse plasticImpulse(const Mat7& De, const Mat27& E, const Vec2& v) {
  const Eigen::LLT<Mat7> llt(De);
  const Eigen::Matrix<double, 7, 2> DinvEt = llt.solve(E.transpose());
  const Eigen::Matrix2d Lambda_inv = E * DinvEt;
  PlasticImpulse p;
  p.impulse = -Lambda_inv.ldlt().solve(v);
  p.velocity_change = DinvEt * p.impulse;
  return p;
}

}  // namespace

double swingFootHeight(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q) {
  return model::pointPosition(rabbit.pinned(), ws.pinned, detail::toPinned(q), detail::kSwingFoot).y();
}

bool guardArmed(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const GuardSettings& settings) {
  const SwingFoot s = swingFoot(rabbit, ws, x);
  return s.v.y() < 0.0 && s.p.x() >= settings.min_step;
}

Mat5 relabelMatrix() {
  Mat5 R = Mat5::Zero();
  R(kQ31, kQ32) = R(kQ32, kQ31) = R(kQ41, kQ42) = R(kQ42, kQ41) = R(kQ1, kQ1) = 1.0;
  return R;
}

Vec5 relabel(const Vec5& q) {
  Vec5 r;
  r << q[kQ32], q[kQ31], q[kQ42], q[kQ41], q[kQ1];
  return r;
}

ImpactResult impactMap(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x_minus,
                       const ImpactSettings& settings) {
  const Vec5 q = x_minus.head<5>();
  const Vec7 qe = extendedCoordinates(rabbit, ws, q);
  const Vec7 dqe = extendedVelocity(rabbit, ws, q, x_minus.tail<5>());
  extendedDynamics(rabbit, ws, qe, dqe);
  const Mat27 E = extendedFootJacobian(rabbit, ws, qe, true);
  ImpactResult r;
  const PlasticImpulse p = plasticImpulse(ws.De, E, E * dqe);
  r.impulse = p.impulse;
  r.dqe_plus = dqe + p.velocity_change;
  r.step_length = extendedFootPosition(rabbit, ws, qe, true).x() - extendedFootPosition(rabbit, ws, qe, false).x();
  r.liftoff_velocity = (extendedFootJacobian(rabbit, ws, qe, false) * r.dqe_plus).y();
  const double F = r.impulse[0], N = r.impulse[1];
  r.friction_ok = N >= 0.0 && std::abs(F) <= settings.friction * N;
  r.liftoff_ok = r.liftoff_velocity >= 0.0;
  r.valid = r.friction_ok && r.liftoff_ok;
  if (!r.valid) {  // the message is built only for a failure (keeps the valid path allocation-free)
    std::ostringstream why;
    if (!r.friction_ok) {
      if (N < 0.0)
        why << "impulse pulls the new stance foot (N = " << N << " N s < 0)";
      else
        why << "impulse outside the friction cone (|F|/N = " << std::abs(F) / N << " > mu = " << settings.friction
            << ")";
    }
    if (!r.liftoff_ok)
      why << (r.friction_ok ? "" : "; ") << "old stance foot does not lift off (vertical velocity "
          << r.liftoff_velocity << " m/s < 0)";
    r.reason = why.str();
  }
  r.x_plus.head<5>() = relabel(q);
  r.x_plus.tail<5>() = relabel(r.dqe_plus.head<5>());
  return r;
}

Vec10 pinnedProjection(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Vec2& stance_foot_velocity) {
  if (stance_foot_velocity.isZero(0.0)) return x;
  const Vec7 qe = extendedCoordinates(rabbit, ws, x.head<5>());
  extendedDynamics(rabbit, ws, qe, Vec7::Zero());  // De depends on qe only
  const PlasticImpulse p = plasticImpulse(ws.De, extendedFootJacobian(rabbit, ws, qe, false), stance_foot_velocity);
  Vec10 r = x;
  r.tail<5>() += p.velocity_change.head<5>();
  return r;
}

GroundReaction groundReaction(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x) {
  pinnedDynamics(rabbit, ws, x.head<5>(), x.tail<5>());
  const Cholesky5& llt = pinnedFactor(ws);
  return groundReaction(rabbit, ws, x, llt.solve(inputMatrix()), llt.solve(ws.H));
}

GroundReaction groundReaction(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Mat54& Dinv_B,
                              const Vec5& Dinv_H) {
  // Newton for the whole robot: lambda + m g = m a_com,  a_com = J_c ddq + J_c' dq,  ddq = Dinv_B u - Dinv_H.
  static const Mat5 T = detail::pinnedMap();
  const Vec5 th = detail::toPinned(x.head<5>()), dth = detail::toPinned(x.tail<5>());
  const model::Planar& p = rabbit.pinned();
  const Eigen::Matrix<double, 2, 5> Jc = model::comJacobian(p, ws.pinned, th).leftCols<5>() * T;
  const Vec2 jd = model::comJdotQdot(p, ws.pinned, th, dth);
  const double m = p.totalMass();
  GroundReaction g;
  g.A.noalias() = m * Jc * Dinv_B;
  g.b.noalias() = m * (jd - Jc * Dinv_H - p.gravity());
  return g;
}

Vec2 groundReactionForce(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Vec4& u) {
  // Newton for the whole robot at the acceleration u gives (the plant's flow has just factored D at this state).
  static const Mat5 T = detail::pinnedMap();
  const Vec5 ddq = acceleration(rabbit, ws, x, u);
  const Vec5 th = detail::toPinned(x.head<5>()), dth = detail::toPinned(x.tail<5>());
  const model::Planar& p = rabbit.pinned();
  const Eigen::Matrix<double, 2, 5> Jc = model::comJacobian(p, ws.pinned, th).leftCols<5>() * T;
  return p.totalMass() * (Jc * ddq + model::comJdotQdot(p, ws.pinned, th, dth) - p.gravity());
}

}  // namespace rcbf::walking

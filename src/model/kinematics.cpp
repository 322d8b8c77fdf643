// Planar forward kinematics, point Jacobians, energies and momenta (see planar.hpp for frames and signs).
#include "rcbf/model/planar.hpp"

#include "planar_math.hpp"

namespace rcbf::model {

void forwardKinematics(const Planar& model, Workspace& ws, const ConstVecRef& q) {
  if (ws.fk_revision == model.revision() && ws.fk_q.size() == q.size() && ws.fk_q == q) return;
  const int n = model.linkCount();
  for (int i = 0; i < n; ++i) {
    const Link& L = model.links()[i];
    const double qi = q[model.angleIndex(i)];
    if (i == 0) {
      ws.phi[0] = qi;
      ws.origin[0] = model.base() == Base::Floating ? Vec2(q[0], q[1]) : model.rootPosition();
    } else {
      ws.phi[i] = ws.phi[L.parent] + qi;
      ws.origin[i] = ws.origin[L.parent] + detail::rotate(ws.cs[L.parent], L.joint);
    }
    ws.cs[i] = Vec2(std::cos(ws.phi[i]), std::sin(ws.phi[i]));
    ws.com[i] = ws.origin[i] + detail::rotate(ws.cs[i], L.com);
  }
  ws.fk_revision = model.revision();
  ws.fk_q = q;
}

void forwardKinematics(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model, ws, q);
  const int n = model.linkCount();
  std::array<Vec2, kMaxLinks> origin_vel;
  for (int i = 0; i < n; ++i) {
    const Link& L = model.links()[i];
    const double vi = v[model.angleIndex(i)];
    if (i == 0) {
      ws.omega[0] = vi;
      origin_vel[0] = model.base() == Base::Floating ? Vec2(v[0], v[1]) : Vec2::Zero();
    } else {
      const int p = L.parent;
      ws.omega[i] = ws.omega[p] + vi;
      origin_vel[i] = origin_vel[p] + ws.omega[p] * detail::perp(ws.origin[i] - ws.origin[p]);
    }
    ws.com_vel[i] = origin_vel[i] + ws.omega[i] * detail::perp(ws.com[i] - ws.origin[i]);
  }
}

Vec2 pointPosition(const Planar& model, Workspace& ws, const ConstVecRef& q, int point) {
  forwardKinematics(model, ws, q);
  const Point& P = model.point(point);
  return ws.origin[P.link] + detail::rotate(ws.cs[P.link], P.offset);
}

const Jacobian& pointJacobian(const Planar& model, Workspace& ws, const ConstVecRef& q, int point) {
  const Vec2 p = pointPosition(model, ws, q, point);
  ws.J.setZero(2, model.nv());
  if (model.base() == Base::Floating) ws.J.leftCols<2>().setIdentity();
  // Every joint on the chain from the point's link to the root rotates the point about its frame origin.
  for (int i = model.point(point).link; i >= 0; i = model.links()[i].parent)
    ws.J.col(model.angleIndex(i)) = detail::perp(p - ws.origin[i]);
  return ws.J;
}

Vec2 pointVelocity(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v, int point) {
  return pointJacobian(model, ws, q, point) * v;
}

Vec2 pointJdotQdot(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v, int point) {
  forwardKinematics(model, ws, q, v);
  const Point& P = model.point(point);
  const Vec2 p = ws.origin[P.link] + detail::rotate(ws.cs[P.link], P.offset);
  // With a = 0 only centripetal terms remain: each link on the chain contributes -omega^2 times the segment from
  // its frame origin to the next origin on the chain (or to the point).
  Vec2 acc = Vec2::Zero();
  Vec2 tip = p;
  for (int i = P.link; i >= 0; i = model.links()[i].parent) {
    acc -= ws.omega[i] * ws.omega[i] * (tip - ws.origin[i]);
    tip = ws.origin[i];
  }
  return acc;
}

double kineticEnergy(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model, ws, q, v);
  double T = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) {
    const Link& L = model.links()[i];
    T += L.mass * ws.com_vel[i].squaredNorm() + L.inertia * ws.omega[i] * ws.omega[i];
    const double vj = v[model.angleIndex(i)];
    T += L.armature * vj * vj;
  }
  return 0.5 * T;
}

double potentialEnergy(const Planar& model, Workspace& ws, const ConstVecRef& q) {
  forwardKinematics(model, ws, q);
  double V = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) V -= model.links()[i].mass * model.gravity().dot(ws.com[i]);
  return V;
}

Vec2 centerOfMass(const Planar& model, Workspace& ws, const ConstVecRef& q) {
  forwardKinematics(model, ws, q);
  Vec2 c = Vec2::Zero();
  for (int i = 0; i < model.linkCount(); ++i) c += model.links()[i].mass * ws.com[i];
  return c / model.totalMass();
}

const Jacobian& comJacobian(const Planar& model, Workspace& ws, const ConstVecRef& q) {
  forwardKinematics(model, ws, q);
  ws.J.setZero(2, model.nv());
  if (model.base() == Base::Floating) ws.J.leftCols<2>().setIdentity();
  const double M = model.totalMass();
  for (int i = 0; i < model.linkCount(); ++i) {
    const double w = model.links()[i].mass / M;
    for (int j = i; j >= 0; j = model.links()[j].parent)
      ws.J.col(model.angleIndex(j)) += w * detail::perp(ws.com[i] - ws.origin[j]);
  }
  return ws.J;
}

Vec2 comJdotQdot(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model, ws, q, v);
  // Each link COM as in pointJdotQdot, weighted by its mass.
  Vec2 acc = Vec2::Zero();
  for (int i = 0; i < model.linkCount(); ++i) {
    Vec2 a = Vec2::Zero();
    Vec2 tip = ws.com[i];
    for (int j = i; j >= 0; j = model.links()[j].parent) {
      a -= ws.omega[j] * ws.omega[j] * (tip - ws.origin[j]);
      tip = ws.origin[j];
    }
    acc += model.links()[i].mass * a;
  }
  return acc / model.totalMass();
}

Vec2 linearMomentum(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model, ws, q, v);
  Vec2 p = Vec2::Zero();
  for (int i = 0; i < model.linkCount(); ++i) p += model.links()[i].mass * ws.com_vel[i];
  return p;
}

double angularMomentum(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v,
                       const Vec2& about) {
  forwardKinematics(model, ws, q, v);
  double k = 0.0;
  for (int i = 0; i < model.linkCount(); ++i) {
    const Link& L = model.links()[i];
    k += detail::cross(ws.com[i] - about, L.mass * ws.com_vel[i]) + L.inertia * ws.omega[i];
  }
  return k;
}

}  // namespace rcbf::model

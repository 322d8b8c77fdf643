// Planar mass matrix (composite rigid bodies) and inverse dynamics (recursive Newton-Euler).
#include "rcbf/model/planar.hpp"

#include "planar_math.hpp"

namespace rcbf::model {

namespace {

// tau = M(q) a + h(q, v) into ws.tau; a == nullptr means a = 0. Needs forwardKinematics(q, v) in ws.
void newtonEuler(const Planar& model, Workspace& ws, const double* a) {
  const int n = model.linkCount();
  const bool floating = model.base() == Base::Floating;
  std::array<Vec2, kMaxLinks> origin_acc;
  // Forward pass: angular and linear accelerations.
  for (int i = 0; i < n; ++i) {
    const Link& L = model.links()[i];
    const double ai = a ? a[model.angleIndex(i)] : 0.0;
    if (i == 0) {
      ws.alpha[0] = ai;
      origin_acc[0] = (floating && a) ? Vec2(a[0], a[1]) : Vec2::Zero();
    } else {
      const int p = L.parent;
      const Vec2 r = ws.origin[i] - ws.origin[p];
      ws.alpha[i] = ws.alpha[p] + ai;
      origin_acc[i] = origin_acc[p] + ws.alpha[p] * detail::perp(r) - ws.omega[p] * ws.omega[p] * r;
    }
    const Vec2 c = ws.com[i] - ws.origin[i];
    ws.com_acc[i] = origin_acc[i] + ws.alpha[i] * detail::perp(c) - ws.omega[i] * ws.omega[i] * c;
  }
  // Backward pass: force and moment (about the joint) each link needs from its parent, gravity included.
  for (int i = n - 1; i >= 0; --i) {
    const Link& L = model.links()[i];
    const Vec2 f = L.mass * (ws.com_acc[i] - model.gravity());
    ws.force[i] = f;
    ws.moment[i] = L.inertia * ws.alpha[i] + detail::cross(ws.com[i] - ws.origin[i], f);
  }
  for (int i = n - 1; i >= 0; --i) {
    const Link& L = model.links()[i];
    const double ai = a ? a[model.angleIndex(i)] : 0.0;
    ws.tau[model.angleIndex(i)] = ws.moment[i] + L.armature * ai;
    if (i > 0) {
      const int p = L.parent;
      ws.force[p] += ws.force[i];
      ws.moment[p] += ws.moment[i] + detail::cross(ws.origin[i] - ws.origin[p], ws.force[i]);
    }
  }
  if (floating) ws.tau.head<2>() = ws.force[0];
}

}  // namespace

const MatrixX& massMatrix(const Planar& model, Workspace& ws, const ConstVecRef& q) {
  forwardKinematics(model, ws, q);
  const int n = model.linkCount();
  const int nv = model.nv();
  // Composite bodies of each subtree j: mass, first moment about the joint sum m (c - p_j), and rotational inertia
  // about the joint sum (I + m |c - p_j|^2).
  std::array<double, kMaxLinks> mass, inertia;
  std::array<Vec2, kMaxLinks> moment;
  for (int i = 0; i < n; ++i) {
    const Link& L = model.links()[i];
    const Vec2 c = ws.com[i] - ws.origin[i];
    mass[i] = L.mass;
    moment[i] = L.mass * c;
    inertia[i] = L.inertia + L.mass * c.squaredNorm();
  }
  for (int i = n - 1; i > 0; --i) {
    const int p = model.links()[i].parent;
    const Vec2 d = ws.origin[i] - ws.origin[p];
    mass[p] += mass[i];
    inertia[p] += inertia[i] + 2.0 * d.dot(moment[i]) + mass[i] * d.squaredNorm();
    moment[p] += moment[i] + mass[i] * d;
  }
  ws.M.setZero(nv, nv);
  const bool floating = model.base() == Base::Floating;
  if (floating) ws.M(0, 0) = ws.M(1, 1) = mass[0];
  for (int j = 0; j < n; ++j) {
    const int cj = model.angleIndex(j);
    ws.M(cj, cj) = inertia[j] + model.links()[j].armature;
    for (int k = model.links()[j].parent; k >= 0; k = model.links()[k].parent) {
      const int ck = model.angleIndex(k);
      ws.M(ck, cj) = ws.M(cj, ck) = inertia[j] + (ws.origin[j] - ws.origin[k]).dot(moment[j]);
    }
    if (floating) {
      ws.M(0, cj) = ws.M(cj, 0) = moment[j].y();
      ws.M(1, cj) = ws.M(cj, 1) = -moment[j].x();
    }
  }
  return ws.M;
}

const VectorX& biasForces(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v) {
  forwardKinematics(model, ws, q, v);
  ws.tau.resize(model.nv());
  newtonEuler(model, ws, nullptr);
  ws.h = ws.tau;
  return ws.h;
}

const VectorX& rnea(const Planar& model, Workspace& ws, const ConstVecRef& q, const ConstVecRef& v,
                    const ConstVecRef& a) {
  forwardKinematics(model, ws, q, v);
  ws.tau.resize(model.nv());
  newtonEuler(model, ws, a.data());
  return ws.tau;
}

}  // namespace rcbf::model

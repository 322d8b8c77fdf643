// RABBIT: the model (two planar trees), stance and extended dynamics, kinematics and energy.
#include "rcbf/walking/robot/rabbit.hpp"

#include "rabbit_internal.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

namespace {

using model::Vec2;

// The fixed-base tree rooted at the stance foot; coordinates theta = detail::toPinned(q).
model::Planar makePinned(const walking::Description& d, const walking::Options& o) {
  const walking::LinkParams torso = walking::loadedTorso(d, o);
  const double a = o.rotor_inertia ? d.actuators.reflectedInertia() : 0.0;
  const double lf = d.femur.length, lt = d.tibia.length;
  model::Planar p(model::Base::Fixed, Vec2(0.0, -d.gravity));
  // The stance leg runs foot -> knee -> hip, so its links point up from their proximal (lower) joint.
  // Per-link errors (walking::LinkErrors order torso, femur_1, femur_2, tibia_1, tibia_2; leg 1 = stance).
  const auto& e = o.link_errors.links;
  const walking::LinkParams st = perturbed(d.tibia, e[3]), sf = perturbed(d.femur, e[1]);
  const walking::LinkParams wf = perturbed(d.femur, e[2]), wt = perturbed(d.tibia, e[4]);
  p.addLink({"stance_tibia", -1, Vec2::Zero(), st.mass, Vec2(0.0, lt - st.com), st.inertia, 0.0});
  p.addLink({"stance_femur", 0, Vec2(0.0, lt), sf.mass, Vec2(0.0, lf - sf.com), sf.inertia, a});
  p.addLink({"torso", 1, Vec2(0.0, lf), torso.mass, Vec2(0.0, torso.com), torso.inertia, a});
  p.addLink({"swing_femur", 2, Vec2::Zero(), wf.mass, Vec2(0.0, -wf.com), wf.inertia, a});
  p.addLink({"swing_tibia", 3, Vec2(0.0, -lf), wt.mass, Vec2(0.0, -wt.com), wt.inertia, a});
  p.addPoint("stance_foot", 0, Vec2::Zero());
  p.addPoint("stance_knee", 0, Vec2(0.0, lt));
  p.addPoint("hip", 2, Vec2::Zero());
  p.addPoint("torso_top", 2, Vec2(0.0, d.torso.length));
  p.addPoint("swing_knee", 4, Vec2::Zero());
  p.addPoint("swing_foot", 4, Vec2(0.0, -lt));
  return p;
}

}  // namespace

namespace detail {
Mat5 pinnedMap() {
  Mat5 T = Mat5::Zero();
  T(0, kQ1) = T(0, kQ31) = T(0, kQ41) = 1.0;
  T(1, kQ41) = -1.0;
  T(2, kQ31) = -1.0;
  T(3, kQ32) = 1.0;
  T(4, kQ42) = 1.0;
  return T;
}
}  // namespace detail

Rabbit::Rabbit(const walking::Description& description, const walking::Options& options)
    : description_(description),
      options_(options),
      floating_(walking::makeBiped(description, options)),
      pinned_(makePinned(description, options)) {
  if (floating_.pointIndex(walking::biped::kFoot1) != detail::kFloatingFoot1 ||
      floating_.pointIndex(walking::biped::kFoot2) != detail::kFloatingFoot2)
    throw std::logic_error("Rabbit: walking::makeBiped's point order changed");
}

Rabbit Rabbit::load(const std::string& path, const walking::Options& options) {
  return Rabbit(walking::loadModel(path), options);
}

RabbitWorkspace::RabbitWorkspace(const Rabbit& rabbit)
    : floating(rabbit.floating()), pinned(rabbit.pinned()), D(Mat5::Zero()), H(Vec5::Zero()),
      De(Mat7::Zero()), He(Vec7::Zero()), pinned_q(Vec5::Zero()), pinned_dq(Vec5::Zero()) {}

Mat54 inputMatrix() {
  Mat54 B = Mat54::Zero();
  B.topRows<4>().setIdentity();
  return B;
}

Mat74 extendedInputMatrix() {
  Mat74 B = Mat74::Zero();
  B.topRows<4>().setIdentity();
  return B;
}

void pinnedDynamics(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, const Vec5& dq) {
  if (ws.pinned_revision == rabbit.pinned().revision() && ws.pinned_q == q && ws.pinned_dq == dq) return;
  ws.pinned_revision = rabbit.pinned().revision();
  ws.pinned_q = q;
  ws.pinned_dq = dq;
  ws.llt_ready = false;
  // D = T' M T and H = T' h of the pinned tree (T constant, so no T' term).
  const Vec5 th = detail::toPinned(q), dth = detail::toPinned(dq);
  const model::MatrixX& M = model::massMatrix(rabbit.pinned(), ws.pinned, th);
  const model::VectorX& h = model::biasForces(rabbit.pinned(), ws.pinned, th, dth);
  static const Mat5 T = detail::pinnedMap();
  ws.D.noalias() = T.transpose() * M.topLeftCorner<5, 5>() * T;
  ws.H.noalias() = T.transpose() * h.head<5>();
}

void Cholesky5::compute(const Mat5& A) {
  for (int j = 0; j < 5; ++j) {
    double d = A(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    const double s = std::sqrt(d);
    L(j, j) = s;
    inv_diag[j] = 1.0 / s;
    for (int i = j + 1; i < 5; ++i) {
      double v = A(i, j);
      for (int k = 0; k < j; ++k) v -= L(i, k) * L(j, k);
      L(i, j) = v * inv_diag[j];
    }
  }
}

Vec5 Cholesky5::solve(const Vec5& b) const {
  Vec5 y = b;
  for (int i = 0; i < 5; ++i) {  // L y = b
    double v = y[i];
    for (int k = 0; k < i; ++k) v -= L(i, k) * y[k];
    y[i] = v * inv_diag[i];
  }
  for (int i = 4; i >= 0; --i) {  // L' x = y
    double v = y[i];
    for (int k = i + 1; k < 5; ++k) v -= L(k, i) * y[k];
    y[i] = v * inv_diag[i];
  }
  return y;
}

Mat54 Cholesky5::solve(const Mat54& B) const {
  Mat54 X;
  for (int c = 0; c < 4; ++c) X.col(c) = solve(Vec5(B.col(c)));
  return X;
}

const Cholesky5& pinnedFactor(RabbitWorkspace& ws) {
  if (!ws.llt_ready) {
    ws.llt.compute(ws.D);
    ws.llt_ready = true;
  }
  return ws.llt;
}

Vec5 acceleration(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, const Vec4& u) {
  pinnedDynamics(rabbit, ws, x.head<5>(), x.tail<5>());
  Vec5 rhs = -ws.H;
  rhs.head<4>() += u;
  return pinnedFactor(ws).solve(rhs);
}

void stanceVectorFields(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x, Vec10& f, Mat10x4& g) {
  pinnedDynamics(rabbit, ws, x.head<5>(), x.tail<5>());
  const Cholesky5& llt = pinnedFactor(ws);
  f.head<5>() = x.tail<5>();
  f.tail<5>() = -llt.solve(ws.H);
  g.topRows<5>().setZero();
  g.bottomRows<5>() = llt.solve(inputMatrix());
}

Vec7 toFloatingOrder(const Vec7& qe) {
  Vec7 p;
  for (int i = 0; i < kNqe; ++i) p[detail::kFloatingIndex[i]] = qe[i];
  return p;
}

Vec7 fromFloatingOrder(const Vec7& q_planar) {
  Vec7 qe;
  for (int i = 0; i < kNqe; ++i) qe[i] = q_planar[detail::kFloatingIndex[i]];
  return qe;
}

void extendedDynamics(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, const Vec7& dqe) {
  const model::MatrixX& M = model::massMatrix(rabbit.floating(), ws.floating, toFloatingOrder(qe));
  const model::VectorX& h = model::biasForces(rabbit.floating(), ws.floating, toFloatingOrder(qe),
                                              toFloatingOrder(dqe));
  for (int i = 0; i < kNqe; ++i) {
    ws.He[i] = h[detail::kFloatingIndex[i]];
    for (int j = 0; j < kNqe; ++j) ws.De(i, j) = M(detail::kFloatingIndex[i], detail::kFloatingIndex[j]);
  }
}

Vec7 extendedCoordinates(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, const Vec2& stance_foot) {
  Vec7 qe;
  qe.head<5>() = q;
  qe.tail<2>() = stance_foot + model::pointPosition(rabbit.pinned(), ws.pinned, detail::toPinned(q), detail::kHip);
  return qe;
}

Vec7 extendedVelocity(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, const Vec5& dq) {
  Vec7 dqe;
  dqe.head<5>() = dq;
  dqe.tail<2>() = model::pointVelocity(rabbit.pinned(), ws.pinned, detail::toPinned(q), detail::toPinned(dq),
                                       detail::kHip);
  return dqe;
}

namespace {
int footPoint(bool swing) { return swing ? detail::kFloatingFoot2 : detail::kFloatingFoot1; }
}  // namespace

Vec2 extendedFootPosition(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, bool swing) {
  return model::pointPosition(rabbit.floating(), ws.floating, toFloatingOrder(qe), footPoint(swing));
}

Mat27 extendedFootJacobian(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, bool swing) {
  const model::Jacobian& J =
      model::pointJacobian(rabbit.floating(), ws.floating, toFloatingOrder(qe), footPoint(swing));
  Mat27 E;
  for (int i = 0; i < kNqe; ++i) E.col(i) = J.col(detail::kFloatingIndex[i]);
  return E;
}

Vec2 extendedFootJdotQdot(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec7& qe, const Vec7& dqe, bool swing) {
  return model::pointJdotQdot(rabbit.floating(), ws.floating, toFloatingOrder(qe), toFloatingOrder(dqe),
                              footPoint(swing));
}

Points points(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q) {
  const model::Planar& p = rabbit.pinned();
  const Vec5 th = detail::toPinned(q);
  Points r;
  r.stance_foot = model::pointPosition(p, ws.pinned, th, detail::kStanceFoot);
  r.stance_knee = model::pointPosition(p, ws.pinned, th, detail::kStanceKnee);
  r.hip = model::pointPosition(p, ws.pinned, th, detail::kHip);
  r.torso_top = model::pointPosition(p, ws.pinned, th, detail::kTorsoTop);
  r.swing_knee = model::pointPosition(p, ws.pinned, th, detail::kSwingKnee);
  r.swing_foot = model::pointPosition(p, ws.pinned, th, detail::kSwingFoot);
  r.com = model::centerOfMass(p, ws.pinned, th);
  return r;
}

SwingFoot swingFoot(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x) {
  static const Mat5 T = detail::pinnedMap();
  const Vec5 th = detail::toPinned(x.head<5>()), dth = detail::toPinned(x.tail<5>());
  SwingFoot s;
  s.J.noalias() = model::pointJacobian(rabbit.pinned(), ws.pinned, th, detail::kSwingFoot) * T;
  s.p = model::pointPosition(rabbit.pinned(), ws.pinned, th, detail::kSwingFoot);
  s.v.noalias() = s.J * x.tail<5>();
  s.Jdot_dq = model::pointJdotQdot(rabbit.pinned(), ws.pinned, th, dth, detail::kSwingFoot);
  return s;
}

Vec5 liftSwingFoot(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q, double dz) {
  Vec10 x = Vec10::Zero();
  x.head<5>() = q;
  const Vec2 target = swingFoot(rabbit, ws, x).p + Vec2(0.0, dz);
  for (int it = 0; it < 20; ++it) {
    const SwingFoot s = swingFoot(rabbit, ws, x);
    const Vec2 e = target - s.p;
    if (e.cwiseAbs().maxCoeff() <= 1e-14) return x.head<5>();
    Eigen::Matrix2d Jl;
    Jl << s.J(0, kQ32), s.J(0, kQ42), s.J(1, kQ32), s.J(1, kQ42);
    if (!(std::abs(Jl.determinant()) > 1e-9)) break;
    const Vec2 d = Jl.inverse() * e;
    x[kQ32] += d[0];
    x[kQ42] += d[1];
  }
  throw std::runtime_error("liftSwingFoot: no swing-leg configuration puts the swing foot " + std::to_string(dz) +
                           " m higher");
}

double kineticEnergy(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x) {
  return model::kineticEnergy(rabbit.pinned(), ws.pinned, detail::toPinned(x.head<5>()),
                              detail::toPinned(x.tail<5>()));
}

double potentialEnergy(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec5& q) {
  return model::potentialEnergy(rabbit.pinned(), ws.pinned, detail::toPinned(q));
}

double totalEnergy(const Rabbit& rabbit, RabbitWorkspace& ws, const Vec10& x) {
  return kineticEnergy(rabbit, ws, x) + potentialEnergy(rabbit, ws, x.head<5>());
}

}  // namespace rcbf::walking

#include "rcbf/walking/robot/load_estimator.hpp"

#include <algorithm>
#include <cmath>

namespace rcbf::walking {

namespace {

Options unitLoad(bool rotor_inertia, double position) { return Options{1.0, position, rotor_inertia}; }

}  // namespace

LoadEstimator::LoadEstimator(const Description& description, bool rotor_inertia)
    : base_(description, Options{0.0, std::nullopt, rotor_inertia}),
      unit0_(description, unitLoad(rotor_inertia, 0.0)),
      unit1_(description, unitLoad(rotor_inertia, 0.5 * description.torso.length)),
      unit2_(description, unitLoad(rotor_inertia, description.torso.length)),
      ws_base_(base_),
      ws0_(unit0_),
      ws1_(unit1_),
      ws2_(unit2_) {
  const double L = description.torso.length;
  Eigen::Matrix3d V;
  const double d[3] = {0.0, 0.5 * L, L};
  for (int k = 0; k < 3; ++k) V.col(k) << 1.0, d[k], d[k] * d[k];
  vandermonde_inv_ = V.inverse();
}

void LoadEstimator::reset() {
  YtY_.setZero();
  Ytr_.setZero();
  rtr_ = 0.0;
  samples_ = 0;
}

void LoadEstimator::regressor(const Vec5& q, const Vec5& dq, const Vec5& ddq, const Vec4& u,
                              Eigen::Matrix<double, 5, 3>& Y, Vec5& r) {
  pinnedDynamics(base_, ws_base_, q, dq);
  const Vec5 id_base = ws_base_.D * ddq + ws_base_.H;
  pinnedDynamics(unit0_, ws0_, q, dq);
  pinnedDynamics(unit1_, ws1_, q, dq);
  pinnedDynamics(unit2_, ws2_, q, dq);
  Eigen::Matrix<double, 5, 3> E;  // inverse dynamics of unit load k minus the base: E = Y V
  E.col(0) = ws0_.D * ddq + ws0_.H - id_base;
  E.col(1) = ws1_.D * ddq + ws1_.H - id_base;
  E.col(2) = ws2_.D * ddq + ws2_.H - id_base;
  Y = E * vandermonde_inv_;
  r = inputMatrix() * u - id_base;
}

void LoadEstimator::add(const Vec5& q, const Vec5& dq, const Vec5& ddq, const Vec4& u) {
  Eigen::Matrix<double, 5, 3> Y;
  Vec5 r;
  regressor(q, dq, ddq, u, Y, r);
  YtY_ += Y.transpose() * Y;
  Ytr_ += Y.transpose() * r;
  rtr_ += r.squaredNorm();
  ++samples_;
}

void LoadEstimator::addInterval(const Vec10& x0, const Vec10& x1, const Vec4& u, double dt) {
  const Vec5 q = 0.5 * (x0.head<5>() + x1.head<5>());
  const Vec5 dq = 0.5 * (x0.tail<5>() + x1.tail<5>());
  const Vec5 ddq = (x1.tail<5>() - x0.tail<5>()) / dt;
  add(q, dq, ddq, u);
}

LoadEstimate LoadEstimator::estimate(double mass_min, double mass_max) const {
  LoadEstimate e;
  e.samples = samples_;
  const double L = base_.description().torso.length;
  e.position = base_.description().torso.com;
  e.mass = std::clamp(0.0, mass_min, mass_max);
  if (samples_ == 0) return e;
  // A ridge of 1e-13 of the trace keeps the solve finite before the data excite all three directions.
  const double ridge = 1e-13 * std::max(YtY_.trace(), 1e-300);
  e.phi = (YtY_ + ridge * Eigen::Matrix3d::Identity()).ldlt().solve(Ytr_);
  const double sse = std::max(0.0, rtr_ - 2.0 * e.phi.dot(Ytr_) + e.phi.dot(YtY_ * e.phi));
  e.residual_rms = std::sqrt(sse / (5.0 * samples_));
  e.mass = std::clamp(e.phi(0), mass_min, mass_max);
  if (e.phi(0) > 0.2) e.position = std::clamp(e.phi(1) / e.phi(0), 0.0, L);
  return e;
}

}  // namespace rcbf::walking

#pragma once
// Online estimate of RABBIT's unknown torso load from the measured stance motion (for the adaptive
// controller). A point load m at distance d from the hip along the torso adds (m, m d, m d^2) to the torso's mass,
// first moment and second moment about the hip, and the pinned stance dynamics D(q) ddq + H(q, dq) = B u
// (docs/rabbit.md section 2) are linear in those three numbers. With the controller's model (no load) D0, H0:
//   Y(q, dq, ddq) phi = B u - D0(q) ddq - H0(q, dq),   phi = (m, m d, m d^2),
// five rows per sample (four actuated joints and the unactuated torso row). Y is exact: its columns come from the
// inverse dynamics of unit loads at three positions (d = 0, L/2, L; L the torso length) minus the unloaded one,
// solved through the 3 x 3 Vandermonde matrix of (1, d, d^2). The estimate is batch least squares over every
// sample so far (the load does not change during a walk): phi = (sum Y'Y + w I)^-1 sum Y' r, with a small ridge
// w so that the first few samples give a finite answer. Samples come from two consecutive control samples with the
// torque held in between (zero-order hold): q, dq at the midpoint and ddq = (dq1 - dq0) / dt, accurate to O(dt^2).
// Link-parameter errors of the plant that no load explains end up in the residual (and, partly, in phi).
#include "rcbf/walking/robot/rabbit.hpp"

#include <Eigen/Dense>

namespace rcbf::walking {

struct LoadEstimate {
  double mass = 0.0;          // kg, phi(0), clamped to [mass_min, mass_max]
  double position = 0.0;      // m from the hip, phi(1) / phi(0), clamped to [0, torso length]; the torso COM
                              // distance when the mass is too small to place it
  Eigen::Vector3d phi = Eigen::Vector3d::Zero();  // unconstrained least-squares (m, m d, m d^2)
  int samples = 0;
  double residual_rms = 0.0;  // N m, rms of the five dynamics rows at the estimate
};

// Owns its models and workspaces: one estimator per walk (not thread-safe; cheap to construct).
class LoadEstimator {
 public:
  // The load is estimated against the unloaded model of `description` (with the reflected rotor inertia when
  // `rotor_inertia`): the controller's nominal model.
  LoadEstimator(const Description& description, bool rotor_inertia);

  void reset();
  // The regressor Y (5 x 3) and the right-hand side r = B u - D0 ddq - H0 at one (q, dq, ddq, u).
  void regressor(const Vec5& q, const Vec5& dq, const Vec5& ddq, const Vec4& u, Eigen::Matrix<double, 5, 3>& Y,
                 Vec5& r);
  // Adds one sample (q, dq, ddq, u).
  void add(const Vec5& q, const Vec5& dq, const Vec5& ddq, const Vec4& u);
  // Adds the interval between the states x0 and x1 of two control samples dt apart with the torque u held.
  void addInterval(const Vec10& x0, const Vec10& x1, const Vec4& u, double dt);
  // The estimate with the mass clamped to [mass_min, mass_max] (kg) and the position to the torso.
  LoadEstimate estimate(double mass_min, double mass_max) const;
  int samples() const { return samples_; }

 private:
  Rabbit base_, unit0_, unit1_, unit2_;
  RabbitWorkspace ws_base_, ws0_, ws1_, ws2_;
  Eigen::Matrix3d vandermonde_inv_;  // (1, d_k, d_k^2) columns, inverted
  Eigen::Matrix3d YtY_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Ytr_ = Eigen::Vector3d::Zero();
  double rtr_ = 0.0;
  int samples_ = 0;
};

}  // namespace rcbf::walking

#include "rcbf/walking/gait/zero_dynamics.hpp"

#include "rcbf/walking/gait/virtual_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

void ZeroDynamicsSettings::validate() const {
  if (steps < 2 || steps % 2 != 0)
    throw std::invalid_argument("zero dynamics: steps must be even and >= 2, got " + std::to_string(steps));
  if (samples < 2 || steps % (samples - 1) != 0)
    throw std::invalid_argument("zero dynamics: samples - 1 must divide steps (" + std::to_string(steps) +
                                "), got samples = " + std::to_string(samples));
}

ZeroDynamicsPoint zeroDynamicsPoint(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait, double theta) {
  ZeroDynamicsPoint z;
  z.p = surfacePoint(gait, theta);
  pinnedDynamics(rabbit, ws, z.p.q, Vec5::Zero());
  const Mat5 D = ws.D;
  const Vec5 G = ws.H;
  pinnedDynamics(rabbit, ws, z.p.q, z.p.dq_dtheta);
  const Vec5 Cq = ws.H - G;  // C(q, Phi') Phi', so that H(q, Phi' theta') = G + Cq w
  const Vec5 DdPhi = D * z.p.dq_dtheta;
  const Vec5 Dd2Phi = D * z.p.ddq_dtheta2;
  const double den = DdPhi(kQ1);
  if (!(std::abs(den) > 1e-12))
    throw std::invalid_argument("zero dynamics: singular (e5' D Phi' = 0) at theta = " + std::to_string(theta));
  z.kappa1 = -(Dd2Phi(kQ1) + Cq(kQ1)) / den;
  z.kappa2 = -G(kQ1) / den;
  z.u_w = (DdPhi * z.kappa1 + Dd2Phi + Cq).head<4>();
  z.u_0 = (DdPhi * z.kappa2 + G).head<4>();
  return z;
}

ZeroDynamics integrateZeroDynamics(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait,
                                   const ZeroDynamicsSettings& st) {
  st.validate();
  ZeroDynamics zd;
  const int N = zd.steps = st.steps;
  const double h = zd.h = gait.phase.range() / N;
  const double th0 = gait.phase.theta_plus;
  zd.points.resize(2 * N + 1);
  for (int j = 0; j <= 2 * N; ++j) zd.points[j] = zeroDynamicsPoint(rabbit, ws, gait, th0 + 0.5 * h * j);
  // RK4 of dw/dtheta = 2 kappa1 w + 2 kappa2: homogeneous (w(theta+) = 1, no forcing) and particular
  // (w(theta+) = 0) solutions on the full grid.
  zd.phi_h.assign(N + 1, 0.0);
  zd.phi_p.assign(N + 1, 0.0);
  zd.phi_h[0] = 1.0;
  auto step = [&](int k, double w, double forcing) {
    const ZeroDynamicsPoint &a = zd.points[2 * k], &m = zd.points[2 * k + 1], &b = zd.points[2 * k + 2];
    auto f = [&](const ZeroDynamicsPoint& z, double v) { return 2.0 * (z.kappa1 * v + forcing * z.kappa2); };
    const double k1 = f(a, w), k2 = f(m, w + 0.5 * h * k1), k3 = f(m, w + 0.5 * h * k2), k4 = f(b, w + h * k3);
    return w + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  };
  for (int k = 0; k < N; ++k) {
    zd.phi_h[k + 1] = step(k, zd.phi_h[k], 0.0);
    zd.phi_p[k + 1] = step(k, zd.phi_p[k], 1.0);
  }
  zd.unit_impact = impactMap(rabbit, ws, surfaceState(gait, gait.phase.theta_minus, 1.0));
  zd.delta = phaseState(gait.phase, zd.unit_impact.x_plus.head<5>(), zd.unit_impact.x_plus.tail<5>()).dtheta;
  return zd;
}

Orbit evaluateStep(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait, const ZeroDynamics& zd,
                   double w_plus, int samples) {
  const int N = zd.steps;
  const double h = zd.h;
  const double th0 = gait.phase.theta_plus;
  if (samples < 2 || N % (samples - 1) != 0)
    throw std::invalid_argument("zero dynamics: samples - 1 must divide steps (" + std::to_string(N) +
                                "), got samples = " + std::to_string(samples));
  Orbit o;
  o.delta = zd.delta;
  o.eigenvalue = zd.eigenvalue();
  std::vector<double> w(N + 1);
  for (int k = 0; k <= N; ++k) w[k] = zd.phi_h[k] * w_plus + zd.phi_p[k];
  o.w_minus = w[N];
  o.min_w = *std::min_element(w.begin(), w.end());
  std::ostringstream why;
  if (!(o.eigenvalue < 1.0 && o.eigenvalue > 0.0))
    why << "restricted Poincare map eigenvalue " << o.eigenvalue << " outside (0, 1)";
  else if (!(w_plus > 0.0 && o.w_minus > 0.0))
    why << "no positive fixed point (w- = " << o.w_minus << ")";
  else if (!(o.min_w > 0.0))
    why << "the phase velocity vanishes during the step (min theta'^2 = " << o.min_w << ")";
  o.reason = why.str();
  o.exists = o.reason.empty();

  // Time and integrals on the full grid by Simpson's rule (N even); w clamped away from 0 for the integrands.
  const double mg = rabbit.description().totalMass() * rabbit.description().gravity;
  std::vector<double> inv_v(N + 1), usq(N + 1), pwr(N + 1), time(N + 1, 0.0);
  for (int k = 0; k <= N; ++k) {
    const double wk = std::max(w[k], 1e-12);
    const ZeroDynamicsPoint& z = zd.points[2 * k];
    const Vec4 u = z.u_w * wk + z.u_0;
    const double v = std::sqrt(wk);
    inv_v[k] = 1.0 / v;                 // dt / dtheta
    usq[k] = u.squaredNorm() / v;       // |u|^2 dt / dtheta
    pwr[k] = (u.array() * z.p.dq_dtheta.head<4>().array()).abs().sum();  // sum |u_i dq_i| dt / dtheta
  }
  auto simpson = [&](const std::vector<double>& f, int k_end) {
    double sum = 0.0;
    for (int k = 0; k + 2 <= k_end; k += 2) sum += h / 3.0 * (f[k] + 4.0 * f[k + 1] + f[k + 2]);
    return sum;
  };
  for (int k = 2; k <= N; k += 2) time[k] = time[k - 2] + h / 3.0 * (inv_v[k - 2] + 4.0 * inv_v[k - 1] + inv_v[k]);
  for (int k = 1; k < N; k += 2) time[k] = time[k - 1] + 0.5 * h * (inv_v[k - 1] + inv_v[k]);

  GaitProperties& P = o.properties;
  P.step_duration = time[N];
  P.dtheta_plus = std::sqrt(std::max(w_plus, 0.0));
  o.impact = impactMap(rabbit, ws, surfaceState(gait, gait.phase.theta_minus, std::sqrt(std::max(o.w_minus, 0.0))));
  P.step_length = o.impact.step_length;
  P.speed = P.step_length / P.step_duration;
  P.torque_cost = simpson(usq, N) / P.step_length;
  P.cost_of_transport = simpson(pwr, N) / (mg * P.step_length);
  P.zero_dynamics_eigenvalue = o.eigenvalue;
  P.impact_friction_ratio = std::abs(zd.unit_impact.impulse(0)) / std::max(std::abs(zd.unit_impact.impulse(1)), 1e-12);
  P.liftoff_velocity = o.impact.liftoff_velocity;

  const int stride = N / (samples - 1);
  o.samples.resize(samples);
  P.max_abs_torque = 0.0;
  P.min_normal_force = 1e300;
  P.max_friction_ratio = 0.0;
  for (int i = 0; i < samples; ++i) {
    const int k = i * stride;
    const ZeroDynamicsPoint& z = zd.points[2 * k];
    const double wk = std::max(w[k], 0.0);
    OrbitSample& S = o.samples[i];
    S.s = double(k) / N;
    S.theta = th0 + h * k;
    S.dtheta = std::sqrt(wk);
    S.time = time[k];
    S.q = z.p.q;
    S.dq = z.p.dq_dtheta * S.dtheta;
    S.u = z.u_w * wk + z.u_0;
    Vec10 x;
    x << S.q, S.dq;
    S.lambda = groundReactionForce(rabbit, ws, x, S.u);
    S.swing_foot = swingFoot(rabbit, ws, x).p;
    // Check of the ODE: D ddq + H = B u with ddq = Phi' theta'' + Phi'' w, including the unactuated row.
    pinnedDynamics(rabbit, ws, S.q, S.dq);
    const Vec5 ddq = z.p.dq_dtheta * (z.kappa1 * wk + z.kappa2) + z.p.ddq_dtheta2 * wk;
    const Vec5 res = ws.D * ddq + ws.H - inputMatrix() * S.u;
    o.max_unactuated_residual = std::max(o.max_unactuated_residual, res.cwiseAbs().maxCoeff());
    P.max_abs_torque = std::max(P.max_abs_torque, S.u.cwiseAbs().maxCoeff());
    P.min_normal_force = std::min(P.min_normal_force, S.lambda(1) / mg);
    P.max_friction_ratio = std::max(P.max_friction_ratio, std::abs(S.lambda(0) / S.lambda(1)));
  }
  P.min_clearance_mid = swingFootHeight(rabbit, ws, surfacePoint(gait, th0 + 0.5 * gait.phase.range()).q);
  return o;
}

Orbit periodicOrbit(const Rabbit& rabbit, RabbitWorkspace& ws, const Gait& gait, const ZeroDynamicsSettings& st) {
  const ZeroDynamics zd = integrateZeroDynamics(rabbit, ws, gait, st);
  return evaluateStep(rabbit, ws, gait, zd, zd.fixedPointWPlus(), st.samples);
}

}  // namespace rcbf::walking

#pragma once
// Small hybrid systems with known answers, for the simulator tests.
#include <cmath>
#include <functional>

#include "rcbf/hybrid/system.hpp"

namespace rcbf::hybrid::testing {

// x'' = -w^2 x, x = [p, v]; exact: p = p0 cos wt + v0/w sin wt.
class HarmonicOscillator : public HybridSystem {
 public:
  explicit HarmonicOscillator(double w) : w_(w) {}
  int stateSize() const override { return 2; }
  int inputSize() const override { return 0; }
  void flow(double, const ConstVecRef& x, const ConstVecRef&, VecRef xd) override {
    xd[0] = x[1];
    xd[1] = -w_ * w_ * x[0];
  }
  Eigen::Vector2d exact(double t, const Eigen::Vector2d& x0) const {
    const double c = std::cos(w_ * t), s = std::sin(w_ * t);
    return {x0[0] * c + x0[1] / w_ * s, -x0[0] * w_ * s + x0[1] * c};
  }

 private:
  double w_;
};

// A ball falling under gravity g onto the ground h = 0, restitution e: x = [h, v]. Guard h (decreasing),
// reset v+ = -e v-. Diagnostic "impact_speed" = |v-|.
class BouncingBall : public HybridSystem {
 public:
  BouncingBall(double g, double e) : g_(g), e_(e) {}
  int stateSize() const override { return 2; }
  int inputSize() const override { return 0; }
  void flow(double, const ConstVecRef& x, const ConstVecRef&, VecRef xd) override {
    xd[0] = x[1];
    xd[1] = -g_;
  }
  int guardCount() const override { return 1; }
  void guards(double, const ConstVecRef& x, VecRef g) override { g[0] = x[0]; }
  ResetResult reset(int, double, const ConstVecRef& xm) override {
    ResetResult r;
    r.x_plus = Eigen::Vector2d(0.0, -e_ * xm[1]);
    r.diagnostics = {{"impact_speed", std::abs(xm[1])}};
    return r;
  }
  // Impact times from rest at height h0 at time t0.
  double impactTime(int k, double t0, double h0) const {
    const double t1 = std::sqrt(2.0 * h0 / g_), v1 = g_ * t1;
    double t = t0 + t1, v = v1;
    for (int i = 0; i < k; ++i) {
      v *= e_;
      t += 2.0 * v / g_;
    }
    return t;
  }

 private:
  double g_, e_;
};

// Double integrator p'' = u, x = [p, v], one input.
class DoubleIntegrator : public HybridSystem {
 public:
  int stateSize() const override { return 2; }
  int inputSize() const override { return 1; }
  void flow(double t, const ConstVecRef& x, const ConstVecRef& u, VecRef xd) override {
    if (on_flow) on_flow(t, u[0]);
    xd[0] = x[1];
    xd[1] = u[0];
  }
  std::function<void(double t, double u)> on_flow;  // test probe: sees every applied input
};

// Double pendulum of point masses m1, m2 on massless rods l1, l2; x = [th1, th2, w1, w2], absolute angles from
// the downward vertical. Inputs: u1 shoulder torque (ground on link 1), u2 elbow torque (link 1 on link 2).
// Optional guard: th1 - wall (decreasing), reset = the rebound w+ = -e w- of both links (a "wall" at th1 = wall).
class DoublePendulum : public HybridSystem {
 public:
  double m1 = 1.0, m2 = 0.7, l1 = 1.0, l2 = 0.8, g = 9.81;
  bool with_wall = false;
  double wall = 0.0, restitution = 1.0;

  int stateSize() const override { return 4; }
  int inputSize() const override { return 2; }
  void flow(double, const ConstVecRef& x, const ConstVecRef& u, VecRef xd) override {
    const double d = x[0] - x[1], c = std::cos(d), s = std::sin(d);
    Eigen::Matrix2d M;
    M << (m1 + m2) * l1 * l1, m2 * l1 * l2 * c, m2 * l1 * l2 * c, m2 * l2 * l2;
    const Eigen::Vector2d bias(m2 * l1 * l2 * s * x[3] * x[3] + (m1 + m2) * g * l1 * std::sin(x[0]),
                               -m2 * l1 * l2 * s * x[2] * x[2] + m2 * g * l2 * std::sin(x[1]));
    const Eigen::Vector2d Q(u[0] - u[1], u[1]);
    xd.head<2>() = x.segment<2>(2);
    xd.tail<2>() = M.inverse() * (Q - bias);
  }
  int guardCount() const override { return with_wall ? 1 : 0; }
  void guards(double, const ConstVecRef& x, VecRef gv) override { gv[0] = x[0] - wall; }
  ResetResult reset(int, double, const ConstVecRef& xm) override {
    ResetResult r;
    r.x_plus = xm;
    r.x_plus.tail<2>() *= -restitution;
    return r;
  }
  double energy(const Eigen::Vector4d& x) const {
    const double T = 0.5 * (m1 + m2) * l1 * l1 * x[2] * x[2] + 0.5 * m2 * l2 * l2 * x[3] * x[3] +
                     m2 * l1 * l2 * x[2] * x[3] * std::cos(x[0] - x[1]);
    const double V = -(m1 + m2) * g * l1 * std::cos(x[0]) - m2 * g * l2 * std::cos(x[1]);
    return T + V;
  }
};

// Classical RK4 on the flow with a fixed input, and bisection of a guard crossing inside the last step:
// an integrator independent of CVODE, for reference event times.
inline Eigen::VectorXd rk4Step(HybridSystem& sys, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                               double h) {
  const int n = sys.stateSize();
  Eigen::VectorXd k1(n), k2(n), k3(n), k4(n);
  sys.flow(t, x, u, k1);
  sys.flow(t + h / 2, x + h / 2 * k1, u, k2);
  sys.flow(t + h / 2, x + h / 2 * k2, u, k3);
  sys.flow(t + h, x + h * k3, u, k4);
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// The first time after t0 where guard i of `sys` crosses zero decreasing, integrating from x0 with RK4 of step
// h and bisecting the crossing step (on fresh RK4 sub-steps from the step's start) to |dt| <= 1e-13.
inline double bisectGuardTime(HybridSystem& sys, int i, double t0, const Eigen::VectorXd& x0, const Eigen::VectorXd& u,
                              double h, double t_max, Eigen::VectorXd* x_at = nullptr) {
  Eigen::VectorXd g(sys.guardCount());
  auto guard = [&](double t, const Eigen::VectorXd& x) {
    sys.guards(t, x, g);
    return g[i];
  };
  double t = t0;
  Eigen::VectorXd x = x0;
  double g_prev = guard(t, x);
  while (t < t_max) {
    const Eigen::VectorXd xn = rk4Step(sys, t, x, u, h);
    const double gn = guard(t + h, xn);
    if (g_prev > 0.0 && gn <= 0.0) {
      double a = 0.0, b = h;
      while (b - a > 1e-13) {
        const double c = 0.5 * (a + b);
        if (guard(t + c, rk4Step(sys, t, x, u, c)) > 0.0)
          a = c;
        else
          b = c;
      }
      if (x_at) *x_at = rk4Step(sys, t, x, u, b);
      return t + b;
    }
    x = xn;
    t += h;
    g_prev = gn;
  }
  return NAN;
}

}  // namespace rcbf::hybrid::testing

#include "rcbf/walking/stance/gait_poincare.hpp"

#include "rcbf/walking/robot/rabbit_system.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rcbf::walking {
namespace {

// Records the extrema of a step at the control samples.
class StepObserver final : public hybrid::Observer {
 public:
  StepObserver(const Rabbit& rabbit, const Gait& gait, TrackingStep& out) : rabbit_(rabbit), gait_(gait), ws_(rabbit), out_(out) {
    mg_ = rabbit.description().totalMass() * rabbit.description().gravity;
  }
  void onSample(const hybrid::Sample& s) override {
    if (s.events > 0) return;
    const Vec10 x = s.x;
    const Vec4 u = s.u;
    const Vec2 l = groundReactionForce(rabbit_, ws_, x, u);
    OutputTerms o;
    outputKinematics(gait_, x.head<5>(), x.tail<5>(), o);
    out_.max_abs_torque = std::max(out_.max_abs_torque, u.cwiseAbs().maxCoeff());
    out_.min_normal_force = std::min(out_.min_normal_force, l(1) / mg_);
    out_.max_friction_ratio = std::max(out_.max_friction_ratio, std::abs(l(0) / l(1)));
    out_.max_output_error = std::max(out_.max_output_error, o.y.cwiseAbs().maxCoeff());
  }

 private:
  const Rabbit& rabbit_;
  const Gait& gait_;
  RabbitWorkspace ws_;
  TrackingStep& out_;
  double mg_ = 0.0;
};

}  // namespace

TrackingStep trackingStep(const Rabbit& rabbit, const Gait& gait, const TrackingSettings& st, const Vec10& x0) {
  RabbitControlModel model(rabbit, gait, st.model);
  control::ControllerSettings cs = st.controller;
  model.applyTorqueBounds(cs);
  control::Controller ctrl(model.dimensions(), cs);
  const std::unique_ptr<control::SystemData> data = model.createData();
  hybrid::FunctionController law([&](double, const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return ctrl.compute(model, *data, x).u;
  });
  RabbitSystem sys(rabbit);
  hybrid::SimulationSettings sim = st.simulation;
  sim.t_final = st.max_step_time;
  sim.max_events = 1;
  TrackingStep out;
  out.min_normal_force = 1e300;
  StepObserver obs(rabbit, gait, out);
  const hybrid::SimulationResult r = hybrid::simulate(sys, 0.0, Eigen::VectorXd(x0), law, sim, &obs);
  out.duration = r.t_end;
  out.ok = r.reason == hybrid::StopReason::MaxEvents;
  out.message = out.ok ? "" : std::string(hybrid::toString(r.reason)) + ": " + r.message;
  out.x_next = r.x_end;
  return out;
}

TrackingFixedPoint trackingFixedPoint(const Rabbit& rabbit, const Gait& gait, const TrackingSettings& st,
                                      const Vec10& x_guess) {
  TrackingFixedPoint fp;
  Vec10 x = x_guess;
  auto P = [&](const Vec10& z, bool& ok, std::string& why) {
    const TrackingStep s = trackingStep(rabbit, gait, st, z);
    ok = s.ok;
    why = s.message;
    return s.x_next;
  };
  auto jacobian = [&](const Vec10& z, bool& ok, std::string& why) {
    Eigen::Matrix<double, 10, 10> J;
    for (int j = 0; j < kNx && ok; ++j) {
      Vec10 zp = z, zm = z;
      zp(j) += st.fd_step;
      zm(j) -= st.fd_step;
      bool okp = true, okm = true;
      J.col(j) = (P(zp, okp, why) - P(zm, okm, why)) / (2.0 * st.fd_step);
      ok = okp && okm;
    }
    return J;
  };
  bool ok = true;
  std::string why;
  for (fp.iterations = 0; fp.iterations <= st.max_iterations; ++fp.iterations) {
    const Vec10 r = P(x, ok, why) - x;
    if (!ok) break;
    fp.residual = r.cwiseAbs().maxCoeff();
    if (fp.residual <= st.tolerance) {
      fp.converged = true;
      break;
    }
    if (fp.iterations == st.max_iterations) break;
    const Eigen::Matrix<double, 10, 10> J = jacobian(x, ok, why);
    if (!ok) break;
    x -= (J - Eigen::Matrix<double, 10, 10>::Identity()).partialPivLu().solve(r);
  }
  fp.x_star = x;
  if (!ok) {
    fp.message = "a step failed: " + why;
    return fp;
  }
  if (!fp.converged)
    fp.message = "Newton did not reach the tolerance in " + std::to_string(st.max_iterations) + " iterations";
  const Eigen::Matrix<double, 10, 10> J = jacobian(x, ok, why);
  if (!ok) {
    fp.message = "a step failed near the fixed point: " + why;
    return fp;
  }
  fp.eigenvalues = J.eigenvalues();
  for (int i = 0; i < fp.eigenvalues.size(); ++i) fp.eigenvalue_moduli.push_back(std::abs(fp.eigenvalues(i)));
  std::sort(fp.eigenvalue_moduli.rbegin(), fp.eigenvalue_moduli.rend());
  fp.distance_to_guess = (x - x_guess).cwiseAbs().maxCoeff();
  fp.step = trackingStep(rabbit, gait, st, x);
  return fp;
}

}  // namespace rcbf::walking

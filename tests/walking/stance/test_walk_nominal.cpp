// RABBIT on the nominal model, no load, under the CLF-QP (eq. 13) with the contact rows (eq. 12) and the torque
// bounds (Remark 2): from a perturbed state off the orbit it walks 50 steps, converges to the orbit, and
// violates no constraint at any control sample or impact.
#include "../../common/data_root.hpp"
#include "rcbf/walking/gait/zero_dynamics.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit_system.hpp"
#include "rcbf/walking/stance/gait_poincare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using namespace rcbf::walking;

// Checks every control sample and records the post-impact states.
class Monitor final : public rcbf::hybrid::Observer {
 public:
  Monitor(const Rabbit& r) : rabbit_(r), ws_(r) {}
  void onSample(const rcbf::hybrid::Sample& s) override {
    const Vec10 x = s.x;
    const Vec4 u = s.u;
    const Vec2 l = groundReactionForce(rabbit_, ws_, x, u);
    max_u = std::max(max_u, u.cwiseAbs().maxCoeff());
    min_N = std::min(min_N, l(1) / mg_);
    max_ratio = std::max(max_ratio, std::abs(l(0) / l(1)));
  }
  void onEvent(const rcbf::hybrid::Event& e) override {
    all_valid = all_valid && e.reset.valid;
    post_impact.push_back(e.reset.x_plus);
    step_lengths.push_back(e.reset.diagnostic("step_length"));
  }
  double max_u = 0.0, min_N = 1e300, max_ratio = 0.0;
  bool all_valid = true;
  std::vector<Eigen::VectorXd> post_impact;
  std::vector<double> step_lengths;

 private:
  const Rabbit& rabbit_;
  RabbitWorkspace ws_;
  double mg_ = 32.0 * 9.81;
};

TEST(WalkNominal, FiftyStepsFromAPerturbedStateConvergeWithoutViolations) {
  const Rabbit rabbit = Rabbit::load(rcbf::walking::defaultModelPath());
  const GaitFile gait = loadGait(defaultGaitPath());
  RabbitWorkspace ws(rabbit);
  const Orbit orbit = periodicOrbit(rabbit, ws, gait.gait);
  ASSERT_TRUE(orbit.exists);
  const Vec10 x_orbit = orbit.impact.x_plus;
  // Perturbed: the whole robot rotated 0.02 rad forward about the stance foot (the swing foot lifts 9 mm) and
  // all velocities 10 % high.
  Vec10 x0 = x_orbit;
  x0(kQ1) += 0.02;
  x0.tail<5>() *= 1.10;

  // eps = 0.05, p = 1e4: with the control layer's default p = 1e2 the relaxed CLF lags (5.8 mrad output error
  // on the closed-loop orbit) and the orbit is unstable (|eig| 2.75, docs/gait.md).
  TrackingSettings st;
  st.controller.eps = 0.05;
  st.controller.p = 1e4;
  RabbitControlModel model(rabbit, gait.gait, st.model);
  rcbf::control::ControllerSettings cs = st.controller;
  model.applyTorqueBounds(cs);
  rcbf::control::Controller ctrl(model.dimensions(), cs);
  const auto data = model.createData();
  rcbf::hybrid::FunctionController law(
      [&](double, const Eigen::VectorXd& x) -> Eigen::VectorXd { return ctrl.compute(model, *data, x).u; });
  RabbitSystem sys(rabbit);
  rcbf::hybrid::SimulationSettings sim = st.simulation;
  sim.max_events = 50;
  sim.t_final = 60.0;
  Monitor mon(rabbit);
  const auto r = rcbf::hybrid::simulate(sys, 0.0, Eigen::VectorXd(x0), law, sim, &mon);
  ASSERT_EQ(r.reason, rcbf::hybrid::StopReason::MaxEvents)
      << r.message << " at t = " << r.t_end << " s after " << r.events << " steps, swing foot x = "
      << swingFoot(rabbit, ws, Vec10(r.x_end)).p.transpose();
  ASSERT_EQ(mon.post_impact.size(), 50u);
  EXPECT_TRUE(mon.all_valid);
  EXPECT_LE(mon.max_u, 150.0);
  EXPECT_GE(mon.min_N, 0.1);
  EXPECT_LE(mon.max_ratio, 0.8);
  // Convergence: the post-impact state approaches the closed loop's periodic orbit, near the gait's.
  const double first = (mon.post_impact.front() - x_orbit).cwiseAbs().maxCoeff();
  const double last = (mon.post_impact.back() - mon.post_impact[48]).cwiseAbs().maxCoeff();
  EXPECT_LT(last, 1e-6) << "first-step distance " << first;
  EXPECT_LT((mon.post_impact.back() - x_orbit).cwiseAbs().maxCoeff(), 0.05);
  EXPECT_NEAR(mon.step_lengths.back(), 0.45, 0.005);
}

}  // namespace

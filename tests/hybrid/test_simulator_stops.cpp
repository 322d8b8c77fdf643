// Stop reasons, counters and bad input of the simulator.
#include <gtest/gtest.h>

#include <stdexcept>

#include "rcbf/hybrid/simulator.hpp"
#include "../common/hybrid_systems.hpp"

namespace rcbf::hybrid {
namespace {

using testing::BouncingBall;
using testing::HarmonicOscillator;

class FragileBall : public BouncingBall {
 public:
  FragileBall() : BouncingBall(9.81, 0.5) {}
  ResetResult reset(int i, double t, const ConstVecRef& xm) override {
    ResetResult r = BouncingBall::reset(i, t, xm);
    if (++impacts == 3) {
      r.valid = false;
      r.reason = "third impact breaks the ball";
    }
    return r;
  }
  int impacts = 0;
};

TEST(HybridStops, InvalidResetStopsAtXMinus) {
  FragileBall ball;
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 10.0;
  const SimulationResult r = simulate(ball, 0.0, Eigen::Vector2d(1.0, 0.0), zero, st);
  EXPECT_EQ(r.reason, StopReason::InvalidReset);
  EXPECT_EQ(r.message, "third impact breaks the ball");
  EXPECT_EQ(r.events, 2);
  EXPECT_NEAR(r.t_end, ball.impactTime(2, 0.0, 1.0), 1e-9);
  EXPECT_NEAR(r.x_end[0], 0.0, 1e-9);
  EXPECT_LT(r.x_end[1], 0.0);  // pre-impact velocity
}

TEST(HybridStops, TerminalCheckSeesEverySample) {
  HarmonicOscillator osc(1.0);
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 5.0;
  long calls = 0;
  const SimulationResult r = simulate(osc, 0.0, Eigen::Vector2d(1.0, 0.0), zero, st, nullptr,
                                      [&](double t, const Eigen::VectorXd& x, const Eigen::VectorXd&) {
                                        ++calls;
                                        return x[0] < 0.0 ? std::optional<std::string>("fell") : std::nullopt;
                                      });
  EXPECT_EQ(r.reason, StopReason::Terminal);
  EXPECT_EQ(r.message, "fell");
  // cos t < 0 first at the sample after pi/2
  EXPECT_NEAR(r.t_end, std::ceil(M_PI / 2 / 1e-3) * 1e-3, 1e-12);
  EXPECT_EQ(calls, r.samples);
}

class BlowUp : public HybridSystem {  // x' = x^2, x(0) = 1: x = 1 / (1 - t) escapes at t = 1
 public:
  int stateSize() const override { return 1; }
  int inputSize() const override { return 0; }
  void flow(double, const ConstVecRef& x, const ConstVecRef&, VecRef xd) override { xd[0] = x[0] * x[0]; }
};

TEST(HybridStops, IntegratorFailureIsReported) {
  BlowUp sys;
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 2.0;
  st.max_steps_per_sample = 500;
  const SimulationResult r = simulate(sys, 0.0, Eigen::VectorXd::Ones(1), zero, st);
  EXPECT_EQ(r.reason, StopReason::IntegratorFailure);
  EXPECT_LT(r.t_end, 1.0);
  EXPECT_GT(r.t_end, 0.99);
  EXPECT_FALSE(r.message.empty());
}

class Throwing : public HarmonicOscillator {
 public:
  Throwing() : HarmonicOscillator(1.0) {}
  void flow(double t, const ConstVecRef& x, const ConstVecRef& u, VecRef xd) override {
    if (t > 0.5) throw std::domain_error("model left its domain");
    HarmonicOscillator::flow(t, x, u, xd);
  }
};

TEST(HybridStops, FlowExceptionPropagates) {
  Throwing sys;
  ZeroController zero(0);
  SimulationSettings st;
  EXPECT_THROW(simulate(sys, 0.0, Eigen::Vector2d(1.0, 0.0), zero, st), std::domain_error);
}

TEST(HybridStops, SimulatorIsReusable) {
  BouncingBall ball(9.81, 0.7);
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 3.0;
  Simulator sim(ball, st);
  const SimulationResult a = sim.run(0.0, Eigen::Vector2d(1.0, 0.0), zero);
  const SimulationResult b = sim.run(0.0, Eigen::Vector2d(1.0, 0.0), zero);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
  EXPECT_EQ(a.x_end, b.x_end);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_GT(a.samples, 3000);  // the clock restarts at every impact
  EXPECT_GT(a.events, 5);
}

TEST(HybridStops, BadInputNamesTheField) {
  HarmonicOscillator osc(1.0);
  ZeroController zero(0);
  auto message = [&](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  SimulationSettings st;
  st.control_period = 0.0;
  EXPECT_NE(message([&] { Simulator(osc, st); }).find("control_period"), std::string::npos);
  st = {};
  st.rtol = -1.0;
  EXPECT_NE(message([&] { Simulator(osc, st); }).find("rtol"), std::string::npos);
  st = {};
  st.max_events = -1;
  EXPECT_NE(message([&] { Simulator(osc, st); }).find("max_events"), std::string::npos);
  st = {};
  EXPECT_NE(message([&] { simulate(osc, 0.0, Eigen::Vector3d::Zero(), zero, st); }).find("x0"), std::string::npos);
  EXPECT_NE(message([&] { simulate(osc, 2.0, Eigen::Vector2d::Zero(), zero, st); }).find("t_final"), std::string::npos);
  ZeroController wrong(3);
  EXPECT_NE(message([&] { simulate(osc, 0.0, Eigen::Vector2d::Zero(), wrong, st); }).find("inputs"), std::string::npos);
}

}  // namespace
}  // namespace rcbf::hybrid

// Simulator::start() + step() in a loop the caller owns (what plant/rigid_plant.hpp does) against run(): the
// same samples, inputs, event times, x_minus, x_plus and end state, bit for bit, on systems with resets, an invalid
// reset and an integrator failure; and step()'s argument errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rcbf/hybrid/simulator.hpp"
#include "../common/hybrid_systems.hpp"

namespace rcbf::hybrid {
namespace {

using testing::BouncingBall;
using testing::DoublePendulum;
using testing::HarmonicOscillator;

struct Trace {
  std::vector<double> sample_t;
  std::vector<Eigen::VectorXd> sample_x, sample_u;
  std::vector<double> event_t;
  std::vector<int> event_guard;
  std::vector<Eigen::VectorXd> event_x_minus, event_x_plus;
  std::vector<bool> event_valid;
  StopReason reason = StopReason::FinalTime;
  double t_end = 0.0;
  Eigen::VectorXd x_end;
  int events = 0;
  long rhs = 0, steps = 0;
};

class Recorder : public Observer {
 public:
  explicit Recorder(Trace& t) : t_(t) {}
  void onSample(const Sample& s) override {
    t_.sample_t.push_back(s.t);
    t_.sample_x.push_back(s.x);
    t_.sample_u.push_back(s.u);
  }
  void onEvent(const Event& e) override {
    t_.event_t.push_back(e.t);
    t_.event_guard.push_back(e.guard);
    t_.event_x_minus.push_back(e.x_minus);
    t_.event_x_plus.push_back(e.reset.x_plus);
    t_.event_valid.push_back(e.reset.valid);
  }

 private:
  Trace& t_;
};

Trace byRun(HybridSystem& sys, const SimulationSettings& st, Controller& c, const Eigen::VectorXd& x0) {
  Trace t;
  Recorder rec(t);
  Simulator sim(sys, st);
  const SimulationResult r = sim.run(0.0, x0, c, &rec);
  t.reason = r.reason;
  t.t_end = r.t_end;
  t.x_end = r.x_end;
  t.events = r.events;
  t.rhs = r.rhs_evaluations;
  t.steps = r.steps;
  return t;
}

// The caller-owned loop, written from the header's contract (not from run()'s code): sample the controller at the
// simulator's time, hold its input to the next tick of the clock t_anchor + k T (or t_final), restart the clock at
// every applied reset (sample_at_reset), stop at an invalid reset, a failure, max_events or t_final.
Trace byStep(HybridSystem& sys, const SimulationSettings& st, Controller& c, const Eigen::VectorXd& x0) {
  Trace t;
  Simulator sim(sys, st);
  sim.start(0.0, x0);
  double t_anchor = 0.0;
  long k = 0;
  while (true) {
    const Eigen::VectorXd u = c.compute(sim.time(), sim.state());
    t.sample_t.push_back(sim.time());
    t.sample_x.push_back(sim.state());
    t.sample_u.push_back(u);
    ++k;
    bool resample = false;
    while (!resample) {
      const double t_stop = std::min(t_anchor + static_cast<double>(k) * st.control_period, st.t_final);
      const StepResult r = sim.step(u, t_stop);
      if (r.kind == StepResult::Kind::Failure) {
        t.reason = StopReason::IntegratorFailure;
        t.t_end = sim.time();
        t.x_end = sim.state();
        EXPECT_EQ(r.t, sim.time());
        EXPECT_FALSE(r.message.empty());
        t.rhs = sim.rhsEvaluations();
        t.steps = sim.integratorSteps();
        return t;
      }
      if (r.kind == StepResult::Kind::Reached) {
        EXPECT_EQ(r.t, t_stop);
        EXPECT_EQ(sim.time(), t_stop);
        if (t_stop >= st.t_final) {
          t.reason = StopReason::FinalTime;
          t.t_end = sim.time();
          t.x_end = sim.state();
          t.rhs = sim.rhsEvaluations();
          t.steps = sim.integratorSteps();
          return t;
        }
        resample = true;
        continue;
      }
      // an event, valid or not
      EXPECT_LT(r.t, t_stop);
      EXPECT_EQ(sim.time(), r.t);
      t.event_t.push_back(r.t);
      t.event_guard.push_back(r.guard);
      t.event_x_minus.push_back(r.x_minus);
      t.event_x_plus.push_back(r.reset.x_plus);
      t.event_valid.push_back(r.reset.valid);
      if (r.kind == StepResult::Kind::InvalidReset) {
        EXPECT_EQ(sim.state(), r.x_minus);
        EXPECT_EQ(r.message, r.reset.reason);
        t.reason = StopReason::InvalidReset;
        t.t_end = r.t;
        t.x_end = sim.state();
        t.rhs = sim.rhsEvaluations();
        t.steps = sim.integratorSteps();
        return t;
      }
      EXPECT_EQ(sim.state(), r.reset.x_plus);
      ++t.events;
      if (t.events >= st.max_events) {
        t.reason = StopReason::MaxEvents;
        t.t_end = r.t;
        t.x_end = sim.state();
        t.rhs = sim.rhsEvaluations();
        t.steps = sim.integratorSteps();
        return t;
      }
      if (st.sample_at_reset) {
        t_anchor = r.t;
        k = 0;
        resample = true;
      }
    }
  }
}

// Bit for bit: exact equality of every double (Eigen's == compares coefficients exactly).
void expectIdentical(const Trace& a, const Trace& b) {
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.t_end, b.t_end);
  EXPECT_EQ(a.x_end, b.x_end);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.rhs, b.rhs);
  EXPECT_EQ(a.steps, b.steps);
  ASSERT_EQ(a.sample_t.size(), b.sample_t.size());
  for (std::size_t i = 0; i < a.sample_t.size(); ++i) {
    ASSERT_EQ(a.sample_t[i], b.sample_t[i]) << "sample " << i;
    ASSERT_EQ(a.sample_x[i], b.sample_x[i]) << "sample " << i;
    ASSERT_EQ(a.sample_u[i], b.sample_u[i]) << "sample " << i;
  }
  ASSERT_EQ(a.event_t.size(), b.event_t.size());
  for (std::size_t i = 0; i < a.event_t.size(); ++i) {
    EXPECT_EQ(a.event_t[i], b.event_t[i]) << "event " << i;
    EXPECT_EQ(a.event_guard[i], b.event_guard[i]) << "event " << i;
    EXPECT_EQ(a.event_x_minus[i], b.event_x_minus[i]) << "event " << i;
    EXPECT_EQ(a.event_x_plus[i], b.event_x_plus[i]) << "event " << i;
    EXPECT_EQ(a.event_valid[i], b.event_valid[i]) << "event " << i;
  }
}

// A ball whose `breaks_at`-th impact is invalid (0: never).
class FragileBall : public BouncingBall {
 public:
  explicit FragileBall(int breaks_at) : BouncingBall(9.81, 0.6), breaks_at_(breaks_at) {}
  ResetResult reset(int i, double t, const ConstVecRef& xm) override {
    ResetResult r = BouncingBall::reset(i, t, xm);
    if (++impacts_ == breaks_at_) {
      r.valid = false;
      r.reason = "impact " + std::to_string(impacts_) + " breaks the ball";
    }
    return r;
  }
  void rewind() { impacts_ = 0; }

 private:
  int breaks_at_, impacts_ = 0;
};

class StepLoop : public ::testing::TestWithParam<Method> {};

// The passive ball: six bounces in 2 s (events, the clock restarting at each), then t_final.
TEST_P(StepLoop, BouncingBallMatchesRunBitForBit) {
  FragileBall ball(0);
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 2.0;
  st.method = GetParam();
  const Trace a = byRun(ball, st, zero, Eigen::Vector2d(1.0, 0.0));
  const Trace b = byStep(ball, st, zero, Eigen::Vector2d(1.0, 0.0));
  expectIdentical(a, b);
  EXPECT_EQ(a.reason, StopReason::FinalTime);
  EXPECT_GE(a.events, 6);
  // and both are right: the first impact at sqrt(2 h / g)
  EXPECT_NEAR(b.event_t.front(), ball.impactTime(0, 0.0, 1.0), 1e-6);
}

// An invalid reset (the third impact): both stop at x_minus of that crossing.
TEST_P(StepLoop, InvalidResetMatchesRunBitForBit) {
  FragileBall ball(3);
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 10.0;
  st.method = GetParam();
  const Trace a = byRun(ball, st, zero, Eigen::Vector2d(1.0, 0.0));
  ball.rewind();
  const Trace b = byStep(ball, st, zero, Eigen::Vector2d(1.0, 0.0));
  expectIdentical(a, b);
  EXPECT_EQ(a.reason, StopReason::InvalidReset);
  EXPECT_EQ(a.events, 2);
  ASSERT_EQ(b.event_t.size(), 3u);
  EXPECT_FALSE(b.event_valid.back());
  EXPECT_EQ(b.x_end, b.event_x_minus.back());
  EXPECT_NEAR(b.t_end, ball.impactTime(2, 0.0, 1.0), 1e-6);
}

// A controlled system with inputs and events: the double pendulum with a wall, under a state feedback, with the
// clock restarting at each rebound and (second case) without; and max_events.
TEST_P(StepLoop, ControlledPendulumWithWallMatchesRunBitForBit) {
  for (const bool at_reset : {true, false}) {
    DoublePendulum p;
    p.with_wall = true;
    p.wall = 0.3;  // released at 0.6 rad, the pendulum falls onto the wall and rebounds, again and again
    p.restitution = 1.0;
    FunctionController c([](double t, const Eigen::VectorXd& x) {
      return Eigen::Vector2d(2.0 * std::sin(7.0 * t) - 0.1 * x[2], -2.0 * (x[1] - x[0]) - 0.5 * x[3]);
    });
    SimulationSettings st;
    st.t_final = 3.0;
    st.method = GetParam();
    st.sample_at_reset = at_reset;
    const Eigen::Vector4d x0(0.6, 0.4, 0.0, 0.0);
    const Trace a = byRun(p, st, c, x0);
    const Trace b = byStep(p, st, c, x0);
    SCOPED_TRACE(at_reset ? "sample_at_reset" : "unchanged clock");
    expectIdentical(a, b);
    EXPECT_GE(a.events, 4);  // 5 rebounds in 3 s
    // samples at k T over [0, 3) on the unchanged clock; one more after each rebound when the clock restarts there
    if (at_reset)
      EXPECT_GT(a.sample_t.size(), 3000u);
    else
      EXPECT_EQ(a.sample_t.size(), 3000u);
    st.max_events = 2;
    const Trace c2 = byRun(p, st, c, x0), d2 = byStep(p, st, c, x0);
    expectIdentical(c2, d2);
    EXPECT_EQ(c2.reason, StopReason::MaxEvents);
  }
}

class BlowUp : public HybridSystem {  // x' = x^2, x(0) = 1: x = 1 / (1 - t) escapes at t = 1
 public:
  int stateSize() const override { return 1; }
  int inputSize() const override { return 0; }
  void flow(double, const ConstVecRef& x, const ConstVecRef&, VecRef xd) override { xd[0] = x[0] * x[0]; }
};

// An integrator failure: both stop at the same last good state and time.
TEST_P(StepLoop, IntegratorFailureMatchesRunBitForBit) {
  BlowUp sys;
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 2.0;
  st.max_steps_per_sample = 500;
  st.method = GetParam();
  const Trace a = byRun(sys, st, zero, Eigen::VectorXd::Ones(1));
  const Trace b = byStep(sys, st, zero, Eigen::VectorXd::Ones(1));
  expectIdentical(a, b);
  EXPECT_EQ(a.reason, StopReason::IntegratorFailure);
  EXPECT_GT(b.t_end, 0.99);
  EXPECT_LT(b.t_end, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, StepLoop, ::testing::Values(Method::DormandPrince, Method::Adams),
                         [](const ::testing::TestParamInfo<Method>& i) {
                           return std::string(i.param == Method::DormandPrince ? "DormandPrince" : "Adams");
                         });

// One step() from rest stops at the crossing before t_stop, with the reset applied; the next one goes on from
// x_plus; start() forgets the counters.
TEST(SimulatorStep, StopsAtTheCrossingAndGoesOnFromXPlus) {
  BouncingBall ball(9.81, 0.5);
  SimulationSettings st;
  // Guards are checked at the integrator's step ends: from x_plus (h = 0 exactly, going up) a parabola is integrated
  // exactly, so without a step limit one step would jump over the whole next flight (run() restarts every 1 ms).
  st.max_step = 0.01;
  Simulator sim(ball, st);
  sim.start(0.0, Eigen::Vector2d(1.0, 0.0));
  const Eigen::VectorXd none(0);
  const StepResult r = sim.step(none, 5.0);
  ASSERT_EQ(r.kind, StepResult::Kind::Event);
  EXPECT_NEAR(r.t, ball.impactTime(0, 0.0, 1.0), 1e-9);
  EXPECT_EQ(r.guard, 0);
  EXPECT_LE(r.bracket, st.event_tol);
  EXPECT_NEAR(r.x_minus[1], -std::sqrt(2.0 * 9.81), 1e-8);
  EXPECT_EQ(r.reset.x_plus[1], -0.5 * r.x_minus[1]);
  EXPECT_EQ(sim.state(), r.reset.x_plus);
  EXPECT_EQ(sim.time(), r.t);
  EXPECT_GT(sim.rhsEvaluations(), 0);
  const StepResult r2 = sim.step(none, 5.0);
  ASSERT_EQ(r2.kind, StepResult::Kind::Event);
  EXPECT_NEAR(r2.t, ball.impactTime(1, 0.0, 1.0), 1e-9);
  sim.start(0.0, Eigen::Vector2d(0.5, 0.0));
  EXPECT_EQ(sim.rhsEvaluations(), 0);
  EXPECT_EQ(sim.integratorSteps(), 0);
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.state(), Eigen::Vector2d(0.5, 0.0));
  const StepResult r3 = sim.step(none, 0.1);
  EXPECT_EQ(r3.kind, StepResult::Kind::Reached);
  EXPECT_EQ(sim.time(), 0.1);
  EXPECT_NEAR(sim.state()[0], 0.5 - 0.5 * 9.81 * 0.01, 1e-9);
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no throw";
}

// Wrong input size, t_stop <= time(), bad start states: std::invalid_argument naming what is wrong; the simulator's
// state is left as it was.
TEST(SimulatorStep, BadArgumentsAreRefused) {
  testing::DoubleIntegrator di;
  SimulationSettings st;
  Simulator sim(di, st);
  sim.start(1.0, Eigen::Vector2d(0.0, 1.0));
  EXPECT_NE(messageOf([&] { sim.step(Eigen::VectorXd::Zero(2), 2.0); }).find("2 inputs, expected 1"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { sim.step(Eigen::VectorXd::Zero(0), 2.0); }).find("0 inputs, expected 1"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { sim.step(Eigen::VectorXd::Zero(1), 1.0); }).find("t_stop"), std::string::npos);
  EXPECT_NE(messageOf([&] { sim.step(Eigen::VectorXd::Zero(1), 0.5); }).find("expected > time()"), std::string::npos);
  EXPECT_NE(messageOf([&] { sim.step(Eigen::VectorXd::Zero(1), NAN); }).find("t_stop"), std::string::npos);
  EXPECT_EQ(sim.time(), 1.0);
  EXPECT_EQ(sim.state(), Eigen::Vector2d(0.0, 1.0));
  EXPECT_NE(messageOf([&] { sim.start(0.0, Eigen::Vector3d::Zero()); }).find("x0 has 3 entries, expected 2"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { sim.start(0.0, Eigen::Vector2d(NAN, 0.0)); }).find("x0 is not finite"),
            std::string::npos);
  // still usable: u = 2 held over [1, 2] from p = 0, v = 1 gives p = 1 + 1 = 2, v = 3
  const StepResult r = sim.step(Eigen::VectorXd::Constant(1, 2.0), 2.0);
  EXPECT_EQ(r.kind, StepResult::Kind::Reached);
  EXPECT_NEAR(sim.state()[0], 2.0, 1e-12);
  EXPECT_NEAR(sim.state()[1], 3.0, 1e-12);
}

// A reset that returns a state of the wrong size, or not finite: a broken system, std::invalid_argument.
class BadReset : public BouncingBall {
 public:
  explicit BadReset(bool wrong_size) : BouncingBall(9.81, 0.5), wrong_size_(wrong_size) {}
  ResetResult reset(int, double, const ConstVecRef&) override {
    ResetResult r;
    r.x_plus = wrong_size_ ? Eigen::VectorXd::Zero(3) : Eigen::VectorXd::Constant(2, NAN);
    return r;
  }

 private:
  bool wrong_size_;
};

TEST(SimulatorStep, BadResetStateIsRefused) {
  for (const bool wrong_size : {true, false}) {
    BadReset ball(wrong_size);
    Simulator sim(ball, SimulationSettings{});
    sim.start(0.0, Eigen::Vector2d(1.0, 0.0));
    const std::string m = messageOf([&] { sim.step(Eigen::VectorXd(0), 5.0); });
    EXPECT_NE(m.find("HybridSystem::reset returned"), std::string::npos) << m;
    EXPECT_NE(m.find(wrong_size ? "returned 3 states" : "finite: no"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace rcbf::hybrid

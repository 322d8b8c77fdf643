// Zero-order hold: the input is sampled at t0 + kT, held exactly over each sample, and the state follows the
// analytic piecewise solution of a double integrator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "rcbf/hybrid/simulator.hpp"
#include "../common/hybrid_systems.hpp"

namespace rcbf::hybrid {
namespace {

using testing::DoubleIntegrator;

double law(double t) { return std::sin(7.0 * t) + 0.3 * std::cos(31.0 * t); }

struct SampleLog : Observer {
  std::vector<double> t, u;
  std::vector<Eigen::VectorXd> x;
  std::vector<int> events;
  void onSample(const Sample& s) override {
    EXPECT_EQ(s.index, static_cast<long>(t.size()));
    t.push_back(s.t);
    u.push_back(s.u[0]);
    x.push_back(s.x);
    events.push_back(s.events);
  }
};

TEST(HybridZoh, DoubleIntegratorPiecewiseExact) {
  DoubleIntegrator sys;
  const double T = 2.5e-3;  // 400 Hz, not the default, to check the setting is used
  double last_sample = NAN, last_u = NAN;
  long flow_calls = 0, violations = 0;
  FunctionController ctrl([&](double t, const Eigen::VectorXd&) -> Eigen::VectorXd {
    last_sample = t;
    last_u = law(t);
    return Eigen::VectorXd::Constant(1, last_u);
  });
  // Every flow evaluation must see the input of the current sample and lie inside its hold interval.
  sys.on_flow = [&](double t, double u) {
    ++flow_calls;
    if (u != last_u || t < last_sample - 1e-15 || t > last_sample + T + 1e-12) ++violations;
  };
  SimulationSettings st;
  st.t_final = 0.5;
  st.control_period = T;
  SampleLog log;
  const double t0 = 0.1;
  const Eigen::Vector2d x0(0.2, -1.0);
  const SimulationResult r = simulate(sys, t0, x0, ctrl, st, &log);
  ASSERT_EQ(r.reason, StopReason::FinalTime);
  EXPECT_EQ(violations, 0);
  EXPECT_GT(flow_calls, 0);
  ASSERT_EQ(log.t.size(), 160u);  // (0.5 - 0.1) / 2.5e-3
  // Samples exactly on the clock t0 + kT, inputs = law(t_k), state = exact recursion.
  Eigen::Vector2d x = x0;
  double max_err = 0.0;
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    EXPECT_NEAR(log.t[k], t0 + double(k) * T, 1e-15);
    EXPECT_EQ(log.u[k], law(log.t[k]));
    max_err = std::max(max_err, (log.x[k] - x).lpNorm<Eigen::Infinity>());
    const double h = (k + 1 < log.t.size() ? log.t[k + 1] : st.t_final) - log.t[k];
    x = Eigen::Vector2d(x[0] + x[1] * h + 0.5 * log.u[k] * h * h, x[1] + log.u[k] * h);
  }
  max_err = std::max(max_err, (r.x_end - x).lpNorm<Eigen::Infinity>());
  std::printf("[zoh] double integrator, 160 samples: max state error vs piecewise solution %.2e\n", max_err);
  EXPECT_LT(max_err, 1e-12);
}

// A final time off the clock: the last hold interval is cut at t_final.
TEST(HybridZoh, FinalTimeOffTheClock) {
  DoubleIntegrator sys;
  FunctionController ctrl([](double, const Eigen::VectorXd&) { return Eigen::VectorXd::Constant(1, 2.0); });
  SimulationSettings st;
  st.t_final = 0.0105;
  SampleLog log;
  const SimulationResult r = simulate(sys, 0.0, Eigen::Vector2d(0.0, 0.0), ctrl, st, &log);
  EXPECT_EQ(log.t.size(), 11u);
  EXPECT_DOUBLE_EQ(r.t_end, 0.0105);
  EXPECT_NEAR(r.x_end[0], 0.0105 * 0.0105, 1e-14);
  EXPECT_NEAR(r.x_end[1], 2.0 * 0.0105, 1e-14);
}

// A ball driven by a sampled vertical force: with sample_at_reset the clock restarts at every impact; without
// it the clock is untouched and the interrupted input is held until the next tick.
class PushedBall : public testing::BouncingBall {
 public:
  PushedBall() : BouncingBall(9.81, 0.9) {}
  int inputSize() const override { return 1; }
  void flow(double t, const ConstVecRef& x, const ConstVecRef& u, VecRef xd) override {
    BouncingBall::flow(t, x, u, xd);
    xd[1] += u[0];
  }
};

TEST(HybridZoh, ClockAfterReset) {
  PushedBall ball;
  FunctionController ctrl([](double t, const Eigen::VectorXd&) { return Eigen::VectorXd::Constant(1, -3.0 * t); });
  for (bool restart : {true, false}) {
    SimulationSettings st;
    st.t_final = 1.5;
    st.sample_at_reset = restart;
    SampleLog log;
    std::vector<double> events;
    struct E : Observer {
      SampleLog* s;
      std::vector<double>* ev;
      void onSample(const Sample& x) override { s->onSample(x); }
      void onEvent(const Event& e) override { ev->push_back(e.t); }
    } obs;
    obs.s = &log;
    obs.ev = &events;
    const SimulationResult r = simulate(ball, 0.0, Eigen::Vector2d(0.5, 0.0), ctrl, st, &obs);
    ASSERT_EQ(r.reason, StopReason::FinalTime);
    ASSERT_GE(events.size(), 2u);
    // Expected clock: anchored at 0 and (if restart) at every event.
    std::vector<double> expected;
    std::vector<int> expected_events;
    if (restart) {
      std::vector<double> bounds{0.0};
      bounds.insert(bounds.end(), events.begin(), events.end());
      bounds.push_back(st.t_final);
      for (std::size_t seg = 0; seg + 1 < bounds.size(); ++seg)
        for (long j = 0; bounds[seg] + double(j) * st.control_period < bounds[seg + 1]; ++j) {
          expected.push_back(bounds[seg] + double(j) * st.control_period);
          expected_events.push_back(static_cast<int>(seg));
        }
    } else {
      for (long j = 0; double(j) * st.control_period < st.t_final; ++j) {
        const double t = double(j) * st.control_period;
        expected.push_back(t);
        expected_events.push_back(
            static_cast<int>(std::count_if(events.begin(), events.end(), [t](double te) { return te < t; })));
      }
    }
    ASSERT_EQ(log.t.size(), expected.size()) << (restart ? "restart" : "fixed clock");
    for (std::size_t k = 0; k < expected.size(); ++k) {
      EXPECT_NEAR(log.t[k], expected[k], 1e-12) << "sample " << k;
      EXPECT_EQ(log.events[k], expected_events[k]) << "sample " << k;
    }
  }
}

}  // namespace
}  // namespace rcbf::hybrid

// Event location: analytic impact times of a bouncing ball, and a guard time of a nonlinear system against an
// independent RK4 + bisection reference.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "rcbf/hybrid/simulator.hpp"
#include "../common/hybrid_systems.hpp"

namespace rcbf::hybrid {
namespace {

using testing::BouncingBall;
using testing::DoublePendulum;

struct EventLog : Observer {
  std::vector<double> times, speeds;
  std::vector<Eigen::VectorXd> x_minus, x_plus;
  void onEvent(const Event& e) override {
    times.push_back(e.t);
    speeds.push_back(e.reset.diagnostic("impact_speed"));
    x_minus.push_back(e.x_minus);
    x_plus.push_back(e.reset.x_plus);
  }
};

// The two integrators: Dormand-Prince at the defaults, and CVODE Adams at a tolerance that holds at 1 kHz.
struct Integrator {
  const char* name;
  SimulationSettings settings;
};
std::vector<Integrator> integrators() {
  SimulationSettings cvode;
  cvode.method = Method::Adams;
  cvode.rtol = cvode.atol = 1e-13;
  return {{"dormand-prince", SimulationSettings{}}, {"cvode adams", cvode}};
}

double maxImpactError(const BouncingBall& ball, const EventLog& log, double t0, double h0) {
  double err = 0.0;
  for (std::size_t k = 0; k < log.times.size(); ++k)
    err = std::max(err, std::abs(log.times[k] - ball.impactTime(static_cast<int>(k), t0, h0)));
  return err;
}

// Ball from 1 m, e = 0.8: ten impacts at the analytic times to 1e-9 s, with the analytic impact speeds.
TEST(HybridEvents, BouncingBallImpactTimes) {
  for (auto [name, st] : integrators()) {
    SCOPED_TRACE(name);
    BouncingBall ball(9.81, 0.8);
    ZeroController zero(0);
    st.t_final = 10.0;
    st.max_events = 10;
    EventLog log;
    const SimulationResult r = simulate(ball, 0.0, Eigen::Vector2d(1.0, 0.0), zero, st, &log);
    ASSERT_EQ(r.reason, StopReason::MaxEvents);
    ASSERT_EQ(log.times.size(), 10u);
    const double err = maxImpactError(ball, log, 0.0, 1.0);
    std::printf("[events] %s, bouncing ball: max impact-time error %.2e s over 10 impacts, bracket %.1e s\n", name, err,
                r.max_event_bracket);
    EXPECT_LT(err, 1e-9);
    EXPECT_LE(r.max_event_bracket, st.event_tol);
    const double v1 = std::sqrt(2.0 * 9.81 * 1.0);
    for (std::size_t k = 0; k < log.times.size(); ++k) {
      EXPECT_NEAR(log.speeds[k], v1 * std::pow(0.8, double(k)), 1e-8) << "impact " << k;
      EXPECT_NEAR(log.x_minus[k][0], 0.0, 1e-9);  // at the guard
      EXPECT_DOUBLE_EQ(log.x_plus[k][1], -0.8 * log.x_minus[k][1]);
    }
    EXPECT_EQ(r.events, 10);
    EXPECT_DOUBLE_EQ(r.t_end, log.times.back());
  }
}

// Far from t = 0 CVODE's own root tolerance (100 eps (|t| + |h|) ~ 4e-9 s at t = 2e5 s) is wider than event_tol:
// the Illinois refinement on CVODE's dense output must bring the bracket down and keep the times exact.
TEST(HybridEvents, RefinementAtLargeTimes) {
  BouncingBall ball(9.81, 0.8);
  ZeroController zero(0);
  SimulationSettings st = integrators()[1].settings;
  st.event_tol = 1e-10;  // above the double spacing at 2e5 s (2.9e-11 s)
  const double t0 = 2e5;
  st.t_final = t0 + 3.0;
  st.max_events = 4;
  EventLog log;
  const SimulationResult r = simulate(ball, t0, Eigen::Vector2d(1.0, 0.0), zero, st, &log);
  ASSERT_EQ(r.reason, StopReason::MaxEvents);
  const double err = maxImpactError(ball, log, t0, 1.0);
  std::printf("[events] cvode adams, bouncing ball from t0 = 2e5 s: max impact-time error %.2e s, bracket %.1e s\n",
              err, r.max_event_bracket);
  EXPECT_LE(r.max_event_bracket, st.event_tol);
  EXPECT_GT(r.max_event_bracket, 0.0);
  EXPECT_LT(err, 1e-9);
}

// A double pendulum driven by a constant torque hits a wall at th1 = -0.2 rad: the event time agrees with an
// RK4 (h = 1e-4 s) + bisection reference to 1e-9 s, and so does the state at the event.
TEST(HybridEvents, GuardTimeMatchesBisectionReference) {
  for (auto [name, st] : integrators()) {
    SCOPED_TRACE(name);
    DoublePendulum pend;
    pend.with_wall = true;
    pend.wall = -0.2;
    pend.restitution = 0.5;
    const Eigen::Vector4d x0(0.6, -0.3, 0.0, 1.0);
    const Eigen::Vector2d u(1.5, -0.4);
    FunctionController hold([&](double, const Eigen::VectorXd&) -> Eigen::VectorXd { return u; });
    st.t_final = 2.0;
    st.max_events = 1;
    struct Obs : Observer {
      double t = NAN;
      Eigen::VectorXd xm;
      void onEvent(const Event& e) override {
        t = e.t;
        xm = e.x_minus;
      }
    } obs;
    const SimulationResult r = simulate(pend, 0.0, x0, hold, st, &obs);
    ASSERT_EQ(r.reason, StopReason::MaxEvents);
    Eigen::VectorXd x_ref;
    const double t_ref = testing::bisectGuardTime(pend, 0, 0.0, x0, u, 1e-4, 2.0, &x_ref);
    ASSERT_TRUE(std::isfinite(t_ref));
    std::printf("[events] %s, double pendulum wall: t = %.12f s, reference %.12f s, |dt| = %.2e s, |dx| = %.2e\n", name,
                obs.t, t_ref, std::abs(obs.t - t_ref), (obs.xm - x_ref).lpNorm<Eigen::Infinity>());
    EXPECT_GT(t_ref, 0.1);
    EXPECT_LT(std::abs(obs.t - t_ref), 1e-9);
    EXPECT_LT((obs.xm - x_ref).lpNorm<Eigen::Infinity>(), 1e-8);
  }
}

// Direction filter and guardEnabled agree: a guard on both directions that is enabled only while increasing
// gives the same events as an increasing-only guard.
class Swing : public testing::HarmonicOscillator {
 public:
  explicit Swing(GuardDirection d, bool filter) : HarmonicOscillator(3.0), dir_(d), filter_(filter) {}
  int guardCount() const override { return 1; }
  GuardDirection guardDirection(int) const override { return dir_; }
  void guards(double, const ConstVecRef& x, VecRef g) override { g[0] = x[0] - 0.1; }
  bool guardEnabled(int, double, const ConstVecRef& x) override { return !filter_ || x[1] > 0.0; }
  ResetResult reset(int, double, const ConstVecRef& xm) override { return ResetResult{xm, true, {}, {}}; }

 private:
  GuardDirection dir_;
  bool filter_;
};

TEST(HybridEvents, GuardEnabledFiltersCrossings) {
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = 5.0;
  auto times = [&](Swing sys) {
    struct T : Observer {
      std::vector<double> t;
      void onEvent(const Event& e) override { t.push_back(e.t); }
    } obs;
    simulate(sys, 0.0, Eigen::Vector2d(1.0, 0.0), zero, st, &obs);
    return obs.t;
  };
  const auto inc = times(Swing(GuardDirection::Increasing, false));
  const auto filtered = times(Swing(GuardDirection::Both, true));
  const auto both = times(Swing(GuardDirection::Both, false));
  ASSERT_EQ(inc.size(), filtered.size());
  EXPECT_GE(inc.size(), 2u);
  EXPECT_EQ(both.size(), inc.size() + inc.size() + 1);  // starts at x = 1 > 0.1: down-crossing first
  for (std::size_t k = 0; k < inc.size(); ++k) EXPECT_NEAR(inc[k], filtered[k], 1e-12);
  // analytic up-crossings of x = cos 3t at 0.1: 3t = 2 pi - acos(0.1) + 2 pi k
  for (std::size_t k = 0; k < inc.size(); ++k)
    EXPECT_NEAR(inc[k], (2.0 * M_PI * double(k + 1) - std::acos(0.1)) / 3.0, 1e-9);
}

}  // namespace
}  // namespace rcbf::hybrid

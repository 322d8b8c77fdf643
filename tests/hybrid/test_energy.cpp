// Energy bookkeeping on a double pendulum: conserved when passive, and changed by exactly the work of the
// held torques (W = sum_k u_k' (q_rel(t_k+1) - q_rel(t_k)), exact under a zero-order hold).
#include <gtest/gtest.h>

#include <cstdio>

#include "rcbf/hybrid/simulator.hpp"
#include "../common/hybrid_systems.hpp"

namespace rcbf::hybrid {
namespace {

using testing::DoublePendulum;

// Joint angles the torques act on: shoulder th1, elbow th2 - th1.
Eigen::Vector2d jointAngles(const Eigen::VectorXd& x) { return {x[0], x[1] - x[0]}; }

struct EnergyLog : Observer {
  const DoublePendulum* pend = nullptr;
  double max_drift = 0.0, e0 = NAN, work = 0.0;
  Eigen::Vector2d q_prev, u_prev;
  bool first = true;
  void onSample(const Sample& s) override {
    const double e = pend->energy(s.x);
    if (first)
      e0 = e;
    else
      work += u_prev.dot(jointAngles(s.x) - q_prev);
    max_drift = std::max(max_drift, std::abs(e - e0 - work));
    q_prev = jointAngles(s.x);
    u_prev = s.u;
    first = false;
  }
  void finish(const Eigen::VectorXd& x_end) {
    work += u_prev.dot(jointAngles(x_end) - q_prev);
    max_drift = std::max(max_drift, std::abs(pend->energy(x_end) - e0 - work));
  }
};

// Energy scale for relative errors: the peak kinetic + potential magnitude, T + |V| at the start.
double energyScale(const DoublePendulum& p, const Eigen::Vector4d& x0) {
  Eigen::Vector4d still = x0;
  still.tail<2>().setZero();
  return std::abs(p.energy(x0) - p.energy(still)) + std::abs(p.energy(still));
}

TEST(HybridEnergy, PassiveDoublePendulumConservesEnergy) {
  DoublePendulum pend;
  const Eigen::Vector4d x0(1.2, -0.4, 0.5, 2.0);  // large, chaotic swing
  ZeroController zero(2);
  EnergyLog log;
  log.pend = &pend;
  SimulationSettings st;  // defaults, t_final = 1 s
  const SimulationResult r = simulate(pend, 0.0, x0, zero, st, &log);
  ASSERT_EQ(r.reason, StopReason::FinalTime);
  log.finish(r.x_end);
  const double rel = log.max_drift / energyScale(pend, x0);
  std::printf("[energy] passive double pendulum 1 s: max |E - E0| / scale = %.2e, %.1f RHS/sample\n", rel,
              double(r.rhs_evaluations) / double(r.samples));
  EXPECT_LT(rel, 1e-8);
  EXPECT_DOUBLE_EQ(log.work, 0.0);
}

TEST(HybridEnergy, TorqueWorkEqualsEnergyChange) {
  DoublePendulum pend;
  const Eigen::Vector4d x0(0.3, 0.2, -0.5, 1.0);
  // A state feedback torque (sampled, held): pumps energy in and out.
  FunctionController ctrl([](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return Eigen::Vector2d(4.0 * std::sin(5.0 * t) - 2.0 * x[2], 1.5 * std::cos(3.0 * t) + 0.5 * x[3]);
  });
  EnergyLog log;
  log.pend = &pend;
  SimulationSettings st;
  const SimulationResult r = simulate(pend, 0.0, x0, ctrl, st, &log);
  ASSERT_EQ(r.reason, StopReason::FinalTime);
  log.finish(r.x_end);
  const double scale = energyScale(pend, x0);
  const double change = pend.energy(r.x_end) - log.e0;
  std::printf("[energy] driven double pendulum 1 s: dE = %.6f J, work = %.6f J, max |dE - W| / scale = %.2e\n", change,
              log.work, log.max_drift / scale);
  EXPECT_GT(std::abs(log.work), 0.1 * scale);  // the torque does real work
  EXPECT_LT(log.max_drift / scale, 1e-8);
}

}  // namespace
}  // namespace rcbf::hybrid

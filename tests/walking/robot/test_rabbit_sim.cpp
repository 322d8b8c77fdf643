// RABBIT as a hybrid system in the simulator: energy of the pinned stance (passive, and with torque = work),
// the guard time against an independent RK4 + bisection reference, the impact reset, and the CSV logs.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../../common/hybrid_systems.hpp"
#include "rcbf/hybrid/simulator.hpp"
#include "rcbf/walking/robot/rabbit_system.hpp"

namespace {

using namespace rcbf;
using namespace rcbf::walking;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(std::string(RCBF_SOURCE_DIR) + "/models/rabbit.yaml");
  return r;
}

// Late in a step: swing foot 2.7 cm up, level with the hip (0.24 m ahead of the stance foot), knee straightening.
Vec10 lateSwingState() {
  Vec10 x;
  x << 0.25, -0.45, 0.0, 0.8, 0.05, -0.8, 0.8, 0.0, -2.0, -0.2;
  return x;
}

// Energy bookkeeping at every sample: E(t_k) - E(0) - W(t_k), W = sum_j u_j' (qa(t_j+1) - qa(t_j)), qa the four
// actuated joints (B = [I4; 0]); exact under a zero-order hold.
struct EnergyAudit : hybrid::Observer {
  RabbitWorkspace ws{rabbit()};
  double e0 = 0.0, work = 0.0, max_residual = 0.0;
  Vec4 qa_prev, u_prev;
  bool first = true;
  void onSample(const hybrid::Sample& s) override { add(s.x, &s.u); }
  void add(const Eigen::VectorXd& xv, const Eigen::VectorXd* u) {
    const Vec10 x = xv;
    const double e = totalEnergy(rabbit(), ws, x);
    if (first)
      e0 = e;
    else
      work += u_prev.dot(x.head<4>() - qa_prev);
    max_residual = std::max(max_residual, std::abs(e - e0 - work));
    qa_prev = x.head<4>();
    if (u) u_prev = *u;
    first = false;
  }
};

TEST(RabbitSim, PassiveStanceConservesEnergy) {
  RabbitSystem sys(rabbit(), {{}, {}, /*impacts=*/false, {}});
  hybrid::ZeroController zero(kNu);
  EnergyAudit audit;
  hybrid::SimulationSettings st;  // defaults: 1 s at 1 kHz
  const hybrid::SimulationResult r = hybrid::simulate(sys, 0.0, lateSwingState(), zero, st, &audit);
  ASSERT_EQ(r.reason, hybrid::StopReason::FinalTime);
  audit.add(r.x_end, nullptr);
  const double rel = audit.max_residual / std::abs(audit.e0);
  std::printf("[rabbit] passive pinned stance 1 s: max |E - E0| / |E0| = %.2e (E0 = %.3f J), %.2f RHS/sample\n", rel,
              audit.e0, double(r.rhs_evaluations) / double(r.samples));
  EXPECT_LT(rel, 1e-8);
  // the robot does move: it falls through a large angle
  EXPECT_GT((r.x_end.head<5>() - lateSwingState().head<5>()).norm(), 0.5);
}

TEST(RabbitSim, TorqueWorkEqualsEnergyChange) {
  RabbitSystem sys(rabbit(), {{}, {}, /*impacts=*/false, {}});
  // PD about a posture plus a sinusoid, sampled at 1 kHz.
  Vec4 q_ref(0.2, -0.3, 0.1, 0.4);
  hybrid::FunctionController ctrl([&](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd {
    Vec4 u = 150.0 * (q_ref - x.head<4>()) - 10.0 * x.segment<4>(5);
    u[0] += 20.0 * std::sin(9.0 * t);
    return u.cwiseMax(-150.0).cwiseMin(150.0);
  });
  EnergyAudit audit;
  hybrid::SimulationSettings st;
  const hybrid::SimulationResult r = hybrid::simulate(sys, 0.0, lateSwingState(), ctrl, st, &audit);
  ASSERT_EQ(r.reason, hybrid::StopReason::FinalTime);
  audit.add(r.x_end, nullptr);
  const double rel = audit.max_residual / std::abs(audit.e0);
  std::printf("[rabbit] torque-driven stance 1 s: work %.4f J, max |dE - W| / |E0| = %.2e\n", audit.work, rel);
  EXPECT_GT(std::abs(audit.work), 1.0);
  EXPECT_LT(rel, 1e-8);
}

struct ImpactLog : hybrid::Observer {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> x_minus;
  std::vector<hybrid::ResetResult> resets;
  void onEvent(const hybrid::Event& e) override {
    t.push_back(e.t);
    x_minus.push_back(e.x_minus);
    resets.push_back(e.reset);
  }
};

// The touchdown time agrees with RK4 (h = 1e-4 s) + bisection to 1e-9 s, for both integrators; the reset is
// impactMap's, and after relabelling the new swing foot (the old stance foot) is one step behind, on the ground.
TEST(RabbitSim, GuardTimeMatchesBisectionAndResetIsTheImpactMap) {
  const Vec4 u(5.0, -3.0, 2.0, -4.0);  // held constant torques
  RabbitSystem ref_sys(rabbit());
  Eigen::VectorXd x_ref;
  const double t_ref = hybrid::testing::bisectGuardTime(ref_sys, 0, 0.0, lateSwingState(), u, 1e-4, 1.0, &x_ref);
  ASSERT_TRUE(std::isfinite(t_ref));
  RabbitWorkspace ws(rabbit());
  ASSERT_TRUE(guardArmed(rabbit(), ws, Vec10(x_ref)));
  for (hybrid::Method method : {hybrid::Method::DormandPrince, hybrid::Method::Adams}) {
    RabbitSystem sys(rabbit());
    hybrid::FunctionController hold([&](double, const Eigen::VectorXd&) -> Eigen::VectorXd { return u; });
    hybrid::SimulationSettings st;
    st.method = method;
    if (method == hybrid::Method::Adams) st.rtol = st.atol = 1e-13;
    st.max_events = 1;
    ImpactLog log;
    const hybrid::SimulationResult r = hybrid::simulate(sys, 0.0, lateSwingState(), hold, st, &log);
    ASSERT_EQ(r.reason, hybrid::StopReason::MaxEvents) << r.message;
    ASSERT_EQ(log.t.size(), 1u);
    std::printf("[rabbit] %s touchdown t = %.12f s, reference %.12f s, |dt| = %.2e s, |dx-| = %.2e\n",
                method == hybrid::Method::Adams ? "cvode adams" : "dormand-prince", log.t[0], t_ref,
                std::abs(log.t[0] - t_ref), (log.x_minus[0] - x_ref).lpNorm<Eigen::Infinity>());
    EXPECT_LT(std::abs(log.t[0] - t_ref), 1e-9);
    const hybrid::ResetResult& reset = log.resets[0];
    const ImpactResult imp = impactMap(rabbit(), ws, Vec10(log.x_minus[0]));
    EXPECT_TRUE(reset.valid) << reset.reason;
    EXPECT_EQ(Vec10(reset.x_plus), imp.x_plus);
    EXPECT_EQ(reset.diagnostic("step_length"), imp.step_length);
    EXPECT_EQ(reset.diagnostic("impulse_N"), imp.impulse[1]);
    const SwingFoot after = swingFoot(rabbit(), ws, Vec10(reset.x_plus));
    EXPECT_NEAR(after.p.x(), -imp.step_length, 1e-12);
    EXPECT_NEAR(after.p.y(), 0.0, 1e-9);  // the guard was met to event_tol
    EXPECT_GE(after.v.y(), 0.0);          // the old stance foot lifts off
    EXPECT_EQ(r.x_end, reset.x_plus);
  }
}

// With a friction coefficient of 0 the same touchdown is outside the cone: the run stops, at x-, with the reason.
TEST(RabbitSim, InvalidImpactStopsTheRun) {
  RabbitSystemSettings settings;
  settings.impact.friction = 0.0;
  RabbitSystem sys(rabbit(), settings);
  hybrid::ZeroController zero(kNu);
  hybrid::SimulationSettings st;
  const hybrid::SimulationResult r = hybrid::simulate(sys, 0.0, lateSwingState(), zero, st);
  ASSERT_EQ(r.reason, hybrid::StopReason::InvalidReset);
  EXPECT_NE(r.message.find("friction"), std::string::npos) << r.message;
  EXPECT_EQ(r.events, 0);
  RabbitWorkspace ws(rabbit());
  EXPECT_NEAR(swingFootHeight(rabbit(), ws, r.x_end.head<5>()), 0.0, 1e-9);
}

std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// The logs: every sample with the columns, N and F recomputed from the logged state and torque, the
// swing foot, the stance foot moving by the step length at the impact; one impact row.
TEST(RabbitSim, LoggerWritesSamplesAndImpacts) {
  const std::string dir = RCBF_BINARY_DIR;
  const std::string samples = dir + "/test_rabbit_sim_samples.csv", impacts = dir + "/test_rabbit_sim_impacts.csv";
  RabbitSystem sys(rabbit());
  hybrid::FunctionController ctrl([](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd {
    return Vec4(10.0 * std::sin(20.0 * t), -5.0, 3.0 * x[0], 1.0);
  });
  hybrid::SimulationSettings st;
  st.t_final = 0.2;
  hybrid::SimulationResult r;
  {
    RabbitLogger logger(rabbit(), samples, impacts, 1.5);
    r = hybrid::simulate(sys, 0.0, lateSwingState(), ctrl, st, &logger);
  }
  ASSERT_EQ(r.reason, hybrid::StopReason::FinalTime);
  ASSERT_EQ(r.events, 1);
  const auto rows = readCsv(samples);
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(r.samples) + 1);
  const std::vector<std::string> header{"t",    "step", "q31",  "q32",  "q41",     "q42",     "q1",
                                        "dq31", "dq32", "dq41", "dq42", "dq1",     "u1",      "u2",
                                        "u3",   "u4",   "N",    "F",    "swing_x", "swing_z", "stance_x"};
  EXPECT_EQ(rows[0], header);
  const auto irows = readCsv(impacts);
  ASSERT_EQ(irows.size(), 2u);
  EXPECT_EQ(irows[0], rabbitImpactColumns());
  const double step_length = std::stod(irows[1][2]);
  EXPECT_EQ(irows[1][7], "1");
  EXPECT_GT(step_length, 0.05);
  RabbitWorkspace ws(rabbit());
  int steps_seen = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].size(), header.size());
    Vec10 x;
    Vec4 u;
    for (int i = 0; i < 10; ++i) x[i] = std::stod(rows[k][2 + i]);
    for (int i = 0; i < 4; ++i) u[i] = std::stod(rows[k][12 + i]);
    const Vec2 lambda = groundReactionForce(rabbit(), ws, x, u);
    EXPECT_EQ(std::stod(rows[k][16]), lambda[1]);  // N, exact round trip
    EXPECT_EQ(std::stod(rows[k][17]), lambda[0]);  // F
    EXPECT_EQ(std::stod(rows[k][19]), swingFootHeight(rabbit(), ws, x.head<5>()));
    const int step = std::stoi(rows[k][1]);
    steps_seen = std::max(steps_seen, step);
    EXPECT_DOUBLE_EQ(std::stod(rows[k][20]), step == 0 ? 1.5 : 1.5 + step_length);
  }
  EXPECT_EQ(steps_seen, 1);
  EXPECT_EQ(std::stod(irows[1][6]), 1.5 + step_length);
}

}  // namespace

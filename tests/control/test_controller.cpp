// Controller behaviour: infeasible QPs and the fallback chain, torque limits always hold, bad input, and no heap
// allocation in compute() beyond what the QP solver itself does.
#include "../common/allocation_counter.hpp"
#include "random_terms.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/qp/validate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rcbf::control {
namespace {

using testing::randomDims;
using testing::randomTerms;

ControllerSettings boxed(Mode mode, double umax) {
  ControllerSettings s;
  s.mode = mode;
  s.eps = 0.3;
  s.barriers.assign(2, BarrierSettings{BarrierKind::Exponential, 1.0, 1e-9});
  s.u_min = Eigen::VectorXd::Constant(3, -umax);
  s.u_max = Eigen::VectorXd::Constant(3, umax);
  return s;
}

// Terms whose barrier 0 demands h' >= 10 + ... with |u| <= 1 and |Lgh| = 1: impossible.
AffineTerms conflicting(const Dimensions& d, std::mt19937& rng) {
  AffineTerms t = randomTerms(d, rng);
  t.h(0) = 0.5;
  t.Lfh(0) = -50.0;
  t.Lgh.row(0).setZero();
  t.Lgh(0, 0) = 1.0;
  return t;
}

TEST(Controller, InfeasibleQpFallsBackToLeastViolationWithHardInputBounds) {
  std::mt19937 rng(31);
  const Dimensions d = randomDims();
  for (Mode mode : {Mode::Nominal, Mode::Robust}) {
    for (bool viol : {true, false}) {
      ControllerSettings s = boxed(mode, 1.0);
      s.viol = viol;
      Controller c(d, s, UncertaintyBounds::zero(d));
      for (int trial = 0; trial < 20; ++trial) {
        const ControlResult& r = c.compute(conflicting(d, rng));
        EXPECT_NE(r.status, qp::Status::Solved);
        EXPECT_EQ(r.fallback, Fallback::SlackQp);
        ASSERT_TRUE(r.u.allFinite());
        EXPECT_LE(r.u.cwiseAbs().maxCoeff(), 1.0);
        EXPECT_GE(r.input_margin.minCoeff(), 0.0);
        // Least violation of barrier 0: push u_0 to its limit (h' = -50 + u_0 is as large as possible).
        EXPECT_NEAR(r.u(0), 1.0, 1e-6);
        EXPECT_GT(r.fallback_slack(0), 0.0);
        EXPECT_LT(r.barrier_margin(0), 0.0);  // reported, not hidden
      }
    }
  }
}

TEST(Controller, SaturationWhenTheSolverFails) {
  std::mt19937 rng(32);
  const Dimensions d = randomDims();
  ControllerSettings s = boxed(Mode::Nominal, 1.0);
  s.qp.max_iterations = 1;  // neither QP can finish: the last resort is u = clamp(u*)
  Controller c(d, s);
  int saturated = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const AffineTerms t = conflicting(d, rng);
    const ControlResult& r = c.compute(t);
    ASSERT_TRUE(r.u.allFinite());
    EXPECT_LE(r.u.cwiseAbs().maxCoeff(), 1.0);
    if (r.fallback == Fallback::Saturation) {
      ++saturated;
      EXPECT_LE((r.u - r.u_star.cwiseMax(s.u_min).cwiseMin(s.u_max)).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LE((t.LgLfy * (r.u - r.u_star) - r.mu).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
  EXPECT_GT(saturated, 0);
}

TEST(Controller, BadInputGivesClearErrors) {
  const Dimensions d = randomDims();
  ControllerSettings s = boxed(Mode::Nominal, 1.0);
  auto throwsWith = [](auto&& f, const std::string& needle) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      return;
    }
    ADD_FAILURE() << "no std::invalid_argument for " << needle;
  };
  for (double eps : {0.0, 1.0, -0.1, 1.5, std::nan("")}) {
    ControllerSettings b = s;
    b.eps = eps;
    throwsWith([&] { Controller c(d, b); }, "eps");
  }
  throwsWith([&] { Controller c(Dimensions{6, 3, 2, 2, 3}, s); }, "n_inputs");
  throwsWith([&] { Controller c(Dimensions{6, 0, 0, 0, 0}, s); }, "n_outputs");
  {
    ControllerSettings b = s;
    b.u_min = Eigen::VectorXd::Constant(2, -1.0);
    throwsWith([&] { Controller c(d, b); }, "u_min");
    b = s;
    b.u_min(1) = 2.0;
    throwsWith([&] { Controller c(d, b); }, "u_min[1]");
    b = s;
    b.barriers.resize(1);
    throwsWith([&] { Controller c(d, b); }, "barriers");
    b = s;
    b.barriers[1].gamma = -1.0;
    throwsWith([&] { Controller c(d, b); }, "barriers[1].gamma");
    b = s;
    b.p = 0.0;
    throwsWith([&] { Controller c(d, b); }, "ControllerSettings.p");
    UncertaintyBounds ub = UncertaintyBounds::zero(d);
    ub.barrier_delta1(1) = -0.1;
    throwsWith([&] { Controller c(d, s, ub); }, "barrier_delta1[1]");
    ub = UncertaintyBounds::zero(d);
    ub.constraint_delta2.resize(1);
    throwsWith([&] { Controller c(d, s, ub); }, "constraint_delta2");
  }
  Controller c(d, s);
  std::mt19937 rng(1);
  AffineTerms t = randomTerms(d, rng);
  AffineTerms bad = t;
  bad.Lf2y(1) = std::nan("");
  throwsWith([&] { c.compute(bad); }, "Lf2y");
  bad = t;
  bad.Lgh.resize(2, 2);
  throwsWith([&] { c.compute(bad); }, "Lgh");
  bad = t;
  bad.h(0) = std::numeric_limits<double>::infinity();
  throwsWith([&] { c.compute(bad); }, "AffineTerms.h");
  // A singular decoupling matrix is a runtime error naming it.
  bad = t;
  bad.LgLfy.setZero();
  EXPECT_THROW(c.compute(bad), std::runtime_error);
  // After errors the controller still works.
  EXPECT_TRUE(c.compute(t).u.allFinite());
}

TEST(Controller, ComputeDoesNotAllocate) {
  std::mt19937 rng(41);
  const Dimensions d = randomDims(4, 2, 3);
  for (Mode mode : {Mode::Nominal, Mode::Robust}) {
    for (bool viol : {true, false}) {
      ControllerSettings s;
      s.mode = mode;
      s.viol = viol;
      s.u_min = Eigen::VectorXd::Constant(4, -50.0);
      s.u_max = Eigen::VectorXd::Constant(4, 50.0);
      UncertaintyBounds b = UncertaintyBounds::zero(d);
      b.delta_H_max = 0.1;
      b.barrier_delta1.setConstant(0.1);
      Controller c(d, s, b);
      std::vector<AffineTerms> terms;
      for (int i = 0; i < 50; ++i) terms.push_back(randomTerms(d, rng));
      terms.push_back(conflicting(d, rng));  // include a fallback step
      c.compute(terms[0]);  // first call may size the solver's internals
      c.compute(terms.back());
      long solves = 0;
      const long a0 = rcbf::testing::heapAllocations();
      for (const AffineTerms& t : terms) solves += c.compute(t).fallback == Fallback::None ? 1 : 2;
      const long controller_allocs = rcbf::testing::heapAllocations() - a0;
      // rcbf::qp::Solver::solve validates its input first; whatever that allocates is the qp layer's, not ours.
      const long a1 = rcbf::testing::heapAllocations();
      qp::validate(c.lastProblem());
      const long per_solve = rcbf::testing::heapAllocations() - a1;
      EXPECT_LE(controller_allocs, per_solve * solves) << "mode " << static_cast<int>(mode) << " viol=" << viol;
      if (per_solve > 0) std::printf("note: qp::validate allocates %ld times per solve\n", per_solve);
      // The counter itself works:
      const long a2 = rcbf::testing::heapAllocations();
      Eigen::VectorXd probe(100);
      EXPECT_GT(rcbf::testing::heapAllocations() - a2, 0);
      EXPECT_EQ(probe.size(), 100);
    }
  }
}

}  // namespace
}  // namespace rcbf::control

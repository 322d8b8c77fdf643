// The QP formulations against each other: VIOL (48) vs (18), robust (59) with zero bounds vs nominal,
// and the point-wise guarantee of the robust rows (57-58) on a true model inside the bounds.
#include "random_terms.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/reference/alglib/qp.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rcbf::control {
namespace {

using testing::perturbedTerms;
using testing::randomDims;
using testing::randomTerms;

ControllerSettings baseSettings(Mode mode, bool viol, BarrierKind kind) {
  ControllerSettings s;
  s.mode = mode;
  s.viol = viol;
  s.eps = 0.3;
  s.p = 50.0;
  s.p1 = 20.0;
  s.p2 = 30.0;
  s.barriers.assign(2, BarrierSettings{kind, 2.0, 1e-9});
  s.u_min = Eigen::VectorXd::Constant(3, -20.0);
  s.u_max = Eigen::VectorXd::Constant(3, 20.0);
  return s;
}

TEST(QpForms, ViolEqualsCbfClfQpOnRandomStates) {
  std::mt19937 rng(7);
  const Dimensions d = randomDims();
  for (BarrierKind kind : {BarrierKind::Exponential, BarrierKind::Reciprocal}) {
    Controller viol(d, baseSettings(Mode::Nominal, true, kind));
    Controller subst(d, baseSettings(Mode::Nominal, false, kind));
    int active_barrier_steps = 0, infeasible = 0;
    for (int trial = 0; trial < 200; ++trial) {
      const AffineTerms t = randomTerms(d, rng, 2.0);
      const ControlResult& a = viol.compute(t);
      const ControlResult& b = subst.compute(t);
      ASSERT_EQ(a.fallback, b.fallback) << trial;
      if (a.fallback != Fallback::None) {  // both QPs infeasible on this random draw
        ++infeasible;
        continue;
      }
      EXPECT_LE((a.u - b.u).cwiseAbs().maxCoeff(), 1e-9) << trial;
      EXPECT_LE((a.mu - b.mu).cwiseAbs().maxCoeff(), 1e-9) << trial;
      EXPECT_NEAR(a.d(0), b.d(0), 1e-9);
      if (a.barrier_margin.minCoeff() < 1e-8) ++active_barrier_steps;
    }
    EXPECT_GT(active_barrier_steps, 20) << "the test must exercise active barrier rows";
    EXPECT_LT(infeasible, 20);
  }
}

// The robust QP (59) in substituted form, solved by rcbf::qp and by ALGLIB's interior point method.
TEST(QpForms, RobustQpMatchesAlglib) {
  std::mt19937 rng(11);
  const Dimensions d = randomDims();
  Controller c(d, baseSettings(Mode::Robust, false, BarrierKind::Exponential));
  UncertaintyBounds b = UncertaintyBounds::zero(d);
  b.delta_H_max = 0.3;
  b.delta_G_max = 0.2;
  b.barrier_delta1.setConstant(0.2);
  b.barrier_delta2.setConstant(0.1);
  b.constraint_delta1.setConstant(0.1);
  b.constraint_delta2.setConstant(0.1);
  c.setBounds(b);
  for (int trial = 0; trial < 50; ++trial) {
    const AffineTerms t = randomTerms(d, rng, 2.0);
    const ControlResult& r = c.compute(t);
    if (r.fallback != Fallback::None) continue;
    reference::AlglibSettings as;
    as.method = reference::AlglibMethod::DenseIpm;  // BLEIC reports some of these feasible QPs as infeasible
    const qp::Result ref = reference::solveAlglib(c.lastProblem(), as);
    ASSERT_EQ(ref.status, qp::Status::Solved);
    EXPECT_LE((ref.x.head(3) - r.mu).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + r.mu.norm())) << trial;
  }
}

TEST(QpForms, RobustWithZeroBoundsEqualsNominal) {
  std::mt19937 rng(3);
  const Dimensions d = randomDims();
  for (bool viol : {true, false}) {
    ControllerSettings ns = baseSettings(Mode::Nominal, viol, BarrierKind::Reciprocal);
    ns.p = ns.p1 + ns.p2;  // with dG = 0 the two robust CLF rows share one slack value: p1 d1^2 + p2 d2^2 = (p1+p2) d^2
    Controller nominal(d, ns);
    Controller robust(d, baseSettings(Mode::Robust, viol, BarrierKind::Reciprocal), UncertaintyBounds::zero(d));
    Controller robust_clf(d, baseSettings(Mode::RobustClf, viol, BarrierKind::Reciprocal), UncertaintyBounds::zero(d));
    for (int trial = 0; trial < 200; ++trial) {
      const AffineTerms t = randomTerms(d, rng, 2.0);
      const Eigen::VectorXd u0 = nominal.compute(t).u;
      EXPECT_LE((robust.compute(t).u - u0).cwiseAbs().maxCoeff(), 1e-9) << trial;
      EXPECT_LE((robust_clf.compute(t).u - u0).cwiseAbs().maxCoeff(), 1e-9) << trial;
    }
  }
}

// eqs. (49-58): if the true model's deviation at x is inside the bounds, the robust u satisfies the TRUE barrier
// condition and the TRUE constraint rows, which the nominal u in general does not.
TEST(QpForms, RobustRowsHoldOnTheTrueModel) {
  std::mt19937 rng(5);
  const Dimensions d = randomDims();
  int nominal_violations = 0, checked = 0;
  for (BarrierKind kind : {BarrierKind::Exponential, BarrierKind::Reciprocal}) {
    const ControllerSettings rs = baseSettings(Mode::Robust, true, kind);
    Controller nominal(d, baseSettings(Mode::Nominal, true, kind));
    for (int trial = 0; trial < 200; ++trial) {
      const AffineTerms t = randomTerms(d, rng, 2.0);
      const AffineTerms tt = perturbedTerms(t, rng, 0.1, 0.3);
      const PointUncertainty pu = pointUncertainty(t, tt, d, rs.u_min, rs.u_max);
      UncertaintyBounds b = UncertaintyBounds::zero(d);
      b.barrier_delta1 = pu.barrier_delta1;
      b.barrier_delta2 = pu.barrier_delta2;
      b.constraint_delta1 = pu.constraint_delta1;
      b.constraint_delta2 = pu.constraint_delta2;
      Controller robust(d, rs, b);
      auto trueRowsViolation = [&](const Eigen::VectorXd& u) {
        double worst = -1e300;
        for (int j = 0; j < d.n_barriers; ++j) {
          const double hdot = tt.Lfh(j) + tt.Lgh.row(j).dot(u);
          const double gamma = rs.barriers[j].gamma;
          // exponential: h' >= -gamma h;  reciprocal: B' = -h'/h^2 <= gamma h  <=>  h' >= -gamma h^3
          const double need = kind == BarrierKind::Exponential ? -gamma * tt.h(j) : -gamma * std::pow(tt.h(j), 3);
          worst = std::max(worst, need - hdot);
        }
        worst = std::max(worst, (tt.Acu * u - tt.bcu).maxCoeff());
        return worst;
      };
      const ControlResult& r = robust.compute(t);
      if (r.fallback != Fallback::None) continue;  // robust rows infeasible within the input box: nothing claimed
      ++checked;
      EXPECT_LE(trueRowsViolation(r.u), 1e-8) << trial;
      if (trueRowsViolation(nominal.compute(t).u) > 1e-6) ++nominal_violations;
    }
  }
  EXPECT_GT(checked, 250);
  EXPECT_GT(nominal_violations, 10) << "the nominal QP should violate some true rows";
}

}  // namespace
}  // namespace rcbf::control

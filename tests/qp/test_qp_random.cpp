// >= 10 000 seeded random feasible QPs built from a known solution: KKT from the raw data, x against the
// constructed x*, and x against ALGLIB on a subset.
#include "qp_testing.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/reference/alglib/qp.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <iostream>

namespace rcbf::qp {
namespace {

using testing::Constructed;
using testing::kkt;
using testing::randomKkt;

double relDiff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(QpRandom, TenThousandConstructedProblems) {
  constexpr int kProblems = 10000;
  constexpr int kAlglibEvery = 2;  // ALGLIB reference on every 2nd problem (about 1.5 ms each)
  Lcg rng(20261213);
  Solver solver;
  int solved = 0, compared = 0, degenerate = 0, with_eq = 0, with_bounds = 0, hard = 0;
  int agree = 0;
  double worst_kkt = 0, worst_star = 0, worst_alglib = 0, worst_disagree = 0;
  for (int t = 0; t < kProblems; ++t) {
    const int n = rng.integer(1, 30), m = rng.integer(0, 60);
    const Constructed c = randomKkt(rng, n, m);
    const Result& r = solver.solve(c.P);
    ASSERT_EQ(r.status, Status::Solved) << "problem " << t << " n " << n << " m " << m << " cond " << c.cond;
    ++solved;
    degenerate += c.strongly_active + c.weakly_active > n;
    with_eq += c.P.p() > 0;
    with_bounds += c.P.lb.size() > 0;
    hard += c.cond > 1e6;
    ASSERT_TRUE(r.x.allFinite()) << "problem " << t << " n " << n << " m " << m << " cond " << c.cond;
    const auto k = kkt(c.P, r);
    EXPECT_LT(k.worst(), 1e-9) << "problem " << t << ": " << k.str() << " cond " << c.cond;
    worst_kkt = std::max(worst_kkt, k.worst());
    // x* is exact up to the rounding of the data: error ~ eps * cond.
    const double star = relDiff(r.x, c.x_star);
    EXPECT_LT(star, 1e-6) << "problem " << t << " cond " << c.cond;
    worst_star = std::max(worst_star, star);
    if (t % kAlglibEvery == 0) {
      const Result a = reference::solveAlglib(c.P);
      ASSERT_EQ(a.status, Status::Solved) << "ALGLIB, problem " << t;
      const double diff = relDiff(r.x, a.x);
      ++compared;
      if (diff <= 1e-6) {
        ++agree;
        worst_alglib = std::max(worst_alglib, diff);
      } else {
        // ALGLIB's interior point stops short on degenerate / ill-conditioned problems: the known solution x*
        // decides. Ours must be the closer one, by far, and ALGLIB must not reach a lower objective while feasible.
        EXPECT_LT(100.0 * star, relDiff(a.x, c.x_star)) << "problem " << t << " differs from ALGLIB by " << diff;
        if (kkt(c.P, a).primal < 1e-9) {
          EXPECT_LE(r.objective, a.objective + 1e-9 * (1.0 + std::abs(a.objective))) << t;
        }
        worst_disagree = std::max(worst_disagree, diff);
      }
    }
  }
  std::cout << "[ qp ] " << solved << " solved (" << degenerate << " degenerate vertices, " << with_eq
            << " with equalities, " << with_bounds << " with bounds, " << hard << " with cond(H) > 1e6); worst KKT "
            << worst_kkt << ", worst |x - x*| " << worst_star << "; ALGLIB on " << compared << ", worst |x - x_alglib| "
            << worst_alglib << " on the " << agree << " within 1e-6; the others (ALGLIB short of KKT) up to "
            << worst_disagree << "\n";
  // ALGLIB's dense IPM reaches 1e-6 on about 90 % of these problems (measured); a drop means a regression.
  EXPECT_GE(agree, 0.85 * compared);
}

// The same construction with three more seeds, ours only (no ALGLIB): 30 000 problems more, KKT from the raw
// data and the known x* on every one.
TEST(QpRandom, ThreeMoreSeeds) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    Lcg rng(seed);
    Solver solver;
    double worst_kkt = 0, worst_star = 0;
    for (int t = 0; t < 10000; ++t) {
      const int n = rng.integer(1, 30), m = rng.integer(0, 60);
      const Constructed c = randomKkt(rng, n, m);
      const Result& r = solver.solve(c.P);
      ASSERT_EQ(r.status, Status::Solved) << "seed " << seed << " problem " << t << " n " << n << " m " << m;
      const auto k = kkt(c.P, r);
      EXPECT_LT(k.worst(), 1e-9) << "seed " << seed << " problem " << t << ": " << k.str() << " cond " << c.cond;
      const double star = relDiff(r.x, c.x_star);
      EXPECT_LT(star, 1e-6) << "seed " << seed << " problem " << t << " cond " << c.cond;
      worst_kkt = std::max(worst_kkt, k.worst());
      worst_star = std::max(worst_star, star);
    }
    std::cout << "[ qp ] seed " << seed << ": 10000 solved, worst KKT " << worst_kkt << ", worst |x - x*| "
              << worst_star << "\n";
  }
}

}  // namespace
}  // namespace rcbf::qp

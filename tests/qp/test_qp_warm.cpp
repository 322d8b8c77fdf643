// Warm start on a perturbed sequence, and no heap allocation in solve() after setup().
#include "../common/allocation_counter.hpp"
#include "qp_testing.hpp"
#include "rcbf/qp/solver.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

namespace rcbf::qp {
namespace {

TEST(QpWarm, SameSolutionFewerIterationsOnPerturbedSequence) {
  Lcg rng(11);
  int total_cold = 0, total_warm = 0;
  for (int seq = 0; seq < 50; ++seq) {
    const int n = rng.integer(4, 15), m = rng.integer(5, 40);
    testing::Constructed c = testing::randomKkt(rng, n, m, 4.0);
    Problem P = c.P;
    Solver warm, cold;
    warm.setup(n, P.p(), m, P.lb.size() > 0);
    Settings no_warm;
    no_warm.warm_start = false;
    for (int step = 0; step < 20; ++step) {
      for (int i = 0; i < n; ++i) P.g[i] = c.P.g[i] + 0.01 * step * std::sin(1.0 + i + seq);  // slow drift
      const Result rw = warm.solve(P);
      const Result rc = cold.solve(P, no_warm);
      ASSERT_EQ(rw.status, Status::Solved);
      ASSERT_EQ(rc.status, Status::Solved);
      EXPECT_LT((rw.x - rc.x).cwiseAbs().maxCoeff(), 1e-9 * (1.0 + rc.x.cwiseAbs().maxCoeff()));
      EXPECT_LT(testing::kkt(P, rw).worst(), 1e-9);
      if (step > 0) {
        EXPECT_LE(rw.iterations, rc.iterations) << "seq " << seq << " step " << step;
      }
      if (step > 0) total_warm += rw.iterations, total_cold += rc.iterations;
    }
  }
  std::cout << "[ qp ] perturbed sequences: " << total_warm << " warm vs " << total_cold << " cold iterations\n";
  EXPECT_LT(total_warm, total_cold);
}

// solve() after setup() allocates nothing, for problems of the same sizes, infeasible and invalid ones too.
void expectNoAllocation(Kernel kernel) {
  SCOPED_TRACE(toString(kernel));
  {  // the counter sees an Eigen temporary and a new: the zeros below are not a counter that never moves
    const long before = rcbf::testing::heapAllocations();
    Eigen::VectorXd tmp = Eigen::VectorXd::Random(64);
    std::vector<double> owned(64);
    ASSERT_GE(rcbf::testing::heapAllocations() - before, 2) << tmp[0] + owned[0];
  }
  Lcg rng(5);
  for (int t = 0; t < 20; ++t) {
    const int n = rng.integer(1, 20), m = rng.integer(0, 40);
    const testing::Constructed c = testing::randomKkt(rng, n, m);
    testing::Constructed d = c;
    d.P.g *= 0.9;
    Solver solver(kernel);
    solver.setup(n, c.P.p(), m, c.P.lb.size() > 0);
    solver.solve(c.P);  // sizes the Result once
    const long before = rcbf::testing::heapAllocations();
    const Result& r1 = solver.solve(d.P);
    const Result& r2 = solver.solve(c.P);
    const long after = rcbf::testing::heapAllocations();
    EXPECT_EQ(after - before, 0) << "n " << n << " m " << m;
    EXPECT_EQ(r1.status, Status::Solved);
    EXPECT_EQ(r2.status, Status::Solved);
  }
  // Infeasible and invalid problems do not allocate either.
  Problem P = testing::randomInfeasible(rng, 6, 10, testing::Infeasible::OpposedRows);
  Solver solver(kernel);
  solver.setup(P.n(), P.p(), P.m(), P.lb.size() > 0);
  solver.solve(P);
  const long before = rcbf::testing::heapAllocations();
  EXPECT_EQ(solver.solve(P).status, Status::PrimalInfeasible);
  P.g[0] = std::nan("");
  EXPECT_EQ(solver.solve(P).status, Status::InvalidInput);
  EXPECT_EQ(rcbf::testing::heapAllocations() - before, 0);
}

TEST(QpNoAlloc, SolveAfterSetupDoesNotAllocate) {
  expectNoAllocation(Kernel::Generic);
  if (kernelAvailable(Kernel::Avx2Fma)) expectNoAllocation(Kernel::Avx2Fma);
}

}  // namespace
}  // namespace rcbf::qp

// Warm start on a perturbed sequence, and no heap allocation in solve() after setup().
#include "qp_testing.hpp"
#include "rcbf/qp/solver.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <vector>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
// Under a sanitizer (make sanitize), malloc and operator new belong to the sanitizer's allocator: interposing them
// with glibc's would free its blocks through the wrong allocator. Its allocation hook counts instead.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*, std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void countAllocation(const volatile void*, std::size_t) { g_allocations.fetch_add(1, std::memory_order_relaxed); }
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(countAllocation, nullptr);
}  // namespace
#else
// Counting malloc (glibc: the executable's definition interposes libc's). Eigen allocates with std::malloc,
// not operator new, so counting operator new alone would miss Eigen temporaries. Only counted, never failed.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}

// operator new goes through the counting malloc above. new and delete are a matching malloc / free pair, so GCC's
// -Wmismatched-new-delete (which sees std::free in a delete that inlining placed after a new) does not apply.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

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
    const long before = g_allocations.load();
    Eigen::VectorXd tmp = Eigen::VectorXd::Random(64);
    std::vector<double> owned(64);
    ASSERT_GE(g_allocations.load() - before, 2) << tmp[0] + owned[0];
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
    const long before = g_allocations.load();
    const Result& r1 = solver.solve(d.P);
    const Result& r2 = solver.solve(c.P);
    const long after = g_allocations.load();
    EXPECT_EQ(after - before, 0) << "n " << n << " m " << m;
    EXPECT_EQ(r1.status, Status::Solved);
    EXPECT_EQ(r2.status, Status::Solved);
  }
  // Infeasible and invalid problems do not allocate either.
  Problem P = testing::randomInfeasible(rng, 6, 10, testing::Infeasible::OpposedRows);
  Solver solver(kernel);
  solver.setup(P.n(), P.p(), P.m(), P.lb.size() > 0);
  solver.solve(P);
  const long before = g_allocations.load();
  EXPECT_EQ(solver.solve(P).status, Status::PrimalInfeasible);
  P.g[0] = std::nan("");
  EXPECT_EQ(solver.solve(P).status, Status::InvalidInput);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

TEST(QpNoAlloc, SolveAfterSetupDoesNotAllocate) {
  expectNoAllocation(Kernel::Generic);
  if (kernelAvailable(Kernel::Avx2Fma)) expectNoAllocation(Kernel::Avx2Fma);
}

}  // namespace
}  // namespace rcbf::qp

// Google Benchmark: rcbf::qp (cold and warm start) and ALGLIB minqp on DAQP-style random problems, the random
// classes of `rcbf bench qp` (rcbf::bench::randomQpProblems, src/bench/bench_qp.cpp), timed by Google Benchmark's
// repetitions instead of the best of passes.
#include "rcbf/bench/bench.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/reference/alglib/qp.hpp"

#include <benchmark/benchmark.h>

#include <vector>

namespace {

using namespace rcbf;

std::vector<qp::Problem> problems(int n, int m, int count) { return bench::randomQpProblems(n, m, count, 1); }

// Cycles through 512 problems so that every solve sees fresh data. range(2): 0 = the kernel qp::Solver() picks,
// 1 = the generic build (qp::Kernel::Generic).
void BM_QpCold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const auto set = problems(n, m, 512);
  qp::Solver solver(state.range(2) ? qp::Kernel::Generic : qp::Kernel::Auto);
  state.SetLabel(qp::toString(solver.kernel()));
  solver.setup(n, 0, m, false);
  qp::Settings s;
  s.warm_start = false;
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(solver.solve(set[k++ % set.size()], s).x.data());
}
BENCHMARK(BM_QpCold)
    ->Args({6, 12, 0})
    ->Args({6, 12, 1})
    ->Args({10, 20, 0})
    ->Args({10, 20, 1})
    ->Args({15, 30, 0})
    ->Args({15, 30, 1})
    ->Unit(benchmark::kMicrosecond);

// Warm start on a slowly drifting problem (the control-loop case).
void BM_QpWarmDrift(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  qp::Problem P = problems(n, m, 1)[0];
  const Eigen::VectorXd g0 = P.g;
  qp::Solver solver;
  solver.setup(n, 0, m, false);
  int k = 0;
  for (auto _ : state) {
    P.g = g0 * (1.0 + 1e-3 * (k++ % 100));
    benchmark::DoNotOptimize(solver.solve(P).x.data());
  }
}
BENCHMARK(BM_QpWarmDrift)->Args({6, 12})->Args({10, 20})->Unit(benchmark::kMicrosecond);

void BM_AlglibIpm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  const auto set = problems(n, m, 64);
  size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(reference::solveAlglib(set[k++ % set.size()]).x.data());
}
BENCHMARK(BM_AlglibIpm)->Args({6, 12})->Args({10, 20})->Unit(benchmark::kMicrosecond);

}  // namespace

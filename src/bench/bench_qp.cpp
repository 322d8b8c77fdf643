// `rcbf bench qp`: solve times of rcbf::qp and of ALGLIB minqp (dense IPM) on the same problems, as one JSON
// object. DAQP's method: a fixed LCG, fresh data for every solve, best of several passes.
#include "rcbf/bench/bench.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/qp/random.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/reference/alglib/qp.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <tuple>
#include <vector>

namespace {

using rcbf::qp::Problem;
using rcbf::qp::Result;

struct Timing {
  double median_us = 0.0, p99_us = 0.0;
};

Timing percentiles(std::vector<double> t) {
  std::sort(t.begin(), t.end());
  if (t.empty()) return {};
  return {t[t.size() / 2], t[std::min(t.size() - 1, static_cast<size_t>(0.99 * t.size()))]};
}

// Times `solve` on every problem, `passes` times; returns the pass with the lowest median (and the lowest p99).
// Untimed passes first, for at least 0.2 s: without them the first class ran on a cold CPU (measured: n=6
// median 2.6 us instead of 2.0 us).
template <class Solve>
Timing bestOfPasses(const std::vector<Problem>& problems, int passes, Solve&& solve) {
  const auto warm_start = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - warm_start).count() < 0.2)
    for (const Problem& P : problems) solve(P);
  Timing best{1e300, 1e300};
  std::vector<double> t(problems.size());
  for (int pass = 0; pass < passes; ++pass) {
    for (size_t k = 0; k < problems.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      solve(problems[k]);
      t[k] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    const Timing tp = percentiles(t);
    best.median_us = std::min(best.median_us, tp.median_us);
    best.p99_us = std::min(best.p99_us, tp.p99_us);
  }
  return best;
}

// The cost of the timing itself: the median of steady_clock::now() pairs around nothing (included in every
// reported time; not subtracted).
double timerOverheadUs() {
  std::vector<double> t(20000);
  for (double& x : t) {
    const auto t0 = std::chrono::steady_clock::now();
    x = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  return percentiles(t).median_us;
}

// The core clock while the bench runs, in GHz: the fastest of three chains of 4e6 dependent integer additions
// (one cycle each on every x86-64 core, so this is a lower bound that the chain's latency makes tight). On the
// 2-core VM it was seen between about 2.0 and 3.6 GHz within minutes, and the solve times move with it. It does not
// see a busy neighbour on the shared host (the times rise, the clock does not): ALGLIB's time on the same problems
// shows that. null on other CPUs.
nlohmann::json clockGhz() {
#if defined(__x86_64__) && defined(__GNUC__)
  double best = 0.0;
  for (int round = 0; round < 3; ++round) {
    long x = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 1000000; ++i) asm volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0" : "+r"(x));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, 4e6 / s * 1e-9);
  }
  return best;
#else
  return nullptr;
#endif
}

}  // namespace

namespace rcbf::bench {

using qp::Problem;
using qp::Result;

// Solves random n = 6 problems, untimed, for `seconds`: the VM's core clock ramps up over about a second of load
// (measured: with only the per-class 0.2 s the first class ran at 2.9-3.1 GHz, the later ones at 3.5 GHz, and the
// first class's p99 was 12 us against 3 us from a separate driver).
namespace {
void spinUp(double seconds) {
  qp::Lcg rng(12345);
  std::vector<Problem> problems;
  for (int k = 0; k < 200; ++k) problems.push_back(qp::randomBenchProblem(rng, 6, 12));
  qp::Solver solver;
  qp::Settings cold;
  cold.warm_start = false;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds)
    for (const Problem& P : problems) solver.solve(P, cold);
}
}  // namespace

nlohmann::json benchQpProblems(const std::string& name, const std::vector<Problem>& problems, int passes,
                               int alglib_count, qp::Kernel kernel) {
  int n = 0, p = 0, m = 0;
  bool bounds = false;
  std::map<std::tuple<int, int, int, bool>, int> sizes;  // (n, p, m, bounds) -> how many problems
  for (const Problem& P : problems) {
    n = std::max(n, P.n()), p = std::max(p, P.p()), m = std::max(m, P.m());
    const bool b = P.lb.size() || P.ub.size();
    bounds = bounds || b;
    ++sizes[{P.n(), P.p(), P.m(), b}];
  }
  nlohmann::json size_list = nlohmann::json::array();
  for (const auto& [key, count] : sizes)
    size_list.push_back({{"n", std::get<0>(key)}, {"p", std::get<1>(key)}, {"m", std::get<2>(key)},
                         {"bounds", std::get<3>(key)}, {"problems", count}});
  qp::Solver solver(kernel);
  solver.setup(n, p, m, bounds);
  qp::Settings cold;
  cold.warm_start = false;
  const Timing ours = bestOfPasses(problems, passes, [&](const Problem& P) { solver.solve(P, cold); });
  const nlohmann::json clock = clockGhz();

  const std::vector<Problem> sub(problems.begin(), problems.begin() + std::min<size_t>(alglib_count, problems.size()));
  const Timing ref = bestOfPasses(sub, std::max(1, passes / 2), [](const Problem& P) { reference::solveAlglib(P); });

  int solved = 0, iterations = 0, ref_failed = 0;
  std::map<std::string, int> statuses;
  double max_diff = 0.0;
  for (size_t k = 0; k < problems.size(); ++k) {
    const Result& r = solver.solve(problems[k], cold);
    solved += r.status == qp::Status::Solved;
    ++statuses[qp::toString(r.status)];
    iterations += r.iterations;
    if (k >= sub.size()) continue;
    const Result a = reference::solveAlglib(problems[k]);
    if (a.status != qp::Status::Solved || r.status != qp::Status::Solved) {
      ++ref_failed;
      continue;
    }
    max_diff = std::max(max_diff, (r.x - a.x).cwiseAbs().maxCoeff() / std::max(1.0, a.x.cwiseAbs().maxCoeff()));
  }
  return {{"name", name},
          {"n", n},
          {"p", p},
          {"m", m},
          {"bounds", bounds},
          {"sizes", size_list},
          {"problems", problems.size()},
          {"ours", {{"kernel", qp::toString(solver.kernel())},
                    {"median_us", ours.median_us},
                    {"p99_us", ours.p99_us},
                    {"solved", solved},
                    {"statuses", statuses},
                    {"mean_iterations", problems.empty() ? 0.0 : double(iterations) / problems.size()},
                    {"clock_ghz", clock}}},
          {"alglib", {{"problems", sub.size()}, {"median_us", ref.median_us}, {"p99_us", ref.p99_us},
                      {"not_both_solved", ref_failed}}},
          {"ratio_median", ref.median_us / ours.median_us},
          {"ratio_p99", ref.p99_us / ours.p99_us},
          {"max_solution_diff_rel", max_diff}};
}

// Recorded with WalkOptions::on_control_step from Controller::lastProblem(). A run that fails early still
// contributes the QPs it solved; `runs` reports how far each got.
std::vector<Problem> recordWalkingQps(const std::string& config_path, std::uint64_t seed, int max_problems,
                                      nlohmann::json& runs) {
  using namespace rcbf::walking;
  const ExperimentConfig cfg = loadExperimentConfig(config_path.empty() ? rcbf::resolveDataPath("config/experiment.yaml")
                                                                        : config_path);
  Walker walker(cfg);
  std::vector<Problem> problems;
  for (auto [kind, load] : {std::pair{ControllerKind::Nominal, 0.0}, std::pair{ControllerKind::Robust, 15.0}}) {
    WalkOptions o;
    o.controller = kind;
    o.load = load;
    o.seed = seed;
    std::vector<Problem> run;
    o.on_control_step = [&run](const control::Controller& c) { run.push_back(c.lastProblem()); };
    const WalkResult r = walker.walk(o);
    const size_t keep = std::min(run.size(), static_cast<size_t>(std::max(1, max_problems / 2)));
    for (size_t k = 0; k < keep; ++k) problems.push_back(std::move(run[k * run.size() / keep]));
    runs.push_back({{"controller", toString(kind)},
                    {"load_kg", load},
                    {"terrain_seed", seed},
                    {"success", r.success},
                    {"failure", r.failure ? std::string(toString(r.failure->reason)) + ": " + r.failure->detail : ""},
                    {"steps", r.landings.size()},
                    {"sim_time_s", r.sim_time},
                    {"control_steps", r.control_steps},
                    {"qp_fallbacks", r.qp_fallbacks},
                    {"qps_recorded", run.size()},
                    {"qps_benchmarked", keep}});
  }
  return problems;
}


std::vector<Problem> randomQpProblems(int n, int m, int count, std::uint64_t seed) {
  qp::Lcg rng(seed);
  std::vector<Problem> out;
  out.reserve(static_cast<std::size_t>(std::max(0, count)));
  for (int k = 0; k < count; ++k) out.push_back(qp::randomBenchProblem(rng, n, m));
  return out;
}

nlohmann::json benchQp(const QpBenchSettings& s) {
  nlohmann::json classes = nlohmann::json::array();
  const nlohmann::json clock_start = clockGhz();
  spinUp(1.0);
  qp::Lcg rng(s.seed);
  for (auto [n, m] : {std::pair{6, 12}, std::pair{10, 20}, std::pair{15, 30}}) {
    std::vector<qp::Problem> problems;
    problems.reserve(s.problems);
    for (int k = 0; k < s.problems; ++k) problems.push_back(qp::randomBenchProblem(rng, n, m));
    classes.push_back(benchQpProblems("random_n" + std::to_string(n) + "_m" + std::to_string(m),
                                     problems, s.passes, s.alglib_problems, s.kernel));
  }
  nlohmann::json runs = nlohmann::json::array();
  if (s.walking_problems > 0) {
    const std::vector<qp::Problem> walking =
        recordWalkingQps(s.config, s.terrain_seed, s.walking_problems, runs);
    if (!walking.empty()) {
      nlohmann::json c = benchQpProblems("walking", walking, s.passes, s.alglib_problems, s.kernel);
      c["runs"] = runs;
      classes.push_back(c);
    }
  }
  return {
      {"bench", "qp"},
      {"version", std::string(kVersion) + " (" + kGitDescribe + ")"},
      {"method", "cold start, one solver set up per class, fresh LCG data per solve, 0.2 s of untimed passes, "
                 "then the best of passes; ALGLIB minqp dense IPM eps 1e-12"},
      {"seed", s.seed},
      {"kernel", qp::toString(s.kernel == qp::Kernel::Auto ? qp::autoKernel() : s.kernel)},
      {"timer_overhead_us", timerOverheadUs()},
      {"clock_ghz_start", clock_start},
      {"clock_ghz_end", clockGhz()},
      {"classes", classes}};
}

}  // namespace rcbf::bench

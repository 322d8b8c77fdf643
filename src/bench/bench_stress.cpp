// `rcbf bench stress`: the throughput of the whole stress suite (every scenario of config/scenarios, the suite's
// controllers) on 1 and 2 threads, in runs (walks) per second, with each scenario's share; and the peak resident
// memory of this process after the suites (getrusage). One JSON object; never part of the tests.
#include "rcbf/bench/bench.hpp"

#include "rcbf/walking/batch/stress.hpp"

#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace rcbf::bench {

nlohmann::json benchStress(const StressBenchSettings& s) {
  using namespace rcbf::walking;
  // A folder of this process's own (two benchmarks at once do not share one).
  const auto dir = std::filesystem::temp_directory_path() / ("rcbf_bench_stress_" + std::to_string(getpid()));
  nlohmann::json j;
  j["runs_per_scenario"] = s.runs;
  j["seed"] = s.seed;
  for (int jobs : {1, 2}) {
    std::filesystem::remove_all(dir);
    StressSettings st;
    st.runs = s.runs;
    st.seed = s.seed;
    st.jobs = jobs;
    st.scenario_dir = s.scenario_dir;
    st.out_dir = dir.string();
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<ScenarioResult> results = runStress(st);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    long walks = 0;
    nlohmann::json per;
    for (const ScenarioResult& r : results) {
      const long n = static_cast<long>(r.campaign.records.size());
      per[r.name] = n;
      walks += n;
    }
    const std::string key = "threads_" + std::to_string(jobs);
    j[key] = {{"walks", walks}, {"wall_time_s", wall}, {"walks_per_s", static_cast<double>(walks) / wall},
              {"walks_per_scenario", per},
              {"controllers", names(st.controllers)}};
  }
  std::filesystem::remove_all(dir);
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  j["peak_rss_mb"] = static_cast<double>(u.ru_maxrss) / 1024.0;
  return j;
}

}  // namespace rcbf::bench

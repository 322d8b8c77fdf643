// `rcbf bench campaign`: the wall time of one campaign (default 1000 runs, seed 1, nominal and robust) on 1 MPI rank
// and on K ranks (`mpirun -np K`, each --jobs 1), the parallel efficiency T1 / (K T_K), and whether both wrote the
// same records (sorted runs.csv rows; apps/rcbf/mpi_campaign.hpp). Each is a child process (the rcbf program the
// caller names: the CLI itself), timed from outside (start-up, MPI and all). One JSON object; never part of the tests.
#include "rcbf/bench/bench.hpp"

#include "rcbf/core/input_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> sortedRows(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  std::sort(rows.begin(), rows.end());
  return rows;
}

// Runs `command` through the shell; its wall time in s, InputError when it fails.
double timed(const std::string& command) {
  const auto t0 = std::chrono::steady_clock::now();
  const int code = std::system(command.c_str());
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (code != 0) throw rcbf::InputError("bench campaign: '" + command + "' failed (status " + std::to_string(code) + ")");
  return t;
}

}  // namespace

namespace rcbf::bench {

nlohmann::json benchCampaign(const CampaignBenchSettings& s) {
  const std::string& self = s.program;
  const auto base = std::filesystem::temp_directory_path() / "rcbf_bench_mpi";
  const auto one = base / "ranks1", many = base / "ranksK";
  std::filesystem::remove_all(base);
  const std::string campaign = " campaign --runs " + std::to_string(s.runs) + " --seed " +
                               std::to_string(s.seed) + " --jobs 1 --no-plots --no-progress > /dev/null --out ";
  const double t1 = timed("'" + self + "'" + campaign + one.string());
  const double tk =
      timed(s.mpirun + " -np " + std::to_string(s.ranks) + " '" + self + "'" + campaign + many.string());
  nlohmann::json j;
  j["campaign"] = {{"runs", s.runs},
                   {"seed", s.seed},
                   {"controllers", {"nominal", "robust"}},
                   {"wall_time_s_ranks1", t1},
                   {"ranks", s.ranks},
                   {"wall_time_s_ranksK", tk},
                   {"speedup", t1 / tk},
                   {"parallel_efficiency", t1 / (s.ranks * tk)},
                   {"same_records", sortedRows(one / "runs.csv") == sortedRows(many / "runs.csv")}};
  std::ifstream in(many / "summary.json");
  const auto summary = nlohmann::json::parse(in);
  for (const auto& [name, c] : summary["controllers"].items())
    j["campaign"]["success_rate"][name] = {{"rate", c["success_rate"]}, {"wilson95", c["wilson95"]}};
  std::filesystem::remove_all(base);
  return j;
}

}  // namespace rcbf::bench

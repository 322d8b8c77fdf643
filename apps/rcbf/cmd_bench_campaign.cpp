// `rcbf bench campaign`: the wall time of one campaign (default 1000 runs, seed 1, nominal and robust) on 1 MPI rank
// and on K ranks (`mpirun -np K`, each --jobs 1), the parallel efficiency T1 / (K T_K), and whether both wrote the
// same records (sorted runs.csv rows; mpi_campaign.hpp). Each is a child process of this program, timed from outside
// (start-up, MPI and all). One JSON object on stdout; never part of the tests.
#include "command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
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

RCBF_COMMAND(905, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    int runs = 1000;
    int ranks = 2;
    std::uint64_t seed = 1;
    std::string mpirun = "mpirun --allow-run-as-root --oversubscribe";
  };
  auto args = std::make_shared<Args>();
  CLI::App& bench = rcbf::cli::group(app, "bench", "Benchmarks (timings, never part of the tests)");
  auto* sub = bench.add_subcommand("campaign", "Campaign wall time on 1 and K MPI ranks, parallel efficiency (JSON)");
  sub->add_option("--runs", args->runs, "runs of the timed campaign")->capture_default_str();
  sub->add_option("--seed", args->seed, "campaign seed")->capture_default_str();
  sub->add_option("--ranks", args->ranks, "K, the ranks of the parallel run (mpirun -np K, each --jobs 1)")
      ->capture_default_str();
  sub->add_option("--mpirun", args->mpirun, "the mpirun command and its options")->capture_default_str();
  sub->callback([&run, args] {
    run = [args] {
      if (args->runs < 1) throw rcbf::InputError("--runs: expected at least 1, got " + std::to_string(args->runs));
      if (args->ranks < 2) throw rcbf::InputError("--ranks: expected at least 2, got " + std::to_string(args->ranks));
      const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
      const auto base = std::filesystem::temp_directory_path() / "rcbf_bench_mpi";
      const auto one = base / "ranks1", many = base / "ranksK";
      std::filesystem::remove_all(base);
      const std::string campaign = " campaign --runs " + std::to_string(args->runs) + " --seed " +
                                   std::to_string(args->seed) + " --jobs 1 --no-plots --no-progress > /dev/null --out ";
      const double t1 = timed("'" + self + "'" + campaign + one.string());
      const double tk =
          timed(args->mpirun + " -np " + std::to_string(args->ranks) + " '" + self + "'" + campaign + many.string());
      nlohmann::json j;
      j["campaign"] = {{"runs", args->runs},
                       {"seed", args->seed},
                       {"controllers", {"nominal", "robust"}},
                       {"wall_time_s_ranks1", t1},
                       {"ranks", args->ranks},
                       {"wall_time_s_ranksK", tk},
                       {"speedup", t1 / tk},
                       {"parallel_efficiency", t1 / (args->ranks * tk)},
                       {"same_records", sortedRows(one / "runs.csv") == sortedRows(many / "runs.csv")}};
      std::ifstream in(many / "summary.json");
      const auto s = nlohmann::json::parse(in);
      for (const auto& [name, c] : s["controllers"].items())
        j["campaign"]["success_rate"][name] = {{"rate", c["success_rate"]}, {"wilson95", c["wilson95"]}};
      std::filesystem::remove_all(base);
      std::cout << j.dump(2) << "\n";
      return rcbf::cli::kExitOk;
    };
  });
});

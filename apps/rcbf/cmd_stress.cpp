// `rcbf stress`: the stress suite, every scenario of config/scenarios/ as a campaign with every chosen controller;
// under `mpirun -np K` its runs are spread over K ranks (mpi_campaign.hpp); `rcbf stress merge` joins its shards.
#include "command.hpp"
#include "mpi_campaign.hpp"
#include "plots.hpp"
#include "progress.hpp"

#include "rcbf/walking/batch/stress.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string c;
  while (std::getline(ss, c, ',')) out.push_back(c);
  return out;
}
// One line a scenario and controller: successes, rate, Wilson interval, failures.
void printResults(const std::vector<rcbf::walking::ScenarioResult>& results) {
  for (const auto& r : results)
    for (const auto& [name, c] : r.campaign.controllers) {
      const rcbf::walking::Interval w = rcbf::walking::wilsonInterval(c.successes, c.runs);
      std::cout << r.name << " " << name << ": " << c.successes << "/" << c.runs << " (" << 100.0 * c.success_rate
                << " %, 95 % " << 100.0 * w.lo << "-" << 100.0 * w.hi << " %)";
      for (const auto& [reason, n] : c.failures) std::cout << ", " << reason << " " << n;
      std::cout << "\n";
    }
}
}  // namespace

RCBF_COMMAND(515, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    rcbf::walking::StressSettings s;
    std::string scenarios;
    std::string shard;
    std::string controllers = rcbf::walking::joinControllerList(rcbf::walking::StressSettings().controllers);
    bool no_plots = false;
  };
  struct MergeArgs {
    std::vector<std::string> dirs;
    std::string out;
    bool no_plots = false;
  };
  auto args = std::make_shared<Args>();
  args->s.on_progress = rcbf::cli::drawProgress;  // the bar on stderr unless --no-progress
  auto* sub = app.add_subcommand("stress", "Run the stress suite: each scenario (config/scenarios/<name>.yaml, an "
                                           "uncertainty set) as a campaign with every chosen controller");
  sub->add_option("--runs", args->s.runs, "random draws per scenario")->capture_default_str();
  sub->add_option("--seed", args->s.seed, "campaign seed of every scenario")->capture_default_str();
  sub->add_option("--jobs,-j", args->s.jobs, "worker threads (of each MPI rank under mpirun)")->capture_default_str();
  sub->add_option("--out", args->s.out_dir,
                  "output directory (required: DIR/<scenario>/runs.csv, DIR/stress.json, stress.md)");
  sub->add_option("--scenarios", args->scenarios,
                  "comma-separated scenario names (default: every *.yaml of the scenario folder)");
  sub->add_option("--scenario-dir", args->s.scenario_dir, "folder of the scenario configs")->capture_default_str();
  sub->add_option("--controllers", args->controllers, "comma-separated, each " + rcbf::walking::controllerKindNames())
      ->capture_default_str();
  sub->add_option("--shard", args->shard,
                  "I/K: run only shard I of K (0-based) of every scenario's runs (the runs i with i mod K = I), into "
                  "its own --out; join the shards with `rcbf stress merge`");
  sub->add_flag("--resume", args->s.resume, "skip the runs already in DIR/<scenario>/runs.csv");
  sub->add_flag("--no-plots", args->no_plots, "skip the heatmap and report.html (docs/viewer.md)");
  sub->add_flag_function("--no-progress", [args](std::int64_t) { args->s.on_progress = nullptr; }, "no progress bars");
  sub->add_option("--stop-after", args->s.stop_after, "test hook: stop after N new records")->group("");
  auto margs = std::make_shared<MergeArgs>();
  auto* merge = sub->add_subcommand(
      "merge", "Join the finished shards of one stress suite (rcbf stress --shard I/K) into --out, as the unsharded "
               "suite would write it; refuses a foreign shard, a missing scenario, an overlap and a gap (exit 2)");
  // Not required() for CLI11: none is mergeStress's one-line error (exit 2).
  merge->add_option("dirs", margs->dirs, "the shard folders (each an `rcbf stress --shard I/K --out` folder)");
  merge->add_option("--out", margs->out, "output directory of the merged suite")->required();
  merge->add_flag("--no-plots", margs->no_plots, "skip the heatmap");
  merge->callback([&run, margs] {
    run = [margs] {
      const std::vector<rcbf::walking::ScenarioResult> results = rcbf::walking::mergeStress(margs->dirs, margs->out);
      printResults(results);
      std::size_t records = 0;
      for (const auto& r : results) records += r.campaign.records.size();
      std::cout << "stress merge: " << margs->dirs.size() << " shards, " << results.size() << " scenarios, "
                << records << " records into " << margs->out << " (stress.json, stress.md)\n";
      if (!margs->no_plots) rcbf::cli::runPlot("plot_stress.py", {margs->out});
      return rcbf::cli::kExitOk;
    };
  });
  sub->callback([&run, args, merge] {
    if (merge->parsed()) return;  // `rcbf stress merge`: its own callback set `run`
    run = [args] {
      using namespace rcbf::walking;
      args->s.controllers = parseControllerList(args->controllers, "--controllers");
      args->s.scenarios = split(args->scenarios);
      if (!args->shard.empty()) args->s.shard = parseShard(args->shard);
      const auto t0 = std::chrono::steady_clock::now();
      rcbf::cli::MpiJob mpi;  // one rank without mpirun
      std::vector<ScenarioResult> scenarios = loadScenarios(args->s);
      const std::vector<WorkerFactory> factories = scenarioWorkers(scenarios, args->s.controllers);
      if (mpi.rank() > 0) {  // a worker rank: runs what rank 0 hands out (of every scenario), writes nothing
        std::vector<ExperimentConfig> configs;
        for (const auto& r : scenarios) configs.push_back(r.config);
        rcbf::cli::mpiWorker(mpi, args->s.jobs, factories, args->s.seed, configs);
        return rcbf::cli::kExitOk;
      }
      std::vector<int> ran_by_rank;
      const std::vector<ScenarioResult> results = rcbf::cli::namingOutput("--out", args->s.out_dir, [&] {
        return runStress(args->s, std::move(scenarios),
                         mpi.size() > 1 ? rcbf::cli::mpiCoordinator(mpi, args->s.jobs, factories, ran_by_rank)
                                        : CampaignExecutor());
      });
      printResults(results);
      bool complete = true;
      int new_records = 0;
      for (const auto& r : results) {
        complete = complete && r.campaign.complete;
        new_records += r.campaign.new_records;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::cout << "stress" << (args->s.shard.whole() ? "" : " shard " + toString(args->s.shard)) << ": "
                << new_records << " new runs in " << wall << " s"
                << (mpi.size() > 1 ? " on " + std::to_string(mpi.size()) + " MPI ranks" : std::string()) << "\n";
      if (mpi.size() > 1) {
        std::cout << "MPI ranks, new runs each:";
        for (std::size_t k = 0; k < ran_by_rank.size(); ++k) std::cout << " " << k << ": " << ran_by_rank[k];
        std::cout << "\n";
      }
      if (!complete) {
        std::cout << "stress: incomplete (rerun with --resume)\n";
        return rcbf::cli::kExitOk;
      }
      std::cout << "stress: " << args->s.out_dir << "/stress.json, stress.md\n";
      if (!args->no_plots) {
        rcbf::cli::runPlot("plot_stress.py", {args->s.out_dir});
        rcbf::cli::runPlot("report.py", {"stress", args->s.out_dir}, false);  // report.html (docs/viewer.md)
      }
      return rcbf::cli::kExitOk;
    };
  });
});

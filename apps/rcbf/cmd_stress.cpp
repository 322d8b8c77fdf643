// `rcbf stress`: the stress suite, every scenario of config/scenarios/ as a campaign with every chosen controller.
#include "command.hpp"
#include "plots.hpp"

#include "rcbf/walking/experiment/stress.hpp"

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
}  // namespace

RCBF_COMMAND(515, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    rcbf::walking::StressSettings s;
    std::string scenarios;
    std::string shard;
    std::string controllers = rcbf::cli::joinComma(rcbf::walking::StressSettings().controllers);
    bool no_plots = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("stress", "Run the stress suite: each scenario (config/scenarios/<name>.yaml, an "
                                           "uncertainty set) as a campaign with every chosen controller");
  sub->add_option("--runs", args->s.runs, "random draws per scenario")->capture_default_str();
  sub->add_option("--seed", args->s.seed, "campaign seed of every scenario")->capture_default_str();
  sub->add_option("--jobs,-j", args->s.jobs, "worker threads")->capture_default_str();
  sub->add_option("--out", args->s.out_dir, "output directory (DIR/<scenario>/runs.csv, DIR/stress.json, stress.md)")
      ->required();
  sub->add_option("--scenarios", args->scenarios,
                  "comma-separated scenario names (default: every *.yaml of the scenario folder)");
  sub->add_option("--scenario-dir", args->s.scenario_dir, "folder of the scenario configs")->capture_default_str();
  sub->add_option("--controllers", args->controllers, "comma-separated, each " + rcbf::walking::controllerKindNames())
      ->capture_default_str();
  sub->add_option("--shard", args->shard,
                  "I/K: run only shard I of K (0-based) of every scenario's runs (the runs i with i mod K = I); join "
                  "each scenario's shards with `rcbf campaign merge A/<scenario> B/<scenario> ... --out DIR`");
  sub->add_flag("--resume", args->s.resume, "skip the runs already in DIR/<scenario>/runs.csv");
  sub->add_flag("--no-plots", args->no_plots, "skip the heatmap");
  sub->add_flag_function("--no-progress", [args](std::int64_t) { args->s.progress = false; }, "no progress bars");
  sub->callback([&run, args] {
    run = [args] {
      using namespace rcbf::walking;
      args->s.controllers = split(args->controllers);
      args->s.scenarios = split(args->scenarios);
      if (!args->shard.empty()) args->s.shard = parseShard(args->shard);
      const std::vector<ScenarioResult> results =
          rcbf::cli::namingOutput("--out", args->s.out_dir, [&] { return runStress(args->s); });
      bool complete = true;
      for (const auto& r : results) {
        complete = complete && r.campaign.complete;
        for (const auto& [name, c] : r.campaign.controllers) {
          const Interval w = wilsonInterval(c.successes, c.runs);
          std::cout << r.name << " " << name << ": " << c.successes << "/" << c.runs << " ("
                    << 100.0 * c.success_rate << " %, 95 % " << 100.0 * w.lo << "-" << 100.0 * w.hi << " %)";
          for (const auto& [reason, n] : c.failures) std::cout << ", " << reason << " " << n;
          std::cout << "\n";
        }
      }
      if (!complete) {
        std::cout << "stress: incomplete (rerun with --resume)\n";
        return rcbf::cli::kExitOk;
      }
      std::cout << "stress: " << args->s.out_dir << "/stress.json, stress.md\n";
      if (!args->no_plots) rcbf::cli::runPlot("plot_stress.py", {args->s.out_dir});
      return rcbf::cli::kExitOk;
    };
  });
});

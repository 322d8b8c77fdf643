// `rcbf campaign`: the paper's 100-run experiment (section V), nominal vs robust on the same random draws;
// `--shard I/K` runs one slice of it, `rcbf campaign merge` joins the slices (campaign.hpp); under
// `mpirun -np K` the runs are spread over K ranks (mpi_campaign.hpp).
#include "command.hpp"
#include "mpi_campaign.hpp"
#include "plots.hpp"
#include "progress.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/plant/plant_kind.hpp"
#include "rcbf/walking/walk/walk_output.hpp"

#include <iostream>
#include <sstream>

RCBF_COMMAND(510, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    rcbf::walking::CampaignSettings s;
    std::string controllers = rcbf::walking::joinControllerList(rcbf::walking::CampaignSettings().controllers);
    std::string config;
    std::string plant;
    std::string shard;
    bool no_plots = false;
  };
  struct MergeArgs {
    std::vector<std::string> dirs;
    std::string out;
    bool no_plots = false;
  };
  auto args = std::make_shared<Args>();
  args->s.on_progress = rcbf::cli::drawProgress;  // the bar on stderr unless --no-progress
  auto* sub = app.add_subcommand("campaign", "Run the stepping-stone campaign: random (load, terrain) draws, "
                                             "every chosen controller on each");
  sub->add_option("--runs", args->s.runs, "number of random draws")->capture_default_str();
  sub->add_option("--seed", args->s.seed, "campaign seed")->capture_default_str();
  sub->add_option("--jobs,-j", args->s.jobs, "worker threads (of each MPI rank under mpirun)")->capture_default_str();
  sub->add_option("--out", args->s.out_dir, "output directory (required)");
  sub->add_option("--controllers", args->controllers, "comma-separated, each " + rcbf::walking::controllerKindNames())
      ->capture_default_str();
  sub->add_option("--config", args->config, "experiment config YAML (default: config/experiment.yaml)");
  sub->add_option("--plant", args->plant,
                  "rigid (the project's pinned-foot model, the paper's setting) | mujoco (MuJoCo's compliant contact, "
                  "docs/mujoco.md); default: the config's plant.kind (rigid)");
  sub->add_option("--shard", args->shard,
                  "I/K: run only shard I of K (0-based, 0 <= I < K <= runs): the runs i with i mod K = I, into its "
                  "own --out; join the shards with `rcbf campaign merge`");
  sub->add_flag("--resume", args->s.resume, "skip the runs already in DIR/runs.csv");
  sub->add_flag("--no-plots", args->no_plots, "skip the figure and report.html (docs/viewer.md)");
  sub->add_flag_function("--no-progress", [args](std::int64_t) { args->s.on_progress = nullptr; }, "no progress bar");
  sub->add_option("--stop-after", args->s.stop_after, "test hook: stop after N new records")->group("");
  auto margs = std::make_shared<MergeArgs>();
  auto* merge = sub->add_subcommand(
      "merge", "Join the finished shards of one campaign (--shard I/K) into --out, as the unsharded campaign would "
               "write it; refuses a foreign shard, an overlap and a gap (exit 2)");
  merge->add_option("dirs", margs->dirs, "the shard folders (each an `rcbf campaign --shard I/K --out` folder)")
      ->required();
  merge->add_option("--out", margs->out, "output directory of the merged campaign")->required();
  merge->add_flag("--no-plots", margs->no_plots, "skip the figure");
  merge->callback([&run, margs] {
    run = [margs] {
      const rcbf::walking::CampaignResult r = rcbf::walking::mergeCampaigns(margs->dirs, margs->out);
      for (const auto& [name, s] : r.controllers)
        std::cout << name << ": " << s.successes << "/" << s.runs << " successes (" << 100.0 * s.success_rate
                  << " %)\n";
      std::cout << "campaign merge: " << margs->dirs.size() << " shards, " << r.records.size() << " records into "
                << margs->out << "\n";
      if (!margs->no_plots) rcbf::cli::runPlot("plot_campaign.py", {margs->out});
      return rcbf::cli::kExitOk;
    };
  });
  sub->callback([&run, args, merge] {
    if (merge->parsed()) return;  // `rcbf campaign merge`: its own callback set `run`
    run = [args] {
      using namespace rcbf::walking;
      args->s.controllers = parseControllerList(args->controllers, "--controllers");
      if (!args->shard.empty()) args->s.shard = parseShard(args->shard);
      rcbf::cli::MpiJob mpi;  // one rank without mpirun
      args->s.validate();
      ExperimentConfig cfg = loadExperimentConfig(
          args->config.empty() ? rcbf::resolveDataPath("config/experiment.yaml") : args->config);
      if (!args->plant.empty()) cfg.plant.kind = plantKindFromString(args->plant, "--plant");
      if (mpi.rank() > 0) {  // a worker rank: runs what rank 0 hands out, writes nothing
        rcbf::cli::mpiWorker(mpi, args->s.jobs, {walkWorkers(cfg, args->s.controllers)}, args->s.seed, {cfg});
        return rcbf::cli::kExitOk;
      }
      std::vector<int> ran_by_rank;
      const CampaignResult r = rcbf::cli::namingOutput("--out", args->s.out_dir, [&] {
        return mpi.size() > 1
                   ? runCampaign(args->s, cfg, walkWorkers(cfg, args->s.controllers),
                                 rcbf::cli::mpiCoordinator(mpi, args->s.jobs, {walkWorkers(cfg, args->s.controllers)}, ran_by_rank))
                   : runCampaign(args->s, cfg, walkWorkers(cfg, args->s.controllers));
      });
      for (const auto& [name, s] : r.controllers) {
        std::cout << name << ": " << s.successes << "/" << s.runs << " successes (" << 100.0 * s.success_rate
                  << " %)";
        for (const auto& [reason, n] : s.failures) std::cout << ", " << reason << " " << n;
        std::cout << "\n";
      }
      std::cout << "campaign" << (args->s.shard.whole() ? "" : " shard " + toString(args->s.shard)) << ": "
                << r.new_records << " new runs in " << r.wall_time << " s"
                << (mpi.size() > 1 ? " on " + std::to_string(mpi.size()) + " MPI ranks" : std::string())
                << (r.complete ? "" : " (incomplete: rerun with --resume)") << "\n";
      if (mpi.size() > 1) {
        std::cout << "MPI ranks, new runs each:";
        for (std::size_t k = 0; k < ran_by_rank.size(); ++k) std::cout << " " << k << ": " << ran_by_rank[k];
        std::cout << "\n";
      }
      if (r.complete && !args->no_plots) {
        rcbf::cli::runPlot("plot_campaign.py", {args->s.out_dir});
        // report.html: each run's `rcbf walk` command repeats the flags that choose its config and plant.
        std::vector<std::string> report{"campaign", args->s.out_dir};
        if (!args->config.empty()) report.insert(report.end(), {"--config", args->config});
        if (!args->plant.empty()) report.insert(report.end(), {"--plant", args->plant});
        rcbf::cli::runPlot("report.py", report, false);
      }
      return rcbf::cli::kExitOk;
    };
  });
});

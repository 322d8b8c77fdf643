// `rcbf walk`: one stepping-stone run of the paper's experiment (section V), its figures, walk.mp4 and viewer.html.
#include "command.hpp"
#include "plots.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/plant/plant_kind.hpp"
#include "rcbf/walking/walk/walk_output.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <iostream>
#include <sstream>

RCBF_COMMAND(500, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string controller = rcbf::walking::toString(rcbf::walking::WalkOptions().controller);
    double load = 15.0;
    std::uint64_t seed = 3;
    double load_position = std::numeric_limits<double>::quiet_NaN();
    bool draw = false;
    std::uint64_t campaign_seed = 0;
    int run_index = 0;
    std::string config;
    std::string plant;
    std::string out;
    bool no_plots = false;
    double model_load = -1.0;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("walk", "Walk RABBIT over 10 random stepping stones with an unknown torso load");
  sub->add_option("--controller", args->controller, rcbf::walking::controllerKindNames())->capture_default_str();
  sub->add_option("--load", args->load, "torso load of the true plant (kg)")->capture_default_str();
  // A seed or run index is a non-negative integer: CLI11 would read "-1" into an unsigned as 2^64 - 1.
  const auto non_negative = CLI::Validator(
      [](std::string& s) { return s.rfind('-', 0) == 0 ? "expected a non-negative integer, got " + s : std::string(); },
      "INT >= 0");
  sub->add_option("--seed", args->seed, "terrain seed")->capture_default_str()->check(non_negative);
  sub->add_option("--load-position", args->load_position,
                  "load position of the true plant, m from the hip along the torso (default: the config's, else the "
                  "torso COM)");
  sub->add_flag("--draw", args->draw,
                "draw the true plant (load, load position, link errors) from the config's uncertainty set with the "
                "run seed --seed, as the campaign does (runs.csv's seed column repeats a run); --load is ignored");
  auto* campaign_seed = sub->add_option("--campaign-seed", args->campaign_seed,
                                        "with --run: the run of a campaign (seed and draw of `rcbf campaign --seed S`, "
                                        "run index I)")
                            ->check(non_negative);
  auto* run_index = sub->add_option("--run", args->run_index, "with --campaign-seed: the run index (0-based, runs.csv's run)")
                        ->check(non_negative);
  sub->add_option("--config", args->config, "experiment config YAML (default: config/experiment.yaml)");
  sub->add_option("--plant", args->plant,
                  "rigid (the project's pinned-foot model, the paper's setting) | mujoco (MuJoCo's compliant contact, "
                  "docs/mujoco.md); default: the config's plant.kind (rigid)");
  sub->add_option("--out", args->out, "output directory")->required();
  sub->add_flag("--no-plots", args->no_plots, "skip the figures, walk.mp4 and viewer.html (docs/viewer.md)");
  sub->add_option("--model-load", args->model_load,
                  "oracle ablation: the controller's model carries this load (kg, at the config's load position)");
  sub->callback([&run, args, campaign_seed, run_index] {
    const bool of_campaign = campaign_seed->count() > 0, has_run = run_index->count() > 0;
    run = [args, of_campaign, has_run] {
      using namespace rcbf::walking;
      ExperimentConfig cfg = loadExperimentConfig(
          args->config.empty() ? rcbf::resolveDataPath("config/experiment.yaml") : args->config);
      if (!args->plant.empty()) cfg.plant.kind = plantKindFromString(args->plant, "--plant");
      const ControllerKind kind = controllerKindFromString(args->controller);
      if (of_campaign != has_run) throw rcbf::cli::InputError("--campaign-seed, --run: expected both or neither");
      // The walk's draw: a campaign's run, a run seed's draw (--draw), or --seed and --load as given.
      RunDraw d;
      if (of_campaign) {
        d = drawRun(args->campaign_seed, args->run_index, cfg);
      } else if (args->draw) {
        d = drawOfSeed(args->seed, cfg);
      } else {
        checkLoadMass(args->load, "--load");
        d.seed = args->seed;
        d.load = args->load;
      }
      Walker walker(cfg);
      WalkOptions o = walkOptions(d, kind);
      if (!std::isnan(args->load_position)) {
        const double torso = walker.setup().description.torso.length;
        if (!(args->load_position >= 0.0 && args->load_position <= torso)) {
          std::ostringstream m;
          m << "--load-position: expected a value in [0, " << torso << "] m (the torso), got " << args->load_position;
          throw rcbf::cli::InputError(m.str());
        }
        o.load_position = args->load_position;
      }
      o.record = true;
      if (args->model_load >= 0.0) o.model_load = args->model_load;
      const WalkResult r = walker.walk(o);
      namespace fs = std::filesystem;
      const fs::path dir(args->out);
      rcbf::cli::namingOutput("--out", args->out, [&] {
        fs::create_directories(dir);
        writeTrajectoryCsv(r, walker.nominal().totalMass(), walker.nominal().description().gravity,
                           (dir / "trajectory.csv").string());
        writeImpactsCsv(r, (dir / "impacts.csv").string());
        std::ofstream(dir / "summary.json") << summaryJson(r, cfg) << "\n";
      });
      std::cout << "walk: " << toString(o.controller) << " on the " << toString(r.plant) << " plant, load " << o.load << " kg at " << r.load_position
                << " m, link errors max " << o.link_errors.maxAbs() << " (hash "
                << hexHash(linkErrorsHash(o.link_errors)) << "), seed " << o.seed << ": "
                << (r.success ? "success" : std::string("failure (") + toString(r.failure->reason) + ": " +
                                                r.failure->detail + ", t = " + std::to_string(r.failure->t) + " s)")
                << ", " << r.landings.size() << " steps, " << r.sim_time << " s simulated in " << r.wall_time
                << " s\n";
      // viewer.html (standard library only), then fig1-3 and walk.mp4 (matplotlib, ffmpeg): one process.
      if (!args->no_plots) rcbf::cli::runPlot("plot_walk.py", {args->out}, false);
      return r.success ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
    };
  });
});

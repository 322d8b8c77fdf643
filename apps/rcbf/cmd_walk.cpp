// `rcbf walk`: one stepping-stone run of the paper's experiment (section V) and its figures.
#include "command.hpp"
#include "plots.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/experiment/walk_output.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

RCBF_COMMAND(500, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    std::string controller = "robust";
    double load = 15.0;
    std::uint64_t seed = 3;
    std::string config;
    std::string out;
    bool no_plots = false;
    double model_load = -1.0;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("walk", "Walk RABBIT over 10 random stepping stones with an unknown torso load");
  sub->add_option("--controller", args->controller, "nominal | robust | clf | robust-clf | adaptive")->capture_default_str();
  sub->add_option("--load", args->load, "torso load of the true plant (kg)")->capture_default_str();
  sub->add_option("--seed", args->seed, "terrain seed")->capture_default_str();
  sub->add_option("--config", args->config, "experiment config YAML (default: config/experiment.yaml)");
  sub->add_option("--out", args->out, "output directory")->required();
  sub->add_flag("--no-plots", args->no_plots, "skip the figures");
  sub->add_option("--model-load", args->model_load,
                  "oracle ablation: the controller's model carries this load (kg, at the config's load position)");
  sub->callback([&run, args] {
    run = [args] {
      using namespace rcbf::walking;
      const ExperimentConfig cfg = loadExperimentConfig(
          args->config.empty() ? rcbf::resolveDataPath("config/experiment.yaml") : args->config);
      WalkOptions o;
      o.controller = controllerKindFromString(args->controller);
      if (!(args->load >= 0.0 && args->load <= 100.0))
        throw rcbf::cli::InputError("--load: expected a value in [0, 100] kg, got " + std::to_string(args->load));
      o.load = args->load;
      o.seed = args->seed;
      o.record = true;
      if (args->model_load >= 0.0) o.model_load = args->model_load;
      Walker walker(cfg);
      const WalkResult r = walker.walk(o);
      namespace fs = std::filesystem;
      fs::create_directories(args->out);
      const fs::path dir(args->out);
      writeTrajectoryCsv(r, walker.nominal().totalMass(), walker.nominal().description().gravity,
                         (dir / "trajectory.csv").string());
      writeImpactsCsv(r, (dir / "impacts.csv").string());
      std::ofstream(dir / "summary.json") << summaryJson(r, cfg) << "\n";
      std::cout << "walk: " << toString(o.controller) << ", load " << o.load << " kg, seed " << o.seed << ": "
                << (r.success ? "success" : std::string("failure (") + toString(r.failure->reason) + ": " +
                                                r.failure->detail + ", t = " + std::to_string(r.failure->t) + " s)")
                << ", " << r.landings.size() << " steps, " << r.sim_time << " s simulated in " << r.wall_time
                << " s\n";
      if (!args->no_plots) rcbf::cli::runPlot("plot_walk.py", {args->out});
      return r.success ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
    };
  });
});

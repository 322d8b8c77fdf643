// `rcbf robot init`: set up the stepping-stone experiment for another biped (the work: walking/bounds/robot_init.hpp;
// this file parses the flags, calls it and prints; docs/model.md "Your own robot").
#include "command.hpp"

#include "rcbf/walking/bounds/robot_init.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

namespace {

void setupRobot(CLI::App& app, std::function<int()>& run) {
  struct Args {
    rcbf::walking::RobotInitSettings s;
    double load_max = 0.0, load_min = 0.0, design_load = 0.0, steps_from = 0.0, steps_to = 0.0;
    int step_count = 0;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App& robot = rcbf::cli::group(app, "robot", "Set up the stepping-stone experiment for your own biped");
  auto* sub = robot.add_subcommand(
      "init", "Build the gait library (steps scaled to the legs), optionally the adaptive load grid, the uncertainty "
              "bounds and DIR/experiment.yaml (the paper's experiment scaled to the robot) for a model file");
  sub->add_option("--model", args->s.model, "model file (.yaml or .urdf)")->required();
  sub->add_option("--out", args->s.out, "folder to write (gaits/, grid/, bounds.yaml, experiment.yaml, scenarios/)")
      ->required();
  auto* load_max = sub->add_option("--load-max", args->load_max,
                                   "largest torso load of the declared set (kg; default 15 kg x mass / 32 kg)");
  auto* load_min = sub->add_option("--load-min", args->load_min,
                                   "smallest torso load of the declared set (kg; default min(5 kg x mass / 32 kg, "
                                   "load max / 3))");
  auto* design_load = sub->add_option("--design-load", args->design_load,
                                      "the torso load (kg, at the torso COM) the gait library is designed for; the "
                                      "controllers keep the unloaded model (default: none, the unloaded robot)");
  sub->add_flag("--adaptive", args->s.adaptive, "also build the adaptive controller's load grid of libraries");
  auto* from = sub->add_option("--steps-from", args->steps_from,
                               "shortest library step (m; default 0.30 m x leg length / 0.8 m)");
  auto* to = sub->add_option("--steps-to", args->steps_to, "longest library step (m; default 0.60 m x leg / 0.8 m)");
  auto* count = sub->add_option("--step-count", args->step_count,
                                "gaits in the library (default: 0.05 m x leg / 0.8 m apart)");
  sub->add_option("--max-seconds", args->s.max_seconds, "optimiser budget per gait (s)")->capture_default_str();
  sub->add_option("--bounds-walks", args->s.bounds.walks_per_load, "bounds fit: walks (terrains) per load")
      ->capture_default_str();
  sub->add_option("--bounds-load-steps", args->s.bounds.load_steps, "bounds fit: loads 0, max/n, ..., max")
      ->capture_default_str();
  sub->add_option("--bounds-passes", args->s.bounds.robust_passes,
                  "bounds fit: walks of the robust controller with the bounds so far, each followed by a re-fit")
      ->capture_default_str();
  sub->add_option("--coverage-draws", args->s.bounds.coverage_draws,
                  "bounds fit: held-out draws for the coverage check (0: none)")
      ->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "no progress lines");
  sub->callback([&run, args, load_max, load_min, design_load, from, to, count] {
    run = [args, load_max, load_min, design_load, from, to, count] {
      if (load_min->count()) args->s.load_min = args->load_min;
      if (design_load->count()) args->s.design_load = args->design_load;
      auto& s = args->s;
      if (load_max->count()) s.load_max = args->load_max;
      if (from->count()) s.steps_from = args->steps_from;
      if (to->count()) s.steps_to = args->steps_to;
      if (count->count()) s.step_count = args->step_count;
      const auto r = rcbf::cli::namingOutput("--out", s.out, [&] {
        return rcbf::walking::initRobot(s, args->quiet ? nullptr : &std::cerr);
      });
      std::cout << r.feasibility;
      const auto feasible = std::count_if(r.gaits.begin(), r.gaits.end(), [](const auto& g) { return g.feasible; });
      std::cout << "library: " << feasible << " of " << r.gaits.size() << " gaits feasible";
      if (feasible) std::cout << ", " << r.feasible_min << ".." << r.feasible_max << " m";
      std::cout << "; terrain " << r.plan.terrain_min << ".." << r.plan.terrain_max << " m, load " << r.plan.load_min
                << ".." << r.plan.load_max << " kg\n";
      if (!r.covers_terrain) {
        std::cerr << "rcbf robot init: the feasible gaits do not span the terrain's steps " << r.plan.terrain_min
                  << ".." << r.plan.terrain_max << " m (infeasible gaits and their numbers: " << s.out
                  << "/gaits/feasibility.txt)\n";
        return rcbf::cli::kExitFailure;
      }
      if (!r.grid.empty())
        std::cout << "grid: " << r.grid.size() << " gaits, "
                  << std::count_if(r.grid.begin(), r.grid.end(), [](const auto& g) { return !g.feasible; })
                  << " infeasible\n";
      std::cout << "config " << r.config_path << ", bounds " << r.bounds_path << ", " << std::fixed
                << std::setprecision(1) << r.seconds << " s\n"
                << "next: rcbf campaign --config " << r.config_path << " --out DIR; rcbf stress --scenario-dir "
                << s.out << "/scenarios --out DIR\n";
      return rcbf::cli::kExitOk;
    };
  });
}

}  // namespace

RCBF_COMMAND(530, setupRobot);

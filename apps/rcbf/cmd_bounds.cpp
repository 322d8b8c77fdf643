// `rcbf bounds`: estimate the uncertainty bounds of the robust controllers (paper eqs. 39, 51).
#include "command.hpp"

#include "rcbf/walking/bounds_rabbit.hpp"

#include <iostream>

RCBF_COMMAND(520, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    rcbf::walking::BoundsSettings s;
    std::string config;
    std::string out;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("bounds", "Estimate the uncertainty bounds (loads 0..load-max kg) over walking states");
  sub->add_option("--load-max", args->s.load_max, "largest torso load of the model family (kg)")->capture_default_str();
  sub->add_option("--load-steps", args->s.load_steps, "loads 0, load-max/n, ..., load-max")->capture_default_str();
  sub->add_option("--margin", args->s.margin, "factor on every raw maximum (>= 1)")->capture_default_str();
  sub->add_option("--walks", args->s.walks_per_load, "walks (terrains) per load")->capture_default_str();
  sub->add_option("--stride", args->s.state_stride, "keep every n-th control sample")->capture_default_str();
  sub->add_option("--cutoff", args->s.cutoff, "leave out the last seconds before a failure (s)")->capture_default_str();
  sub->add_option("--config", args->config, "experiment config YAML (default: config/experiment.yaml)");
  sub->add_option("--out", args->out, "bounds file to write (YAML)")->required();
  sub->add_flag("--observed-torque-box", args->s.observed_torque_box,
                "bound the off-axis uncertainty over the torques the walks used instead of the full torque box");
  sub->add_flag("--quiet", args->quiet, "no progress lines");
  sub->callback([&run, args] {
    run = [args] {
      using namespace rcbf::walking;
      args->s.validate();
      const ExperimentConfig cfg = loadExperimentConfig(
          args->config.empty() ? resolvePath("config/experiment.yaml") : args->config);
      const BoundsFile f = estimateRabbitBounds(cfg, args->s, args->quiet ? nullptr : &std::cerr);
      saveBoundsFile(f, args->out);
      std::cout << boundsToYaml(f);
      return rcbf::cli::kExitOk;
    };
  });
});

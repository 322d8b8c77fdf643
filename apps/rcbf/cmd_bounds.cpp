// `rcbf bounds`: estimate the uncertainty bounds of the robust controllers (paper eqs. 39, 51).
#include "command.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/bounds/bounds_estimate.hpp"

#include <iostream>
#include <stdexcept>

RCBF_COMMAND(520, [](CLI::App& app, std::function<int()>& run) {
  struct Args {
    rcbf::walking::BoundsSettings s;
    std::string config;
    std::string out;
    std::string method = "samples";
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* sub = app.add_subcommand("bounds", "Estimate the uncertainty bounds over walking states of the config's uncertainty set (paper's set: loads "
                                         "0..load-max kg at the torso COM), with a coverage check on held-out draws");
  auto* load_max = sub->add_option("--load-max", args->s.load_max,
                                   "largest torso load of the model family (kg; default: the config's load max)")
                       ->capture_default_str();
  sub->add_option("--load-steps", args->s.load_steps, "loads 0, load-max/n, ..., load-max")->capture_default_str();
  sub->add_option("--margin", args->s.margin, "factor on every raw maximum (>= 1)")->capture_default_str();
  sub->add_option("--walks", args->s.walks_per_load, "walks (terrains) per load")->capture_default_str();
  sub->add_option("--stride", args->s.state_stride, "keep every n-th control sample")->capture_default_str();
  sub->add_option("--cutoff", args->s.cutoff, "leave out the last seconds before a failure (s)")->capture_default_str();
  sub->add_option("--config", args->config, "experiment config YAML (default: config/experiment.yaml)");
  sub->add_option("--out", args->out, "bounds file to write (YAML)")->required();
  sub->add_option("--method", args->method,
                  "samples: row bounds fitted to the walks' (state, torque) samples; projection: off-axis part "
                  "bounded over a torque box (control/uncertainty.hpp)")
      ->capture_default_str();
  sub->add_option("--max-delta2", args->s.max_delta2, "samples: cap on a row's fitted Delta_2, in [0, 1)")
      ->capture_default_str();
  sub->add_flag("--two-sided", args->s.two_sided,
                "samples: fit |true - nominal| (the paper's norm bound, eq. 51) instead of the side that makes each "
                "row worse");
  sub->add_option("--robust-passes", args->s.robust_passes,
                  "walks of the robust controller with the bounds so far, each followed by a re-fit")
      ->capture_default_str();
  sub->add_flag("--observed-torque-box", args->s.observed_torque_box,
                "projection: bound the off-axis part over the torques the walks used instead of the full box");
  sub->add_option("--position-steps", args->s.position_steps,
                  "declared load position range: grid points min..max of the fitted truths")
      ->capture_default_str();
  sub->add_option("--set-draws", args->s.set_draws,
                  "declared set beyond the paper's: random draws of the whole set added to the fitted truths")
      ->capture_default_str();
  sub->add_option("--coverage-draws", args->s.coverage_draws,
                  "held-out draws of the set for the coverage check (0: none)")
      ->capture_default_str();
  sub->add_flag("--quiet", args->quiet, "no progress lines");
  sub->callback([&run, args, load_max] {
    run = [args, load_max] {
      using namespace rcbf::walking;
      if (args->method == "samples")
        args->s.method = BoundsMethod::Samples;
      else if (args->method == "projection")
        args->s.method = BoundsMethod::Projection;
      else
        throw rcbf::InputError("--method: expected samples or projection, got '" + args->method + "'");
      const ExperimentConfig cfg = loadExperimentConfig(
          args->config.empty() ? rcbf::resolveDataPath("config/experiment.yaml") : args->config);
      // The family spans the declared load range 0..max unless --load-max says otherwise.
      if (load_max->count() == 0) args->s.load_max = cfg.load_max;
      args->s.validate();
      const BoundsFile f = estimateRabbitBounds(cfg, args->s, args->quiet ? nullptr : &std::cerr);
      saveBoundsFile(f, args->out);
      std::cout << boundsToYaml(f);
      if (!f.coverage.empty()) {
        std::cout << "coverage on " << f.coverage_draws << " held-out draws (" << f.coverage_samples
                  << " samples): fraction of samples whose uncertainty exceeds the bound\n";
        for (const auto& c : f.coverage)
          std::cout << "  " << c.row << ": " << c.exceeded << " / " << c.pairs << " = " << 100.0 * c.fraction()
                    << " %\n";
      }
      return rcbf::cli::kExitOk;
    };
  });
});

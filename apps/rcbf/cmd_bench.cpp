// `rcbf bench qp|dynamics|control|campaign`: the flags and the printing; the measuring code is the bench layer
// (include/rcbf/bench/bench.hpp, src/bench/), which the Google Benchmark programs in bench/ share.
#include "command.hpp"

#include "rcbf/bench/bench.hpp"
#include "rcbf/qp/solver.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

namespace {

int print(const nlohmann::json& j) {
  std::cout << j.dump(2) << "\n";
  return rcbf::cli::kExitOk;
}

void setupBenchQp(CLI::App& app, std::function<int()>& run) {
  auto& bench = rcbf::cli::group(app, "bench", "Benchmarks (JSON on stdout)");
  auto* sub = bench.add_subcommand("qp", "QP solve times: rcbf::qp vs ALGLIB minqp on random problems");
  struct Options {
    rcbf::bench::QpBenchSettings s;
    std::string kernel = "auto";
  };
  auto opt = std::make_shared<Options>();
  sub->add_option("--problems", opt->s.problems, "Problems per size class (fresh data each solve)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--alglib-problems", opt->s.alglib_problems, "How many of them ALGLIB solves too")
      ->check(CLI::PositiveNumber);
  sub->add_option("--passes", opt->s.passes, "Passes; the best is reported")->check(CLI::PositiveNumber);
  sub->add_option("--seed", opt->s.seed, "LCG seed");
  sub->add_option("--walking-problems", opt->s.walking_problems,
                  "At most this many QPs recorded from walking runs (0: skip the walking class)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--terrain-seed", opt->s.terrain_seed, "Terrain seed of the walking runs");
  sub->add_option("--config", opt->s.config,
                  "Experiment config YAML of the walking runs (default: config/experiment.yaml)");
  sub->add_option("--kernel", opt->kernel,
                  "Instruction set of our solver: auto (AVX2 + FMA where the CPU has them), generic or avx2-fma");
  sub->callback([opt, &run] {
    run = [opt] {
      const std::optional<rcbf::qp::Kernel> kernel = rcbf::qp::parseKernel(opt->kernel);
      if (!kernel) throw rcbf::InputError("--kernel: expected auto, generic or avx2-fma, got '" + opt->kernel + "'");
      if (!rcbf::qp::kernelAvailable(*kernel))
        throw rcbf::InputError("--kernel: avx2-fma is not available on this CPU or build (expected auto or generic)");
      opt->s.kernel = *kernel;
      return print(rcbf::bench::benchQp(opt->s));
    };
  });
}

void setupBenchControl(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<rcbf::bench::ControlBenchSettings>();
  CLI::App& bench = rcbf::cli::group(app, "bench", "Benchmarks (timings, never part of the tests)");
  auto* sub = bench.add_subcommand("control", "Control step, walking speed and campaign wall time (JSON)");
  sub->add_option("--runs", args->runs, "runs of the timed campaign")->capture_default_str();
  sub->add_option("--config", args->config, "experiment config YAML (default: config/experiment.yaml)");
  sub->add_flag("--parts", args->parts,
                "the budget instead: the control step and one walk sample in parts (docs/performance.md)");
  sub->callback([&run, args] {
    run = [args] {
      if (args->runs < 1) throw rcbf::cli::InputError("--runs: expected >= 1, got " + std::to_string(args->runs));
      return print(args->parts ? rcbf::bench::benchControlParts(*args) : rcbf::bench::benchControl(*args));
    };
  });
}

void setupBenchCampaign(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<rcbf::bench::CampaignBenchSettings>();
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
      args->program = std::filesystem::read_symlink("/proc/self/exe").string();  // the campaigns run this program
      return print(rcbf::bench::benchCampaign(*args));
    };
  });
}

void setupBenchStress(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<rcbf::bench::StressBenchSettings>();
  CLI::App& bench = rcbf::cli::group(app, "bench", "Benchmarks (timings, never part of the tests)");
  auto* sub = bench.add_subcommand("stress", "Stress-suite throughput on 1 and 2 threads, walks per second (JSON)");
  sub->add_option("--runs", args->runs, "runs per scenario")->capture_default_str();
  sub->add_option("--seed", args->seed, "suite seed")->capture_default_str();
  sub->add_option("--scenario-dir", args->scenario_dir, "the scenarios (as rcbf stress --scenario-dir)")
      ->capture_default_str();
  sub->callback([&run, args] {
    run = [args] {
      if (args->runs < 1) throw rcbf::InputError("--runs: expected at least 1, got " + std::to_string(args->runs));
      return print(rcbf::bench::benchStress(*args));
    };
  });
}

void setupBenchDynamics(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<rcbf::bench::DynamicsBenchSettings>();
  CLI::App& bench = rcbf::cli::group(app, "bench", "Benchmarks (JSON on stdout)");
  auto* sub = bench.add_subcommand("dynamics", "Planar dynamics vs MuJoCo mj_forward on RABBIT (JSON)");
  sub->add_option("--model", args->model, "model file (default: models/rabbit.yaml)");
  sub->add_option("--samples", args->samples, "timing samples (the median is reported)")->capture_default_str();
  sub->add_option("--calls", args->calls, "calls per sample")->capture_default_str();
  sub->add_option("--load", args->load, "torso load, kg")->capture_default_str();
  sub->add_flag("--rotor-inertia", args->rotor_inertia, "with the reflected rotor inertia");
  sub->callback([&run, args] {
    run = [args] {
      if (args->samples < 1) throw rcbf::cli::InputError("--samples: expected >= 1");
      if (args->calls < 1) throw rcbf::cli::InputError("--calls: expected >= 1");
      return print(rcbf::bench::benchDynamics(*args));
    };
  });
}

}  // namespace

// The orders of the five subcommands in `rcbf bench --help`: qp first, then control, campaign, stress, dynamics.
RCBF_COMMAND(300, setupBenchQp);
RCBF_COMMAND(900, setupBenchControl);
RCBF_COMMAND(905, setupBenchCampaign);
RCBF_COMMAND(907, setupBenchStress);
RCBF_COMMAND(910, setupBenchDynamics);

#pragma once
// The benchmarks of rcbf, one home: the measuring code of `rcbf bench qp|dynamics|control|campaign` (each returns
// the JSON object the subcommand prints; apps/rcbf/cmd_bench.cpp only parses the flags and prints) and the fixtures
// the Google Benchmark programs in bench/ share with them. Timings only: never part of the tests' assertions (the
// CLI tests check the fields, not the times). Not installed (like the references it measures against).
#include "rcbf/qp/problem.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace rcbf::bench {

// --- rcbf bench qp (src/bench/bench_qp.cpp) -------------------------------------------------------------------------
struct QpBenchSettings {
  int problems = 2000;          // problems per random size class (fresh data each solve)
  int alglib_problems = 200;    // how many of them ALGLIB solves too
  int passes = 5;               // the best pass is reported
  std::uint64_t seed = 1;       // LCG seed of the random classes
  int walking_problems = 4000;  // at most this many QPs recorded from walking runs (0: no walking class)
  std::uint64_t terrain_seed = 3;
  std::string config;           // experiment config of the walking runs; empty: config/experiment.yaml
  qp::Kernel kernel = qp::Kernel::Auto;  // must be available (qp::kernelAvailable)
};
// rcbf::qp against ALGLIB minqp on the random classes n = 6, 10, 15 (m = 2n) and the walking class: the JSON of
// `rcbf bench qp` (bench, version, method, seed, kernel, timer_overhead_us, clock_ghz_start/_end, classes).
nlohmann::json benchQp(const QpBenchSettings& settings);
// One size class: ours (cold start, one solver set up for the largest problem) on all problems, ALGLIB on the first
// `alglib_count`. The hook for recorded problems too (e.g. the QPs of a walking run): append it to `classes`.
nlohmann::json benchQpProblems(const std::string& name, const std::vector<qp::Problem>& problems, int passes,
                               int alglib_count, qp::Kernel kernel);
// The main QPs of walking runs (nominal with no load, robust with 15 kg): at most max_problems / 2 a run, evenly
// spaced; `runs` gets one entry a run (how far it got, how many QPs it gave).
std::vector<qp::Problem> recordWalkingQps(const std::string& config_path, std::uint64_t terrain_seed,
                                          int max_problems, nlohmann::json& runs);
// `count` random problems n x m of qp::randomBenchProblem from an LCG seeded with `seed` (the random classes).
std::vector<qp::Problem> randomQpProblems(int n, int m, int count, std::uint64_t seed);

// --- rcbf bench dynamics (src/bench/bench_dynamics.cpp) -------------------------------------------------------------
struct DynamicsBenchSettings {
  std::string model;   // model file; empty: the default model
  int samples = 101;   // timing samples (the median is reported), >= 1
  int calls = 2000;    // calls per sample, >= 1
  double load = 0.0;   // torso load, kg
  bool rotor_inertia = false;
};
// Our planar M + h against MuJoCo's mj_forward on the 7-DOF floating RABBIT, RABBIT's stance-phase quantities and
// one MuJoCo plant advance: the JSON of `rcbf bench dynamics`.
nlohmann::json benchDynamics(const DynamicsBenchSettings& settings);
// The random states the dynamics benchmarks cycle through (seed 1, so nothing is cached): floating q, v (7 each),
// stance states x (10) and torques u (4).
struct DynamicsStates {
  std::vector<Eigen::VectorXd> q, v;
  std::vector<walking::Vec10> x;
  std::vector<walking::Vec4> u;
  explicit DynamicsStates(int count = 64);
};

// --- rcbf bench control (src/bench/bench_control.cpp) ---------------------------------------------------------------
struct ControlBenchSettings {
  int runs = 100;      // runs of the timed campaign, >= 1
  std::string config;  // experiment config; empty: config/experiment.yaml
  bool parts = false;  // the budget (benchControlParts) instead
};
// The control step (nominal, robust), a 10-step walk on both plants and a campaign at J = 1, 2: the JSON of
// `rcbf bench control`.
nlohmann::json benchControl(const ControlBenchSettings& settings);
// The budget (src/bench/bench_control_parts.cpp): the control step of nominal and robust in parts (the control
// model's dynamics, factorisation, outputs, swing foot, contact rows, barriers; the controller's validation, terms,
// QP set-up, QP solve, finish), every controller kind's control step in a live walk, and one walk sample in parts
// (read, policy, model, controller, plant = flows + guards + ground reaction + integrator and events, monitor,
// record, step): the JSON of `rcbf bench control --parts`.
nlohmann::json benchControlParts(const ControlBenchSettings& settings);

// --- rcbf bench stress (src/bench/bench_stress.cpp) -----------------------------------------------------------------
struct StressBenchSettings {
  int runs = 20;                                  // runs per scenario, >= 1
  std::uint64_t seed = 1;
  std::string scenario_dir = "config/scenarios";  // as rcbf stress --scenario-dir
};
// The whole stress suite (the suite's controllers) on 1 and 2 threads: walks, wall time, walks per second; the peak
// resident memory: the JSON of `rcbf bench stress`.
nlohmann::json benchStress(const StressBenchSettings& settings);

// --- rcbf bench campaign (src/bench/bench_campaign.cpp) -------------------------------------------------------------
struct CampaignBenchSettings {
  std::string program;  // the rcbf program that runs the campaigns (the CLI passes its own path)
  int runs = 1000;      // >= 1
  int ranks = 2;        // >= 2
  std::uint64_t seed = 1;
  std::string mpirun = "mpirun --allow-run-as-root --oversubscribe";
};
// One campaign on 1 rank and on `ranks` MPI ranks, each a child process timed from outside: the JSON of
// `rcbf bench campaign`. rcbf::InputError when a child fails.
nlohmann::json benchCampaign(const CampaignBenchSettings& settings);

}  // namespace rcbf::bench

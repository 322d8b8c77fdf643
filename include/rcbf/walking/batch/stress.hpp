#pragma once
// The stress suite: named scenarios, each an experiment config (config/scenarios/<name>.yaml, usually
// `base: ../experiment.yaml` plus the overrides of its uncertainty set), each run as a campaign (campaign.hpp) into
// DIR/<name>/ with every chosen controller, summarised in DIR/stress.json and DIR/stress.md with 95 % Wilson
// intervals. Results depend only on the seed, the runs and the scenario files, never on the worker count, the MPI
// ranks (`mpirun -np K rcbf stress`) or the shards (`--shard I/K`, joined by mergeStress).
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/walk/controller_kind.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/batch/wilson.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rcbf::walking {

struct StressSettings {
  int runs = 100;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::vector<std::string> scenarios;  // names; empty = every *.yaml in scenario_dir (defaultScenarioOrder)
  std::vector<ControllerKind> controllers{ControllerKind::Nominal, ControllerKind::Robust, ControllerKind::Adaptive};
  std::string scenario_dir = "config/scenarios";  // relative: to the working folder, else to the source tree
  std::string out_dir;
  bool resume = false;
  ProgressCallback on_progress;  // each scenario opened (Kind::Message), then each record (one bar over the suite)
  Shard shard;  // run only this slice of every scenario's runs (campaign.hpp); join the shards with mergeStress
  int stop_after = -1;  // test hook: stop after this many new records over the suite (>= 0), leaving it unfinished
  void validate() const;  // rcbf::InputError naming the flag
};

// The scenario names of a folder: paper, heavy, anywhere, parameters, wide, all (those present), then the other
// *.yaml files alphabetically.
std::vector<std::string> scenarioNames(const std::string& dir);

struct ScenarioResult {
  std::string name;
  std::string file;
  ExperimentConfig config;
  CampaignResult campaign;
};

// Validates the settings and loads every scenario (in settings.scenarios' order, or scenarioNames'): a bad file stops
// the suite before any run (rcbf::InputError naming the file and the field). The results have no campaign yet.
std::vector<ScenarioResult> loadScenarios(const StressSettings& settings);

// walkWorkers of each loaded scenario's config, in order (factory c runs the items of scenario c).
std::vector<WorkerFactory> scenarioWorkers(const std::vector<ScenarioResult>& scenarios,
                                           const std::vector<ControllerKind>& kinds);

// Runs loaded scenarios as one pool of work: every scenario's campaign opened into out_dir/<name>/ first
// (campaign.json, runs.csv, --resume: CampaignRun), their items joined in scenario order (joinQueues: no scenario
// waits for the last runs of the one before) and run by `executor` (default: runOnThreads(settings.jobs,
// scenarioWorkers(scenarios))), each campaign finished (summary.json), then out_dir/stress.json and out_dir/stress.md
// (only when every scenario is complete). Progress through settings.on_progress: the scenarios, then the records.
std::vector<ScenarioResult> runStress(const StressSettings& settings, std::vector<ScenarioResult> scenarios,
                                      const CampaignExecutor& executor = {});
// runStress(settings, loadScenarios(settings)).
std::vector<ScenarioResult> runStress(const StressSettings& settings);

// Joins the finished shards of one stress suite (folders written by `rcbf stress --shard I/K`) into out_dir, as the
// unsharded suite writes it: each scenario's shards merged as mergeCampaigns does (runs.csv sorted by run and
// controller, campaign.json, summary.json), then stress.json and stress.md, equal to the unsharded suite's (the
// shards' version and qp_kernel; the first folder's scenario_dir and scenario file names). Checks everything
// before it writes a file, each failure one rcbf::InputError line naming the folder: every folder a finished suite
// (stress.json); one suite (seed, runs, controllers, version, qp_kernel: "foreign shard"); the same scenarios in
// the same order, each with its folder ("missing scenario"); then per scenario mergeCampaigns' checks (foreign
// config, overlap, gap). Returns the merged scenarios (config: the recorded one is not re-read: name, file and
// campaign only).
std::vector<ScenarioResult> mergeStress(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

// stress.json and stress.md of a suite's results.
std::string stressJson(const StressSettings& settings, const std::vector<ScenarioResult>& results);
std::string stressMarkdown(const StressSettings& settings, const std::vector<ScenarioResult>& results);

// A one-line description of a config's uncertainty set, e.g. "load 5-15 kg at torso_com; steps 0.35-0.55 m".
std::string describeSet(const ExperimentConfig& config);

}  // namespace rcbf::walking

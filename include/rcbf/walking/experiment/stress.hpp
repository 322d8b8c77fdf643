#pragma once
// The stress suite (issue 15): named scenarios, each an experiment config (config/scenarios/<name>.yaml, usually
// `base: ../experiment.yaml` plus the overrides of its uncertainty set), each run as a campaign (campaign.hpp) into
// DIR/<name>/ with every chosen controller, summarised in DIR/stress.json and DIR/stress.md with 95 % Wilson
// intervals. Results depend only on the seed, the runs and the scenario files, never on the worker count.
#include "rcbf/walking/experiment/campaign.hpp"
#include "rcbf/walking/experiment/controller_kind.hpp"
#include "rcbf/walking/experiment/experiment_config.hpp"
#include "rcbf/walking/experiment/wilson.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rcbf::walking {

struct StressSettings {
  int runs = 100;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::vector<std::string> scenarios;  // names; empty = every *.yaml in scenario_dir (defaultScenarioOrder)
  std::vector<std::string> controllers{toString(ControllerKind::Nominal), toString(ControllerKind::Robust),
                                       toString(ControllerKind::Adaptive)};
  std::string scenario_dir = "config/scenarios";  // relative: to the working folder, else to the source tree
  std::string out_dir;
  bool resume = false;
  bool progress = true;
  Shard shard;  // run only this slice of every scenario's runs (campaign.hpp); join DIR/<scenario> with mergeCampaigns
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

// Loads every scenario first (a bad file stops the suite before any run: rcbf::InputError naming the file
// and the field), then runs each as a campaign into out_dir/<name>/, then writes out_dir/stress.json and
// out_dir/stress.md (only when every scenario is complete). Progress on stderr.
std::vector<ScenarioResult> runStress(const StressSettings& settings);

// stress.json and stress.md of a suite's results.
std::string stressJson(const StressSettings& settings, const std::vector<ScenarioResult>& results);
std::string stressMarkdown(const StressSettings& settings, const std::vector<ScenarioResult>& results);

// A one-line description of a config's uncertainty set, e.g. "load 5-15 kg at torso_com; steps 0.35-0.55 m".
std::string describeSet(const ExperimentConfig& config);

}  // namespace rcbf::walking

#pragma once
// Shared by stress.cpp and stress_merge.cpp (not installed): stress.json and stress.md from one summary of a suite,
// so that a merged suite writes exactly what the unsharded one writes.
#include "campaign_files.hpp"

#include "rcbf/walking/batch/stress.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rcbf::walking::detail {

// What stress.json and stress.md say: the suite's identity and, per scenario, its recorded description and counts.
struct SuiteSummary {
  std::string version, qp_kernel;
  std::uint64_t seed = 0;
  int runs = 0;
  Shard shard;
  std::vector<std::string> controllers;
  std::string scenario_dir;
  struct Scenario {
    std::string name, file, set, bounds;
    nlohmann::json config;  // toJson(config), with its file name
    std::map<std::string, ControllerSummary> controllers;
  };
  std::vector<Scenario> scenarios;
};

// The summary of a suite this build ran (its version and QP kernel).
SuiteSummary suiteSummary(const StressSettings& settings, const std::vector<ScenarioResult>& results);
// stress.json (dump(2), without the final newline) and stress.md.
std::string stressJson(const SuiteSummary& suite);
std::string stressMarkdown(const SuiteSummary& suite);

}  // namespace rcbf::walking::detail

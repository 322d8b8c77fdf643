#pragma once
// Shared by campaign.cpp, campaign_merge.cpp and the stress suite's files (not installed): the runs.csv header, campaign.json and
// summary.json, so that a merged campaign writes exactly what an unsharded one writes.
#include "rcbf/walking/batch/campaign.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace rcbf::walking::detail {

// The first line of runs.csv: runColumns() joined by commas.
std::string runsHeader();

// campaign.json: seed, runs, controllers (in the order given), config (without its file name `source`) and, unless
// whole, shard {index, count}. Written with dump(2); --resume compares the text.
nlohmann::json campaignIdentity(std::uint64_t seed, int runs, const std::vector<std::string>& controllers,
                                nlohmann::json config, const Shard& shard);

// summary.json: version, qp_kernel, seed, runs, config (as given), shard unless whole, and per controller runs,
// successes, success_rate, wilson95 [lo, hi] (wilson.hpp, 95 %) and failures by reason. Written with dump(2).
nlohmann::json summaryJson(const std::string& version, const std::string& qp_kernel, std::uint64_t seed, int runs,
                           const nlohmann::json& config, const Shard& shard,
                           const std::map<std::string, ControllerSummary>& controllers);

// A campaign merge checked (planMerge: every check of mergeCampaigns, each failure one rcbf::InputError line
// naming the folder; writes nothing) and then written (writeMerge: runs.csv sorted, campaign.json, summary.json).
struct MergePlan {
  std::uint64_t seed = 0;
  int runs = 0;
  std::vector<std::string> controllers;
  nlohmann::json identity_config;  // campaign.json's config (without its file name)
  nlohmann::json summary_config;   // summary.json's config (with it), of the first folder
  std::string version, qp_kernel;  // of the shards (all equal)
  std::vector<RunRecord> records;  // sorted by (run, controller)
};
MergePlan planMerge(const std::vector<std::string>& shard_dirs, const std::string& out_dir);
CampaignResult writeMerge(const MergePlan& plan, const std::string& out_dir);

// The Progress of a record: `done` of `total`, the live counts, the elapsed time and the ETA.
Progress recordProgress(const std::string& label, int done, int total,
                        const std::map<std::string, ControllerSummary>& live, double elapsed_s);

}  // namespace rcbf::walking::detail

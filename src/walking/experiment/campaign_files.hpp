#pragma once
// Shared by campaign.cpp and campaign_merge.cpp (not installed): the runs.csv header, campaign.json and
// summary.json, so that a merged campaign writes exactly what an unsharded one writes.
#include "rcbf/walking/experiment/campaign.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>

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

}  // namespace rcbf::walking::detail

// `rcbf campaign merge`: the shards of one campaign joined into the folder the unsharded campaign would write.
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/plant/terrain.hpp"

#include "campaign_files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace rcbf::walking {
namespace fs = std::filesystem;

namespace {

struct ShardFolder {
  std::string dir;
  nlohmann::json identity;  // campaign.json without its shard
  nlohmann::json summary;   // summary.json
  Shard shard;
  std::vector<RunRecord> records;
};

nlohmann::json readJson(const fs::path& path, const std::string& dir, const char* what) {
  if (!fs::exists(path))
    throw rcbf::InputError(dir + ": no " + path.filename().string() + " (" + what + ")");
  std::ifstream in(path);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw rcbf::InputError(path.string() + ": not a JSON file");
  }
}

Shard shardOf(const nlohmann::json& j, const std::string& path) {
  if (!j.contains("shard")) return {};
  try {
    Shard s;
    s.index = j.at("shard").at("index").get<int>();
    s.count = j.at("shard").at("count").get<int>();
    if (s.count >= 1 && s.index >= 0 && s.index < s.count) return s;
  } catch (const nlohmann::json::exception&) {
  }
  throw rcbf::InputError(path + ": shard: expected {index: I, count: K} with 0 <= I < K");
}

ShardFolder readShard(const std::string& dir) {
  ShardFolder f;
  f.dir = dir;
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw rcbf::InputError(dir + ": expected a campaign folder (rcbf campaign --out)");
  f.identity = readJson(d / "campaign.json", dir, "not a campaign folder");
  f.shard = shardOf(f.identity, (d / "campaign.json").string());
  f.identity.erase("shard");
  for (const char* key : {"seed", "runs", "controllers", "config"})
    if (!f.identity.contains(key))
      throw rcbf::InputError((d / "campaign.json").string() + ": " + key + ": missing (not a campaign.json)");
  f.summary = readJson(d / "summary.json", dir,
                       ("shard " + toString(f.shard) + " is unfinished: complete it with rcbf campaign --resume").c_str());
  f.records = readRuns((d / "runs.csv").string());
  return f;
}

// The first place two JSON values differ, as a JSON pointer ("/plant/kind"), for the error message.
std::string firstDifference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json patch = nlohmann::json::diff(a, b);
  return patch.empty() ? std::string("/") : patch.front().value("path", std::string("/"));
}

std::string text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// j[key], or null when j has no such key.
nlohmann::json field(const nlohmann::json& j, const char* key) { return j.contains(key) ? j.at(key) : nlohmann::json(); }

// One campaign: the same identity (seed, runs, controllers, config with its plant) and the same build.
void checkSameCampaign(const ShardFolder& first, const ShardFolder& f) {
  const auto foreign = [&](const std::string& what) {
    return rcbf::InputError(f.dir + ": foreign shard: " + what + " as in " + first.dir);
  };
  for (const char* key : {"seed", "runs", "controllers"})
    if (f.identity.at(key) != first.identity.at(key))
      throw foreign(std::string(key) + " " + text(f.identity.at(key)) + ", expected " + text(first.identity.at(key)));
  if (f.identity.at("config") != first.identity.at("config")) {
    const std::string at = firstDifference(first.identity.at("config"), f.identity.at("config"));
    throw foreign("config differs at " + at + (at.rfind("/plant", 0) == 0 ? " (another plant)" : ""));
  }
  for (const char* key : {"version", "qp_kernel"})
    if (field(f.summary, key) != field(first.summary, key))
      throw foreign(std::string(key) + " " + text(field(f.summary, key)) + ", expected " +
                    text(field(first.summary, key)));
}

}  // namespace

namespace detail {

MergePlan planMerge(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw rcbf::InputError("campaign merge: expected one or more shard folders");
  if (out_dir.empty()) throw rcbf::InputError("--out: expected an output directory");
  std::vector<ShardFolder> shards;
  for (const auto& d : shard_dirs) {
    if (fs::exists(out_dir) && fs::exists(d) && fs::equivalent(d, out_dir))
      throw rcbf::InputError("--out: must be a new folder, not the shard folder " + d);
    shards.push_back(readShard(d));
  }
  const ShardFolder& first = shards.front();
  for (const auto& f : shards) checkSameCampaign(first, f);
  const std::uint64_t seed = first.identity.at("seed").get<std::uint64_t>();
  const int runs = first.identity.at("runs").get<int>();
  const auto controllers = first.identity.at("controllers").get<std::vector<std::string>>();

  // No shard twice, then no (run, controller) in two folders; every record in its shard's slice, with its draw.
  for (std::size_t a = 0; a < shards.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (shards[a].shard.index == shards[b].shard.index && shards[a].shard.count == shards[b].shard.count)
        throw rcbf::InputError("overlap: " + shards[a].dir + " is shard " + toString(shards[a].shard) + ", like " +
                               shards[b].dir);
  std::map<std::pair<int, std::string>, std::string> owner;
  std::vector<RunRecord> records;
  for (const auto& f : shards)
    for (const auto& r : f.records) {
      const std::string name = toString(r.controller);
      const std::string what = "run " + std::to_string(r.run) + " (" + name + ")";
      if (r.run < 0 || r.run >= runs || !f.shard.holds(r.run) ||
          std::find(controllers.begin(), controllers.end(), name) == controllers.end())
        throw rcbf::InputError(f.dir + "/runs.csv: " + what + " is not in shard " + toString(f.shard) + " of " +
                               std::to_string(runs) + " runs");
      if (r.seed != deriveSeed(seed, static_cast<std::uint64_t>(r.run)))
        throw rcbf::InputError(f.dir + "/runs.csv: " + what + ": seed " + std::to_string(r.seed) +
                               " is not the campaign's draw");
      const auto [it, fresh] = owner.insert({{r.run, name}, f.dir});
      if (!fresh) throw rcbf::InputError("overlap: " + what + " is in " + it->second + " and in " + f.dir);
      records.push_back(r);
    }
  for (int i = 0; i < runs; ++i)
    for (const auto& c : controllers)
      if (!owner.count({i, c})) {
        std::string hint;
        const int k = first.shard.count;
        if (std::all_of(shards.begin(), shards.end(), [&](const ShardFolder& f) { return f.shard.count == k; }))
          hint = ": shard " + std::to_string(i % k) + "/" + std::to_string(k) + " is missing";
        throw rcbf::InputError("gap: run " + std::to_string(i) + " (" + c + ") is in none of the " +
                               std::to_string(shards.size()) + " folders" + hint);
      }

  std::sort(records.begin(), records.end(), recordBefore);
  MergePlan plan;
  plan.seed = seed;
  plan.runs = runs;
  plan.controllers = controllers;
  plan.identity_config = first.identity.at("config");
  plan.summary_config = first.summary.contains("config") ? first.summary.at("config") : first.identity.at("config");
  plan.version = first.summary.value("version", std::string());
  plan.qp_kernel = first.summary.value("qp_kernel", std::string());
  plan.records = std::move(records);
  return plan;
}

CampaignResult writeMerge(const MergePlan& plan, const std::string& out_dir) {
  CampaignResult result;
  result.records = plan.records;
  result.controllers = summarise(plan.records);
  result.complete = true;

  const fs::path dir(out_dir);
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "runs.csv", std::ios::trunc);
    out << runsHeader() << '\n';
    for (const auto& r : plan.records) out << formatRunLine(r) << '\n';
    if (!out) throw rcbf::InputError((dir / "runs.csv").string() + ": cannot write");
  }
  std::ofstream(dir / "campaign.json", std::ios::trunc)
      << campaignIdentity(plan.seed, plan.runs, plan.controllers, plan.identity_config, Shard{}).dump(2);
  std::ofstream(dir / "summary.json", std::ios::trunc)
      << summaryJson(plan.version, plan.qp_kernel, plan.seed, plan.runs, plan.summary_config, Shard{},
                     result.controllers)
             .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)  // as runCampaign writes it
      << '\n';
  return result;
}

}  // namespace detail

CampaignResult mergeCampaigns(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  return detail::writeMerge(detail::planMerge(shard_dirs, out_dir), out_dir);
}

}  // namespace rcbf::walking

// `rcbf stress merge`: the shards of one stress suite joined into the folder the unsharded suite would write.
#include "rcbf/walking/batch/stress.hpp"

#include "stress_files.hpp"

#include "rcbf/core/input_error.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rcbf::walking {
namespace fs = std::filesystem;

namespace {

struct StressFolder {
  std::string dir;
  nlohmann::json stress;  // stress.json
  std::vector<std::string> order;
};

std::string text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

StressFolder readStressFolder(const std::string& dir) {
  StressFolder f;
  f.dir = dir;
  const fs::path d(dir), path = fs::path(dir) / "stress.json";
  if (!fs::is_directory(d)) throw rcbf::InputError(dir + ": expected a stress suite folder (rcbf stress --out)");
  if (!fs::exists(path))
    throw rcbf::InputError(dir + ": no stress.json (not a stress suite folder, or an unfinished one: complete it "
                                 "with rcbf stress --resume)");
  std::ifstream in(path);
  try {
    f.stress = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw rcbf::InputError(path.string() + ": not a JSON file");
  }
  for (const char* key : {"version", "qp_kernel", "seed", "runs", "controllers", "scenario_dir", "order", "scenarios"})
    if (!f.stress.contains(key))
      throw rcbf::InputError(path.string() + ": " + key + ": missing (not a stress.json)");
  try {
    f.order = f.stress.at("order").get<std::vector<std::string>>();
    for (const auto& n : f.order)
      for (const char* key : {"file", "set", "bounds", "config"})
        if (!f.stress.at("scenarios").at(n).contains(key))
          throw rcbf::InputError(path.string() + ": scenarios." + n + "." + key + ": missing (not a stress.json)");
  } catch (const nlohmann::json::exception&) {
    throw rcbf::InputError(path.string() + ": order: expected the scenario names of scenarios");
  }
  return f;
}

// One suite: the same seed, runs, controllers and build; the same scenarios in the same order, each with its folder.
void checkSameSuite(const StressFolder& first, const StressFolder& f) {
  const auto foreign = [&](const std::string& what) {
    return rcbf::InputError(f.dir + ": foreign shard: " + what + " as in " + first.dir);
  };
  for (const char* key : {"seed", "runs", "controllers", "version", "qp_kernel"})
    if (f.stress.at(key) != first.stress.at(key))
      throw foreign(std::string(key) + " " + text(f.stress.at(key)) + ", expected " + text(first.stress.at(key)));
  for (const auto& n : first.order)
    if (std::find(f.order.begin(), f.order.end(), n) == f.order.end())
      throw rcbf::InputError(f.dir + ": missing scenario '" + n + "' (its stress.json has " + joined(f.order) +
                             ", " + first.dir + "'s " + joined(first.order) + ")");
  for (const auto& n : f.order)
    if (std::find(first.order.begin(), first.order.end(), n) == first.order.end())
      throw foreign("scenario '" + n + "' is not in the suite " + joined(first.order));
  if (f.order != first.order) throw foreign("scenario order " + joined(f.order) + ", expected " + joined(first.order));
  for (const auto& n : f.order)
    if (!fs::is_directory(fs::path(f.dir) / n))
      throw rcbf::InputError(f.dir + ": missing scenario '" + n + "' (its stress.json has it, " +
                             (fs::path(f.dir) / n).string() + " is not a folder)");
}

}  // namespace

std::vector<ScenarioResult> mergeStress(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw rcbf::InputError("stress merge: expected one or more shard folders");
  if (out_dir.empty()) throw rcbf::InputError("--out: expected an output directory");
  std::vector<StressFolder> shards;
  for (const auto& d : shard_dirs) {
    if (fs::exists(out_dir) && fs::exists(d) && fs::equivalent(d, out_dir))
      throw rcbf::InputError("--out: must be a new folder, not the shard folder " + d);
    shards.push_back(readStressFolder(d));
  }
  const StressFolder& first = shards.front();
  for (const auto& f : shards) checkSameSuite(first, f);

  // Every scenario checked (mergeCampaigns' checks) before any file is written.
  std::vector<detail::MergePlan> plans;
  for (const auto& n : first.order) {
    std::vector<std::string> dirs;
    for (const auto& f : shards) dirs.push_back((fs::path(f.dir) / n).string());
    plans.push_back(detail::planMerge(dirs, (fs::path(out_dir) / n).string()));
  }

  detail::SuiteSummary suite;
  const nlohmann::json& j = first.stress;
  suite.version = j.at("version").get<std::string>();
  suite.qp_kernel = j.at("qp_kernel").get<std::string>();
  suite.seed = j.at("seed").get<std::uint64_t>();
  suite.runs = j.at("runs").get<int>();
  suite.controllers = j.at("controllers").get<std::vector<std::string>>();
  suite.scenario_dir = j.at("scenario_dir").get<std::string>();
  std::vector<ScenarioResult> results;
  fs::create_directories(out_dir);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const std::string& n = first.order[i];
    const nlohmann::json& s = j.at("scenarios").at(n);
    ScenarioResult r;
    r.name = n;
    r.file = s.at("file").get<std::string>();
    r.campaign = detail::writeMerge(plans[i], (fs::path(out_dir) / n).string());
    suite.scenarios.push_back({n, r.file, s.at("set").get<std::string>(), s.at("bounds").get<std::string>(),
                               s.at("config"), r.campaign.controllers});
    results.push_back(std::move(r));
  }
  std::ofstream(fs::path(out_dir) / "stress.json", std::ios::trunc) << detail::stressJson(suite) << "\n";
  std::ofstream(fs::path(out_dir) / "stress.md", std::ios::trunc) << detail::stressMarkdown(suite);
  return results;
}

}  // namespace rcbf::walking

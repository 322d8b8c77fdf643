// The stress suite: scenarios as campaigns run as one pool of work, stress.json and stress.md.
#include "rcbf/walking/batch/stress.hpp"

#include "stress_files.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"

#include "rcbf/qp/solver.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/walk/walk_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace fs = std::filesystem;

namespace {

fs::path scenarioDir(const std::string& dir) { return fs::path(rcbf::resolveDataPath(dir)); }

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

void StressSettings::validate() const {
  if (runs < 1 || runs > 100000) throw rcbf::InputError("--runs: expected 1..100000, got " + std::to_string(runs));
  if (jobs < 1 || jobs > 256) throw rcbf::InputError("--jobs: expected 1..256, got " + std::to_string(jobs));
  if (out_dir.empty()) throw rcbf::InputError("--out: expected an output directory");
  std::set<std::string> seen;
  for (const auto& s : scenarios) {
    if (s.empty() || s.find('/') != std::string::npos || s.find('.') != std::string::npos)
      throw rcbf::InputError("--scenarios: expected scenario names (files " + scenario_dir +
                             "/<name>.yaml), got '" + s + "'");
    if (!seen.insert(s).second) throw rcbf::InputError("--scenarios: '" + s + "' given twice");
  }
  CampaignSettings c;
  c.runs = runs;
  c.controllers = controllers;
  c.out_dir = out_dir;
  c.shard = shard;
  c.validate();
}

std::vector<std::string> scenarioNames(const std::string& dir) {
  const fs::path d = scenarioDir(dir);
  if (!fs::is_directory(d)) throw rcbf::InputError("--scenario-dir: expected a folder, got '" + dir + "'");
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(d))
    if (e.is_regular_file() && e.path().extension() == ".yaml") found.push_back(e.path().stem().string());
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (const char* n : {"paper", "heavy", "anywhere", "parameters", "wide", "all"})
    if (std::find(found.begin(), found.end(), n) != found.end()) out.push_back(n);
  for (const auto& n : found)
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  return out;
}

std::string describeSet(const ExperimentConfig& c) {
  std::ostringstream s;
  s << "load " << c.load_min << "-" << c.load_max << " kg at ";
  if (c.load_position_max)
    s << "U[" << *c.load_position << ", " << *c.load_position_max << "] m";
  else if (c.load_position)
    s << *c.load_position << " m";
  else
    s << "the torso COM";
  if (c.link_errors.any())
    s << "; links: mass +-" << 100 * c.link_errors.mass << " %, inertia +-" << 100 * c.link_errors.inertia
      << " %, COM +-" << 100 * c.link_errors.com << " %";
  s << "; steps " << c.terrain.step_min << "-" << c.terrain.step_max << " m";
  if (c.plant.kind == PlantKind::Mujoco) {  // the contact, drawn (U[min, max]) or the plant's
    const MujocoSettings& m = c.plant.mujoco;
    auto part = [&](const char* what, const std::optional<ContactRange>& r, double fixed, const char* unit) {
      s << ", " << what << " ";
      if (r && r->max > r->min)
        s << "U[" << r->min << ", " << r->max << "]";
      else
        s << (r ? r->min : fixed);
      s << unit;
    };
    s << "; MuJoCo contact:";
    part("time constant", c.contact.timeconst, m.timeconst, " s");
    part("damping ratio", c.contact.dampratio, m.dampratio, "");
    part("friction", c.contact.friction, m.friction, "");
    if (c.contact.foot_radius) part("foot radius", c.contact.foot_radius, m.foot_radius, " m");
  }
  return s.str();
}

std::vector<ScenarioResult> loadScenarios(const StressSettings& settings) {
  settings.validate();
  const std::vector<std::string> names =
      settings.scenarios.empty() ? scenarioNames(settings.scenario_dir) : settings.scenarios;
  if (names.empty()) throw rcbf::InputError("--scenario-dir: no *.yaml scenario in '" + settings.scenario_dir + "'");
  std::vector<ScenarioResult> results;
  const fs::path dir = scenarioDir(settings.scenario_dir);
  for (const auto& n : names) {  // every file first: a bad one stops the suite before any run
    const fs::path file = dir / (n + ".yaml");
    if (!fs::exists(file))
      throw rcbf::InputError("--scenarios: no scenario '" + n + "' (" +
                             (fs::path(settings.scenario_dir) / (n + ".yaml")).string() + " not found)");
    ScenarioResult r;
    r.name = n;
    r.file = (fs::path(settings.scenario_dir) / (n + ".yaml")).string();
    r.config = loadExperimentConfig(file.string());
    r.config.source = r.file;
    r.config.validate();
    results.push_back(std::move(r));
  }
  return results;
}

std::vector<WorkerFactory> scenarioWorkers(const std::vector<ScenarioResult>& scenarios,
                                           const std::vector<ControllerKind>& kinds) {
  std::vector<WorkerFactory> f;
  for (const auto& r : scenarios) f.push_back(walkWorkers(r.config, kinds));
  return f;
}

std::vector<ScenarioResult> runStress(const StressSettings& settings) {
  return runStress(settings, loadScenarios(settings));
}

std::vector<ScenarioResult> runStress(const StressSettings& settings, std::vector<ScenarioResult> results,
                                      const CampaignExecutor& executor) {
  settings.validate();
  fs::create_directories(settings.out_dir);
  // Every scenario's campaign opened first (a --resume of another suite stops it before any run), progress per suite.
  std::vector<std::unique_ptr<CampaignRun>> runs;
  for (const ScenarioResult& r : results) {
    CampaignSettings c;
    c.runs = settings.runs;
    c.seed = settings.seed;
    c.jobs = settings.jobs;
    c.controllers = settings.controllers;
    c.out_dir = (fs::path(settings.out_dir) / r.name).string();
    c.resume = settings.resume;
    c.shard = settings.shard;
    runs.push_back(std::make_unique<CampaignRun>(c, r.config));
  }
  struct Suite {
    std::mutex mutex;  // taken before a campaign's own (deliver); next() takes none of it
    std::atomic<bool> stop{false};
    int done = 0, total = 0, new_records = 0, pending = 0;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  } suite;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    suite.done += runs[i]->done();
    suite.total += runs[i]->total();
    suite.pending += runs[i]->pending();
    if (settings.on_progress) {
      std::ostringstream line;
      line << "stress: scenario " << i + 1 << "/" << results.size() << " " << results[i].name << " ("
           << describeSet(results[i].config) << ", bounds " << results[i].config.bounds << "): "
           << runs[i]->pending() << " of " << runs[i]->total() << " records to run";
      Progress p;
      p.kind = Progress::Kind::Message;
      p.message = line.str();
      settings.on_progress(p);
    }
  }
  std::vector<WorkQueue> queues;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const CampaignRun& run = *runs[i];
    std::size_t width = 0;  // labels of one width: a bar redrawn in place leaves no characters of a longer one
    for (const auto& r : results) width = std::max(width, r.name.size());
    std::string label = "stress " + results[i].name;
    label.resize(7 + width + 1, ' ');
    WorkQueue q;
    q.next = [&suite, &run]() -> std::optional<WorkItem> {
      if (suite.stop) return std::nullopt;
      return run.queue().next();
    };
    q.deliver = [&suite, &run, &settings, label](int, const RunRecord& r) {
      std::lock_guard<std::mutex> lock(suite.mutex);
      if (suite.stop || !run.queue().deliver(0, r)) return false;
      ++suite.done;
      ++suite.new_records;
      if (settings.on_progress)
        settings.on_progress(detail::recordProgress(
            label, suite.done, suite.total, run.live(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - suite.t0).count()));
      if (settings.stop_after >= 0 && suite.new_records >= settings.stop_after) suite.stop = true;
      return !suite.stop;
    };
    queues.push_back(std::move(q));
  }
  const WorkQueue joined = joinQueues(std::move(queues));
  if (executor)
    executor(joined);
  else
    runOnThreads(std::min(settings.jobs, std::max(1, suite.pending)), scenarioWorkers(results, settings.controllers), joined);
  for (std::size_t i = 0; i < runs.size(); ++i) results[i].campaign = runs[i]->finish();

  const bool complete =
      std::all_of(results.begin(), results.end(), [](const ScenarioResult& r) { return r.campaign.complete; });
  if (complete) {
    std::ofstream(fs::path(settings.out_dir) / "stress.json", std::ios::trunc) << stressJson(settings, results) << "\n";
    std::ofstream(fs::path(settings.out_dir) / "stress.md", std::ios::trunc) << stressMarkdown(settings, results);
  }
  return results;
}

namespace detail {

SuiteSummary suiteSummary(const StressSettings& settings, const std::vector<ScenarioResult>& results) {
  SuiteSummary s;
  s.version = std::string(kVersion) + " (" + kGitDescribe + ")";
  s.qp_kernel = qp::toString(qp::autoKernel());
  s.seed = settings.seed;
  s.runs = settings.runs;
  s.shard = settings.shard;
  s.controllers = names(settings.controllers);
  s.scenario_dir = settings.scenario_dir;
  for (const auto& r : results)
    s.scenarios.push_back({r.name, r.file, describeSet(r.config), r.config.bounds,
                           nlohmann::json::parse(toJson(r.config)), r.campaign.controllers});
  return s;
}

std::string stressJson(const SuiteSummary& suite) {
  nlohmann::json j;
  j["version"] = suite.version;
  j["qp_kernel"] = suite.qp_kernel;
  j["seed"] = suite.seed;
  j["runs"] = suite.runs;
  if (!suite.shard.whole()) j["shard"] = {{"index", suite.shard.index}, {"count", suite.shard.count}};
  j["controllers"] = suite.controllers;
  j["scenario_dir"] = suite.scenario_dir;
  j["order"] = nlohmann::json::array();
  for (const auto& r : suite.scenarios) {
    j["order"].push_back(r.name);
    auto& s = j["scenarios"][r.name];
    s["file"] = r.file;
    s["set"] = r.set;
    s["bounds"] = r.bounds;
    s["config"] = r.config;
    s["seed"] = suite.seed;
    s["runs"] = suite.runs;
    for (const auto& [name, c] : r.controllers) {
      auto& o = s["controllers"][name];
      const Interval w = wilsonInterval(c.successes, c.runs);
      o["runs"] = c.runs;
      o["successes"] = c.successes;
      o["success_rate"] = c.success_rate;
      o["wilson95"] = {w.lo, w.hi};
      o["failures"] = nlohmann::json::object();
      for (const auto& [reason, n] : c.failures) o["failures"][reason] = n;
    }
  }
  return j.dump(2);
}

std::string stressMarkdown(const SuiteSummary& suite) {
  std::ostringstream m;
  m << "# Stress suite\n\n"
    << suite.runs << " runs per scenario"
    << (suite.shard.whole() ? std::string() : " (of them shard " + toString(suite.shard) + ": the runs i with i mod " +
                                                  std::to_string(suite.shard.count) + " = " +
                                                  std::to_string(suite.shard.index) + ")")
    << ", seed " << suite.seed << ", rcbf " << suite.version
    << ". Success rate with its 95 % Wilson interval; failure reasons by count.\n\n"
    << "| scenario | uncertainty set | bounds | controller | success | 95 % interval | failures |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const auto& r : suite.scenarios)
    for (const auto& name : suite.controllers) {
      auto it = r.controllers.find(name);
      if (it == r.controllers.end()) continue;
      const ControllerSummary& c = it->second;
      const Interval w = wilsonInterval(c.successes, c.runs);
      std::string f;
      for (const auto& [reason, n] : c.failures) f += (f.empty() ? "" : ", ") + reason + " " + std::to_string(n);
      m << "| " << r.name << " | " << r.set << " | " << r.bounds << " | " << name << " | " << c.successes << "/"
        << c.runs << " (" << fmt("%.0f", 100.0 * c.success_rate) << " %) | " << fmt("%.1f", 100.0 * w.lo) << "-"
        << fmt("%.1f", 100.0 * w.hi) << " % | " << (f.empty() ? "-" : f) << " |\n";
    }
  return m.str();
}

}  // namespace detail

std::string stressJson(const StressSettings& settings, const std::vector<ScenarioResult>& results) {
  return detail::stressJson(detail::suiteSummary(settings, results));
}

std::string stressMarkdown(const StressSettings& settings, const std::vector<ScenarioResult>& results) {
  return detail::stressMarkdown(detail::suiteSummary(settings, results));
}

}  // namespace rcbf::walking

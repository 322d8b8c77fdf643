// The stepping-stone campaign: draws, worker threads, runs.csv, resume and summary.json.
#include "rcbf/walking/batch/campaign.hpp"

#include "campaign_files.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/walk/controller_kind.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/walking/batch/wilson.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string_view>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>

#include <stdexcept>
#include <thread>

namespace rcbf::walking {
namespace fs = std::filesystem;

RunDraw drawRun(std::uint64_t campaign_seed, int index, const ExperimentConfig& config) {
  RunDraw d = drawOfSeed(deriveSeed(campaign_seed, static_cast<std::uint64_t>(index)), config);
  d.index = index;
  return d;
}

RunDraw drawOfSeed(std::uint64_t run_seed, const ExperimentConfig& config) {
  RunDraw d;
  d.seed = run_seed;
  const TruthDraw t = drawTruth(d.seed, config);
  d.load = t.load;
  d.load_position = t.load_position;
  d.link_errors = t.link_errors;
  d.contact = t.contact;
  return d;
}

const std::vector<std::string>& runColumns() {
  static const std::vector<std::string> c{
      "run", "seed", "load", "mean_step", "controller", "success", "reason", "fail_time", "fail_step", "fail_value",
      "fail_margin", "steps", "min_landing_margin", "min_h1", "min_h2", "min_normal_ratio", "max_friction_ratio",
      "max_abs_u", "qp_fallbacks", "sim_time", "load_position", "link_error_max", "link_hash", "plant", "max_slip",
      "max_height_change", "contact_timeconst", "contact_dampratio", "contact_friction", "foot_radius",
      "torso_bias", "gain_error_max", "stone_error_x_max", "stone_error_z_max", "max_angle_error",
      "max_velocity_error"};
  return c;
}

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string header() { return detail::runsHeader(); }

// strtod, not std::stod: std::stod refuses a subnormal number (ERANGE on underflow), which formatRunLine writes
// for a margin or slip below 2.2e-308, so a resumed campaign would refuse its own runs.csv (found writing
// fuzz_runs, whose oracle checks it). Overflow (a number past the largest double) is still refused.
double toDouble(const std::string& s, const std::string& source, const char* col) {
  const char* begin = s.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  const bool overflow = errno == ERANGE && std::isinf(v);
  if (s.empty() || end != begin + s.size() || overflow)
    throw rcbf::InputError(source + ": column " + col + ": expected a number, got '" + s + "'");
  return v;
}

// An integer column: a number with no fraction within the range of int (a cast of 1e300 or NaN to int is undefined
// behaviour; found writing fuzz_runs, which UBSan checks).
int toInt(const std::string& s, const std::string& source, const char* col) {
  const double v = toDouble(s, source, col);
  if (!(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
    throw rcbf::InputError(source + ": column " + col + ": expected an integer, got '" + s + "'");
  return static_cast<int>(v);
}

bool sameKey(const RunRecord& a, const RunRecord& b) { return a.run == b.run && a.controller == b.controller; }

}  // namespace

std::string formatRunLine(const RunRecord& r) {
  std::ostringstream s;
  s << r.run << ',' << r.seed << ',' << num(r.load) << ',' << num(r.mean_step) << ',' << toString(r.controller) << ','
    << (r.success ? 1 : 0) << ',' << r.reason << ',' << num(r.fail_time) << ',' << r.fail_step << ','
    << num(r.fail_value) << ',' << num(r.fail_margin) << ',' << r.steps << ',' << num(r.min_landing_margin) << ','
    << num(r.min_h1) << ',' << num(r.min_h2) << ',' << num(r.min_normal_ratio) << ',' << num(r.max_friction_ratio)
    << ',' << num(r.max_abs_u) << ',' << r.qp_fallbacks << ',' << num(r.sim_time) << ',' << num(r.load_position)
    << ',' << num(r.link_error_max) << ',' << hexHash(r.link_hash) << ',' << toString(r.plant) << ',' << num(r.max_slip)
    << ',' << num(r.max_height_change) << ',' << num(r.contact.timeconst) << ',' << num(r.contact.dampratio) << ','
    << num(r.contact.friction) << ',' << num(r.contact.foot_radius) << ',' << num(r.torso_bias) << ','
    << num(r.gain_error_max) << ',' << num(r.stone_error_x_max) << ',' << num(r.stone_error_z_max) << ','
    << num(r.max_angle_error) << ',' << num(r.max_velocity_error);
  return s.str();
}

RunRecord parseRunLine(const std::string& line, const std::string& source) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) f.push_back(cell);
  if (f.size() != runColumns().size())
    throw rcbf::InputError(source + ": expected " + std::to_string(runColumns().size()) + " columns, got " +
                           std::to_string(f.size()));
  RunRecord r;
  int i = 0;
  r.run = toInt(f[i++], source, "run");
  try {
    r.seed = std::stoull(f[i++]);
  } catch (const std::exception&) {
    throw rcbf::InputError(source + ": column seed: expected an unsigned integer, got '" + f[1] + "'");
  }
  r.load = toDouble(f[i++], source, "load");
  r.mean_step = toDouble(f[i++], source, "mean_step");
  {
    const std::string& c = f[i++];
    const std::optional<ControllerKind> k = parseControllerKind(c);
    if (!k) throw rcbf::InputError(source + ": column controller: expected " + controllerKindNames() + ", got '" + c + "'");
    r.controller = *k;
  }
  r.success = toDouble(f[i++], source, "success") != 0.0;
  r.reason = f[i++];
  r.fail_time = toDouble(f[i++], source, "fail_time");
  r.fail_step = toInt(f[i++], source, "fail_step");
  r.fail_value = toDouble(f[i++], source, "fail_value");
  r.fail_margin = toDouble(f[i++], source, "fail_margin");
  r.steps = toInt(f[i++], source, "steps");
  r.min_landing_margin = toDouble(f[i++], source, "min_landing_margin");
  r.min_h1 = toDouble(f[i++], source, "min_h1");
  r.min_h2 = toDouble(f[i++], source, "min_h2");
  r.min_normal_ratio = toDouble(f[i++], source, "min_normal_ratio");
  r.max_friction_ratio = toDouble(f[i++], source, "max_friction_ratio");
  r.max_abs_u = toDouble(f[i++], source, "max_abs_u");
  r.qp_fallbacks = toInt(f[i++], source, "qp_fallbacks");
  r.sim_time = toDouble(f[i++], source, "sim_time");
  r.load_position = toDouble(f[i++], source, "load_position");
  r.link_error_max = toDouble(f[i++], source, "link_error_max");
  {
    const std::string& h = f[i++];
    std::size_t pos = 0;
    try {
      r.link_hash = std::stoull(h, &pos, 16);
    } catch (const std::exception&) {
      pos = 0;
    }
    if (h.empty() || h.size() > 16 || pos != h.size())
      throw rcbf::InputError(source + ": column link_hash: expected up to 16 hex digits, got '" + h + "'");
  }
  {
    const std::string& p = f[i++];
    const std::optional<PlantKind> k = parsePlantKind(p);
    if (!k) throw rcbf::InputError(source + ": column plant: expected " + plantKindNames() + ", got '" + p + "'");
    r.plant = *k;
  }
  r.max_slip = toDouble(f[i++], source, "max_slip");
  r.max_height_change = toDouble(f[i++], source, "max_height_change");
  r.contact.timeconst = toDouble(f[i++], source, "contact_timeconst");
  r.contact.dampratio = toDouble(f[i++], source, "contact_dampratio");
  r.contact.friction = toDouble(f[i++], source, "contact_friction");
  r.contact.foot_radius = toDouble(f[i++], source, "foot_radius");
  r.torso_bias = toDouble(f[i++], source, "torso_bias");
  r.gain_error_max = toDouble(f[i++], source, "gain_error_max");
  r.stone_error_x_max = toDouble(f[i++], source, "stone_error_x_max");
  r.stone_error_z_max = toDouble(f[i++], source, "stone_error_z_max");
  r.max_angle_error = toDouble(f[i++], source, "max_angle_error");
  r.max_velocity_error = toDouble(f[i++], source, "max_velocity_error");
  return r;
}

std::vector<RunRecord> readRuns(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw rcbf::InputError(path + ": cannot open runs file");
  std::string line;
  if (!std::getline(in, line) || line != header())
    throw rcbf::InputError(path + ": first line must be the runs.csv header '" + header() + "'");
  std::vector<RunRecord> out;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    out.push_back(parseRunLine(line, path + ":" + std::to_string(n)));
  }
  return out;
}

namespace detail {

std::string runsHeader() {
  std::string h;
  for (const auto& c : runColumns()) h += (h.empty() ? "" : ",") + c;
  return h;
}

nlohmann::json campaignIdentity(std::uint64_t seed, int runs, const std::vector<std::string>& controllers,
                                nlohmann::json config, const Shard& shard) {
  nlohmann::json j;
  j["seed"] = seed;
  j["runs"] = runs;
  j["controllers"] = controllers;
  config.erase("source");
  j["config"] = std::move(config);
  if (!shard.whole()) j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  return j;
}

nlohmann::json summaryJson(const std::string& version, const std::string& qp_kernel, std::uint64_t seed, int runs,
                           const nlohmann::json& config, const Shard& shard,
                           const std::map<std::string, ControllerSummary>& controllers) {
  nlohmann::json j;
  j["version"] = version;
  j["qp_kernel"] = qp_kernel;
  j["seed"] = seed;
  j["runs"] = runs;
  j["config"] = config;
  if (!shard.whole()) j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  for (const auto& [name, c] : controllers) {
    auto& o = j["controllers"][name];
    o["runs"] = c.runs;
    o["successes"] = c.successes;
    o["success_rate"] = c.success_rate;
    const Interval w = wilsonInterval(c.successes, c.runs);
    o["wilson95"] = {w.lo, w.hi};
    o["failures"] = nlohmann::json::object();
    for (const auto& [reason, n] : c.failures) o["failures"][reason] = n;
  }
  return j;
}

Progress recordProgress(const std::string& label, int done, int total,
                        const std::map<std::string, ControllerSummary>& live, double elapsed_s) {
  Progress p;
  p.kind = Progress::Kind::Record;
  p.label = label;
  p.done = done;
  p.total = total;
  p.live = live;
  p.elapsed_s = elapsed_s;
  p.eta_s = done ? elapsed_s / done * (total - done) : 0.0;
  return p;
}

}  // namespace detail

Shard parseShard(const std::string& text) {
  const auto bad = [&] {
    return rcbf::InputError("--shard: expected I/K with integers 0 <= I < K (0-based), got '" + text + "'");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad();
  const auto integer = [&](const std::string& s) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) throw bad();
    return std::stoi(s);
  };
  Shard sh;
  sh.index = integer(text.substr(0, slash));
  sh.count = integer(text.substr(slash + 1));
  if (sh.count < 1 || sh.index >= sh.count) throw bad();
  return sh;
}

std::string toString(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

void CampaignSettings::validate() const {
  if (runs < 1 || runs > 100000) throw rcbf::InputError("--runs: expected 1..100000, got " + std::to_string(runs));
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw rcbf::InputError("--shard: expected I/K with integers 0 <= I < K (0-based), got " + toString(shard));
  if (shard.count > runs)
    throw rcbf::InputError("--shard: expected at most --runs (" + std::to_string(runs) + ") shards, got " +
                           toString(shard));
  if (jobs < 1 || jobs > 256) throw rcbf::InputError("--jobs: expected 1..256, got " + std::to_string(jobs));
  if (controllers.empty()) throw rcbf::InputError("--controllers: expected at least one controller");
  std::set<ControllerKind> seen;
  for (ControllerKind c : controllers)
    if (!seen.insert(c).second) throw rcbf::InputError(std::string("--controllers: '") + toString(c) + "' given twice");
  if (out_dir.empty()) throw rcbf::InputError("--out: expected an output directory");
}

bool recordBefore(const RunRecord& a, const RunRecord& b) {
  if (a.run != b.run) return a.run < b.run;
  return std::string_view(toString(a.controller)) < std::string_view(toString(b.controller));
}

std::vector<std::string> names(const std::vector<ControllerKind>& kinds) {
  std::vector<std::string> n;
  for (ControllerKind k : kinds) n.push_back(toString(k));
  return n;
}

std::map<std::string, ControllerSummary> summarise(const std::vector<RunRecord>& records) {
  std::map<std::string, ControllerSummary> s;
  for (const auto& r : records) {
    auto& c = s[toString(r.controller)];
    ++c.runs;
    if (r.success)
      ++c.successes;
    else
      ++c.failures[r.reason];
  }
  for (auto& [name, c] : s) c.success_rate = c.runs ? static_cast<double>(c.successes) / c.runs : 0.0;
  return s;
}

namespace {

// The records of a resumed runs.csv must be this campaign's: each (run, controller) of the shard at most once, with
// its draw's seed. Otherwise (a runs.csv of another campaign under the same campaign.json, two files joined, a line
// edited) the summary would count foreign or doubled runs (found writing fuzz_resume, whose oracle checks it).
// Checked before runs.csv is rewritten, so a refused folder is left as it was.
void checkResumed(const std::vector<RunRecord>& done, const CampaignSettings& s, const fs::path& path) {
  std::set<std::pair<int, ControllerKind>> seen;
  for (const RunRecord& r : done) {
    const std::string what = path.string() + ": run " + std::to_string(r.run) + " controller '" + toString(r.controller) + "'";
    if (r.run < 0 || r.run >= s.runs || !s.shard.holds(r.run))
      throw rcbf::InputError(what + ": expected a run of this campaign (0.." + std::to_string(s.runs - 1) +
                             (s.shard.whole() ? "" : ", shard " + toString(s.shard)) + "); remove it or drop --resume");
    if (std::find(s.controllers.begin(), s.controllers.end(), r.controller) == s.controllers.end())
      throw rcbf::InputError(what + ": expected one of the campaign's controllers; remove it or drop --resume");
    if (r.seed != deriveSeed(s.seed, static_cast<std::uint64_t>(r.run)))
      throw rcbf::InputError(what + ": seed " + std::to_string(r.seed) + " is not the draw's (campaign seed " +
                             std::to_string(s.seed) + "); remove it or drop --resume");
    if (!seen.insert({r.run, r.controller}).second)
      throw rcbf::InputError(what + ": expected once, found twice; remove one or drop --resume");
  }
}

// Keeps only the complete, parseable records of an interrupted runs.csv and rewrites it (a kill can leave a
// partial last line), after checking that they are this campaign's (checkResumed). Returns the kept records.
std::vector<RunRecord> recoverRuns(const fs::path& path, const CampaignSettings& settings) {
  std::vector<RunRecord> kept;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::stringstream ss(text);
  std::string line;
  if (!std::getline(ss, line) || line != header())
    throw rcbf::InputError(path.string() + ": not a runs.csv file (header mismatch); remove it or drop --resume");
  std::size_t consumed = line.size() + 1;
  int n = 1;
  while (std::getline(ss, line)) {
    ++n;
    const bool complete = consumed + line.size() < text.size() && text[consumed + line.size()] == '\n';
    consumed += line.size() + 1;
    if (!complete || line.empty()) continue;
    kept.push_back(parseRunLine(line, path.string() + ":" + std::to_string(n)));
  }
  checkResumed(kept, settings, path);
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << header() << '\n';
    for (const auto& r : kept) out << formatRunLine(r) << '\n';
  }
  fs::rename(tmp, path);
  return kept;
}

std::string campaignIdentity(const CampaignSettings& s, const ExperimentConfig& config) {
  return detail::campaignIdentity(s.seed, s.runs, names(s.controllers), nlohmann::json::parse(toJson(config)), s.shard)
      .dump(2);
}

}  // namespace

void runOnThreads(int jobs, const std::vector<WorkerFactory>& factories, const WorkQueue& queue) {
  std::mutex mutex;
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  auto worker = [&] {
    try {
      std::unique_ptr<RunWorker> w;
      int w_campaign = -1;
      while (!stop) {
        std::optional<WorkItem> item = queue.next();
        if (!item) break;
        if (item->campaign < 0 || item->campaign >= static_cast<int>(factories.size()))
          throw std::logic_error("runOnThreads: item of campaign " + std::to_string(item->campaign) + " of " +
                                 std::to_string(factories.size()));
        if (!w || w_campaign != item->campaign) {
          w.reset();  // one worker at a time: the previous campaign's is done (joinQueues hands out in order)
          w = factories[static_cast<std::size_t>(item->campaign)]();
          w_campaign = item->campaign;
        }
        const RunRecord r = w->run(item->draw, item->controller);
        if (stop || !queue.deliver(item->campaign, r)) break;
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

void runOnThreads(int jobs, const WorkerFactory& factory, const WorkQueue& queue) {
  runOnThreads(jobs, std::vector<WorkerFactory>{factory}, queue);
}

struct CampaignRun::State {
  CampaignSettings settings;
  ExperimentConfig config;
  std::chrono::steady_clock::time_point t0;
  fs::path dir;
  std::vector<WorkItem> todo;
  std::vector<RunRecord> records;
  std::map<std::string, ControllerSummary> live;
  int total = 0;
  std::size_t next = 0;
  bool stop = false;
  int new_records = 0;
  std::FILE* file = nullptr;
  mutable std::mutex mutex;
  WorkQueue queue;
  bool finished = false;
};

CampaignRun::CampaignRun(const CampaignSettings& settings, const ExperimentConfig& config)
    : state_(std::make_unique<State>()) {
  settings.validate();
  config.validate();
  State& st = *state_;
  st.settings = settings;
  st.config = config;
  st.t0 = std::chrono::steady_clock::now();
  st.dir = fs::path(settings.out_dir);
  fs::create_directories(st.dir);
  const fs::path runs_path = st.dir / "runs.csv", id_path = st.dir / "campaign.json";
  const std::string identity = campaignIdentity(settings, config);

  std::vector<RunRecord> done;
  if (settings.resume && fs::exists(runs_path)) {
    if (fs::exists(id_path)) {
      std::ifstream in(id_path);
      std::string prev((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      if (prev != identity)
        throw rcbf::InputError(id_path.string() +
                               ": --resume with a different seed, run count, controller list, shard or config");
    }
    done = recoverRuns(runs_path, settings);
  } else {
    std::ofstream out(runs_path, std::ios::trunc);
    out << header() << '\n';
  }
  {
    std::ofstream out(id_path, std::ios::trunc);
    out << identity;
  }

  // Work items: every (run, controller) pair of the shard not yet in runs.csv, in run-major order.
  std::set<std::pair<int, ControllerKind>> have;
  for (const auto& r : done) have.insert({r.run, r.controller});
  for (int i = 0; i < settings.runs; ++i) {
    if (!settings.shard.holds(i)) continue;
    const RunDraw d = drawRun(settings.seed, i, config);
    for (ControllerKind c : settings.controllers)
      if (!have.count({i, c})) st.todo.push_back({d, c});
  }

  st.file = std::fopen(runs_path.c_str(), "a");
  if (!st.file) throw rcbf::InputError(runs_path.string() + ": cannot open for appending");
  st.records = done;
  st.live = summarise(done);
  st.total = settings.shard.runs(settings.runs) * static_cast<int>(settings.controllers.size());

  st.queue.next = [&st]() -> std::optional<WorkItem> {
    std::lock_guard<std::mutex> lock(st.mutex);
    if (st.stop || st.next >= st.todo.size()) return std::nullopt;
    return st.todo[st.next++];
  };
  st.queue.deliver = [&st](int, const RunRecord& r) {
    std::lock_guard<std::mutex> lock(st.mutex);
    if (st.stop) return false;
    std::fprintf(st.file, "%s\n", formatRunLine(r).c_str());
    std::fflush(st.file);
    st.records.push_back(r);
    auto& c = st.live[toString(r.controller)];
    ++c.runs;
    c.successes += r.success ? 1 : 0;
    ++st.new_records;
    if (st.settings.on_progress)
      st.settings.on_progress(detail::recordProgress(
          "", static_cast<int>(st.records.size()), st.total, st.live,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - st.t0).count()));
    if (st.settings.stop_after >= 0 && st.new_records >= st.settings.stop_after) st.stop = true;
    return !st.stop;
  };
}

CampaignRun::~CampaignRun() {
  if (state_ && state_->file) std::fclose(state_->file);
}

const WorkQueue& CampaignRun::queue() const { return state_->queue; }
int CampaignRun::pending() const { return static_cast<int>(state_->todo.size()); }
int CampaignRun::total() const { return state_->total; }
int CampaignRun::done() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return static_cast<int>(state_->records.size());
}
std::map<std::string, ControllerSummary> CampaignRun::live() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->live;
}

CampaignResult CampaignRun::finish() {
  State& st = *state_;
  if (st.finished) throw std::logic_error("CampaignRun::finish called twice");
  st.finished = true;
  std::fclose(st.file);
  st.file = nullptr;
  std::vector<RunRecord> records = st.records;
  std::sort(records.begin(), records.end(), recordBefore);
  records.erase(std::unique(records.begin(), records.end(), sameKey), records.end());
  CampaignResult result;
  result.records = records;
  result.controllers = summarise(records);
  result.new_records = st.new_records;
  result.complete = static_cast<int>(records.size()) == st.total;
  result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - st.t0).count();

  if (result.complete) {
    const nlohmann::json j =
        detail::summaryJson(std::string(kVersion) + " (" + kGitDescribe + ")", qp::toString(qp::autoKernel()),
                            st.settings.seed, st.settings.runs, nlohmann::json::parse(toJson(st.config)),
                            st.settings.shard, result.controllers);
    std::ofstream out(st.dir / "summary.json", std::ios::trunc);
    // A failure reason read back from runs.csv may hold bytes that are not UTF-8: written as U+FFFD, not nlohmann's
    // type_error 316 (exit 3; found by fuzz_resume: corpus/resume/crash-non-utf8-reason). Valid text unchanged.
    out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  }
  return result;
}

WorkQueue joinQueues(std::vector<WorkQueue> queues) {
  struct Joined {
    std::vector<WorkQueue> queues;
    std::mutex mutex;
    std::size_t current = 0;  // queues before it have handed out all their items
  };
  auto j = std::make_shared<Joined>();
  j->queues = std::move(queues);
  WorkQueue q;
  q.next = [j]() -> std::optional<WorkItem> {
    std::lock_guard<std::mutex> lock(j->mutex);
    for (; j->current < j->queues.size(); ++j->current)
      if (std::optional<WorkItem> item = j->queues[j->current].next()) {
        item->campaign = static_cast<int>(j->current);
        return item;
      }
    return std::nullopt;
  };
  q.deliver = [j](int campaign, const RunRecord& r) {
    if (campaign < 0 || campaign >= static_cast<int>(j->queues.size()))
      throw std::logic_error("joinQueues: record of campaign " + std::to_string(campaign) + " of " +
                             std::to_string(j->queues.size()));
    return j->queues[static_cast<std::size_t>(campaign)].deliver(0, r);
  };
  return q;
}

CampaignResult runCampaign(const CampaignSettings& settings, const ExperimentConfig& config,
                           const WorkerFactory& factory, const CampaignExecutor& executor) {
  CampaignRun run(settings, config);
  if (executor)
    executor(run.queue());
  else
    runOnThreads(std::min<int>(settings.jobs, std::max<int>(1, run.pending())), factory, run.queue());
  return run.finish();
}

}  // namespace rcbf::walking

#pragma once
// The paper's 100-run experiment (section V): per run a random (load, terrain) draw from the campaign seed, every
// chosen controller on the same draw, J worker threads, each finished run appended to DIR/runs.csv at once,
// --resume, and DIR/summary.json. Results depend only on the seed and the config, never on J. A campaign can be
// split into K shards (`--shard I/K`, one folder each, e.g. the tasks of a cluster job array) and the shards joined
// again (mergeCampaigns): the merged folder equals the unsharded campaign's.
#include "rcbf/walking/walk/controller_kind.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/plant/plant_kind.hpp"
#include "rcbf/walking/robot/biped.hpp"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

// The random draw of run `index`: seed = deriveSeed(campaign_seed, index) (also the terrain seed), the truth
// drawTruth(seed, config) (uncertainty_set.hpp; for the paper's set load = load_min + (load_max - load_min) * U,
// U = uniform01 of mt19937_64(deriveSeed(seed, 1))). `rcbf walk --config FILE --draw --seed <seed>` repeats the
// run (for the paper's set also `rcbf walk --seed <seed> --load <load>`).
struct RunDraw {
  int index = 0;
  std::uint64_t seed = 0;
  double load = 0.0;  // kg
  std::optional<double> load_position;  // m from the hip; none = the torso COM
  walking::LinkErrors link_errors;        // relative per-link errors of the true plant
  std::optional<ContactParameters> contact;  // the MuJoCo plant's drawn contact; none = the config's `plant:`
};
RunDraw drawRun(std::uint64_t campaign_seed, int index, const ExperimentConfig& config);
// The draw of a run seed (index 0): what `rcbf walk --draw --seed <seed>` walks.
RunDraw drawOfSeed(std::uint64_t run_seed, const ExperimentConfig& config);

// One line of runs.csv: a run of one controller on one draw.
struct RunRecord {
  int run = 0;
  std::uint64_t seed = 0;
  double load = 0.0;           // kg
  double mean_step = 0.0;      // m, mean distance between stone centres
  ControllerKind controller = ControllerKind::Nominal;
  bool success = false;
  std::string reason = "none"; // toString(FailureReason)
  double fail_time = 0.0;      // s (0 on success)
  int fail_step = 0;
  double fail_value = 0.0;
  double fail_margin = 0.0;    // signed, < 0 on failure
  int steps = 0;               // landings
  double min_landing_margin = 0.0;  // m, min over landings of the distance inside the stone edge
  double min_h1 = 0.0, min_h2 = 0.0;  // min_h2: the lesser of h2 and h3 (the two rows of the l_min side)
  double min_normal_ratio = 0.0;    // min N / (m g), true plant
  double max_friction_ratio = 0.0;  // max |F/N|, true plant
  double max_abs_u = 0.0;           // N m
  long qp_fallbacks = 0;
  double sim_time = 0.0;            // s simulated
  // The rest of the truth's draw (the last three columns): the load position actually used (m from the hip),
  // the largest |relative link error| and linkErrorsHash of the 15 link errors (uncertainty_set.hpp).
  double load_position = 0.0;
  double link_error_max = 0.0;
  std::uint64_t link_hash = 0;
  PlantKind plant = PlantKind::Rigid;  // the plant the run walked on
  double max_slip = 0.0;        // m, the largest |stance-foot slip| (0 on the rigid plant)
  double max_height_change = 0.0;  // m, the largest |top_k - top_(k-1)| of the run's terrain (0 on flat terrain)
  // The MuJoCo contact of the run (columns 27-30): drawn when the set declares `uncertainty.contact`, else
  // the config's `plant:` values; written on the rigid plant too, which has no contact parameters and ignores them.
  ContactParameters contact;
  // The sensing model (config sensing:, all zero when off; walking/walk/sensing.hpp): the run's torso-angle bias
  // (rad), its largest |motor gain error|, its largest |previewed stone centre error| and |top error| (m), and the
  // largest |angle| (rad) and |rate| (rad/s) error of what the controller read against the plant's state.
  double torso_bias = 0.0;
  double gain_error_max = 0.0;
  double stone_error_x_max = 0.0;
  double stone_error_z_max = 0.0;
  double max_angle_error = 0.0;
  double max_velocity_error = 0.0;
};

// Column names of runs.csv, in order.
const std::vector<std::string>& runColumns();
// One CSV line (no newline), numbers with 17 significant digits; parseRunLine inverts it exactly (subnormal numbers
// included). parseRunLine throws rcbf::InputError naming `source` and the column for a bad cell (integer columns:
// run, fail_step, steps, qp_fallbacks must be integers within int).
std::string formatRunLine(const RunRecord& r);
RunRecord parseRunLine(const std::string& line, const std::string& source);
// Reads runs.csv (header checked). Throws rcbf::InputError on a malformed file.
std::vector<RunRecord> readRuns(const std::string& path);

// Runs one controller on one draw. One worker per thread: it owns all per-run state (models, controller
// workspaces, QP solvers, simulator).
class RunWorker {
 public:
  virtual ~RunWorker() = default;
  virtual RunRecord run(const RunDraw& draw, ControllerKind controller) = 0;
};
using WorkerFactory = std::function<std::unique_ptr<RunWorker>()>;

// A slice of a campaign's runs (`--shard I/K`, 0-based like Slurm's SLURM_ARRAY_TASK_ID): shard I of K holds the
// runs i with i mod K = I (round robin: every shard gets the same mix of draws, so the same work on average, and
// run i keeps its draw drawRun(seed, i), so the shards' union is the unsharded campaign). K = 1: the whole campaign.
struct Shard {
  int index = 0;
  int count = 1;
  bool holds(int run) const { return run % count == index; }
  int runs(int total) const { return total / count + (index < total % count ? 1 : 0); }  // runs of 0..total-1 held
  bool whole() const { return count == 1; }
};
// "I/K" with integers 0 <= I < K; rcbf::InputError naming --shard otherwise. toString is the inverse.
Shard parseShard(const std::string& text);
std::string toString(const Shard& shard);

struct Progress;  // below: what a campaign or the stress suite reports as it runs
// Called with every Progress (from the worker that delivered the record, under the campaign's lock: one call at a
// time, in order). The library prints nothing: the CLI draws the bar (apps/rcbf/progress.hpp).
using ProgressCallback = std::function<void(const Progress&)>;

struct CampaignSettings {
  int runs = 100;
  std::uint64_t seed = 1;
  int jobs = 1;
  std::vector<ControllerKind> controllers{ControllerKind::Nominal, ControllerKind::Robust};
  std::string out_dir;
  bool resume = false;     // skip (run, controller) pairs already in runs.csv (each must be one of this campaign's
                           // pairs, once, with its draw's seed: rcbf::InputError naming the line otherwise)
  int stop_after = -1;     // test hook: stop after this many new records (>= 0), leaving the campaign unfinished
  ProgressCallback on_progress;  // after each record (Progress::Kind::Record); empty: none
  Shard shard;             // run only this slice of the runs (campaign.json and summary.json record it)
  void validate() const;   // rcbf::InputError naming the field (--shard: 0 <= I < K <= runs)
};

struct ControllerSummary {
  int runs = 0;
  int successes = 0;
  double success_rate = 0.0;  // successes / runs
  std::map<std::string, int> failures;  // reason -> count
};

struct Progress {
  enum class Kind {
    Record,  // a record was delivered: done of total, the live counts, elapsed and ETA
    Message  // a line of text (the stress suite's "stress: scenario i/n ..."), in `message`
  };
  Kind kind = Kind::Record;
  std::string label;  // before the bar: "" for a campaign, "stress NAME" padded to one width for the stress suite
  int done = 0, total = 0;  // records in runs.csv (resumed ones too) of the records of the campaign or suite
  std::map<std::string, ControllerSummary> live;  // per controller, the runs and successes so far
  double elapsed_s = 0.0;  // since the campaign (suite) started in this process
  double eta_s = 0.0;      // elapsed_s / done * (total - done); 0 before the first record
  std::string message;     // Kind::Message
};

struct CampaignResult {
  std::vector<RunRecord> records;  // all records of runs.csv, sorted by (run, controller)
  std::map<std::string, ControllerSummary> controllers;
  int new_records = 0;             // records computed by this invocation
  bool complete = false;           // every (run, controller) pair of the shard is in runs.csv
  double wall_time = 0.0;          // s
};

// The order of runs.csv: by run, then by the controller's name.
bool recordBefore(const RunRecord& a, const RunRecord& b);
// The names of controller kinds, in order (campaign.json, stress.json).
std::vector<std::string> names(const std::vector<ControllerKind>& kinds);

// Summaries per controller of a set of records (keyed by the controller's name, as summary.json is).
std::map<std::string, ControllerSummary> summarise(const std::vector<RunRecord>& records);

// One work item of a campaign: one controller on one draw. `campaign`: which of several campaigns run as one pool
// of work the item belongs to (the stress suite: its scenario's index, joinQueues); 0 for a single campaign.
struct WorkItem {
  RunDraw draw;
  ControllerKind controller = ControllerKind::Nominal;
  int campaign = 0;
};
// A campaign's pending items and the sink of their records, both thread-safe: next() hands out the next pending
// item (none when all are handed out or the campaign stops), deliver(campaign, record) appends a finished record of
// item.campaign to its runs.csv (flushed) and the progress, and returns false when the campaign stops (the
// stop_after hook).
struct WorkQueue {
  std::function<std::optional<WorkItem>()> next;
  std::function<bool(int campaign, const RunRecord&)> deliver;
};
// How a campaign's items are run. The default (empty): runOnThreads(settings.jobs, ...) in this process; an MPI job's
// rank 0 also hands items to the other ranks on request (apps/rcbf/mpi_campaign.hpp, docs/cluster.md).
using CampaignExecutor = std::function<void(const WorkQueue& queue)>;
// `jobs` threads take items from queue.next until none is left and deliver each record; each thread runs an item of
// campaign c on a worker from factories[c], its own (made on its first item of c, dropped when it moves on to another
// campaign). The first exception of a thread stops the others and is rethrown after all joined.
void runOnThreads(int jobs, const std::vector<WorkerFactory>& factories, const WorkQueue& queue);
// One campaign: runOnThreads(jobs, {factory}, queue).
void runOnThreads(int jobs, const WorkerFactory& factory, const WorkQueue& queue);

// A campaign in progress, for running several as one pool of work (the stress suite): the constructor validates,
// writes DIR/campaign.json, starts runs.csv or, with resume, keeps its complete lines, and lists the pending items
// (every (run, controller) pair of the shard not in runs.csv, run-major); queue() hands them out and appends each
// record (its `campaign` argument is ignored); finish() sorts the records and writes summary.json when complete.
// runCampaign is CampaignRun + executor(queue()) + finish(). The object must outlive every use of its queue.
class CampaignRun {
 public:
  CampaignRun(const CampaignSettings& settings, const ExperimentConfig& config);
  ~CampaignRun();
  CampaignRun(const CampaignRun&) = delete;
  CampaignRun& operator=(const CampaignRun&) = delete;
  const WorkQueue& queue() const;
  int pending() const;  // items to run (not yet in runs.csv when opened)
  int total() const;    // records of the complete campaign (or shard)
  int done() const;     // records in runs.csv so far
  // The live per-controller counts (runs, successes) of the records so far.
  std::map<std::string, ControllerSummary> live() const;
  CampaignResult finish();  // once, after the executor returned

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Several campaigns' queues as one, items in campaign order: next() hands out the first campaign's items until it has
// none, then the second's, ..., each tagged with its index in `queues` (item.campaign); deliver(c, record) goes to
// queues[c]. Thread-safe; the queues must outlive the result.
WorkQueue joinQueues(std::vector<WorkQueue> queues);

// Runs the campaign (or its shard): writes DIR/campaign.json (what --resume and merge check: seed, runs,
// controllers, config without its file name, and the shard unless whole), DIR/runs.csv (appended record by
// record, flushed, one writer under a mutex) and, when complete, DIR/summary.json (controllers.<name>.runs,
// successes, success_rate, wilson95 = [lo, hi] (wilson.hpp, 95 %), failures by reason; seed, runs, config, version,
// qp_kernel, and the shard unless whole). Without resume an existing runs.csv is replaced.
// The records do not depend on the executor (a record depends only on the seed, the run index and the config).
CampaignResult runCampaign(const CampaignSettings& settings, const ExperimentConfig& config,
                           const WorkerFactory& factory, const CampaignExecutor& executor = {});

// Joins the complete shards of one campaign (folders written by runCampaign) into out_dir, as the unsharded
// campaign would have written it: runs.csv sorted by (run, controller), campaign.json and summary.json (the
// shards' version and qp_kernel). Checks first, each failure one rcbf::InputError line naming the folder: every
// folder a finished campaign (campaign.json, runs.csv, summary.json); one campaign (seed, runs, controllers,
// config including its plant, version, qp_kernel: "foreign shard"); no shard given twice and no run in two
// folders ("overlap"); every (run, controller) present ("gap", naming the missing shard); each record in its
// shard's slice with its draw's seed. out_dir must not be one of the shards. Returns the merged records and
// summaries (new_records 0).
CampaignResult mergeCampaigns(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace rcbf::walking

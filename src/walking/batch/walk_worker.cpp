// The campaign's walk workers: a run's draw walked by one controller, and its line of runs.csv.
#include "rcbf/walking/batch/walk_worker.hpp"

#include "rcbf/walking/config/uncertainty_set.hpp"

#include <algorithm>
#include <cmath>

namespace rcbf::walking {

namespace {
double finiteOr(double v, double alt) { return std::isfinite(v) && std::abs(v) < 1e299 ? v : alt; }
}  // namespace

WalkOptions walkOptions(const RunDraw& d, ControllerKind controller) {
  WalkOptions o;
  o.controller = controller;
  o.load = d.load;
  o.load_position = d.load_position;
  o.link_errors = d.link_errors;
  o.contact = d.contact;
  o.seed = d.seed;
  return o;
}

RunRecord toRunRecord(const WalkResult& r, const RunDraw& d) {
  RunRecord rec;
  rec.run = d.index;
  rec.seed = d.seed;
  rec.load = d.load;
  rec.mean_step = r.terrain.meanStepLength();
  rec.controller = r.options.controller;
  rec.success = r.success;
  if (r.failure) {
    rec.reason = toString(r.failure->reason);
    rec.fail_time = r.failure->t;
    rec.fail_step = r.failure->step;
    rec.fail_value = r.failure->value;
    rec.fail_margin = r.failure->margin;
  }
  rec.steps = static_cast<int>(r.landings.size());
  double m = r.landings.empty() ? 0.0 : 1e300;
  for (const auto& l : r.landings) m = std::min(m, l.margin);
  rec.min_landing_margin = m;
  rec.min_h1 = finiteOr(r.extremes.min_h1, 0.0);
  rec.min_h2 = std::min(finiteOr(r.extremes.min_h2, 0.0), finiteOr(r.extremes.min_h3, 0.0));
  rec.min_normal_ratio = finiteOr(r.extremes.min_normal_ratio, 0.0);
  rec.max_friction_ratio = r.extremes.max_friction_ratio;
  rec.max_abs_u = r.extremes.max_abs_u;
  rec.qp_fallbacks = r.qp_fallbacks;
  rec.sim_time = r.sim_time;
  rec.load_position = r.load_position;
  rec.link_error_max = d.link_errors.maxAbs();
  rec.link_hash = linkErrorsHash(d.link_errors);
  rec.plant = r.plant;
  rec.max_slip = r.extremes.max_slip;
  rec.max_height_change = r.terrain.maxHeightChange();
  rec.contact = r.contact;
  rec.torso_bias = r.sensing.torso_bias;
  rec.gain_error_max = r.sensing.gainErrorMax();
  rec.stone_error_x_max = r.sensing.stoneErrorMax(0);
  rec.stone_error_z_max = r.sensing.stoneErrorMax(1);
  rec.max_angle_error = r.sensing_stats.max_angle_error;
  rec.max_velocity_error = r.sensing_stats.max_velocity_error;
  return rec;
}

namespace {
class WalkWorker final : public RunWorker {
 public:
  explicit WalkWorker(std::shared_ptr<const WalkSetup> s) : walker_(std::move(s)) {}
  RunRecord run(const RunDraw& d, ControllerKind controller) override {
    return toRunRecord(walker_.walk(walkOptions(d, controller)), d);
  }

 private:
  Walker walker_;
};
}  // namespace

WorkerFactory walkWorkers(const ExperimentConfig& config, const std::vector<ControllerKind>& kinds) {
  std::shared_ptr<const WalkSetup> setup = loadWalkSetup(config, kinds);
  return [setup] { return std::make_unique<WalkWorker>(setup); };
}

}  // namespace rcbf::walking

// `rcbf bench control`: timings of the experiment's control loop, one JSON object.
//   control_step_us: median time of one control step (nominal model terms incl. dynamics, QP build and solve)
//                    of (A) nominal and (B) robust over the states of a recorded 15 kg walk;
//   walk: simulated / wall time of one 10-step walk (robust, 15 kg, seed 3) on one core; the same on MuJoCo, beside
//         MuJoCo's own stepping alone (mj_step) for as long;
//   campaign: wall time of an N-run campaign (both controllers) at J = 1 and J = 2.
#include "rcbf/bench/bench.hpp"

#include "recorded_walk.hpp"

#include "rcbf/walking/bounds/bounds_estimate.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/walk/walk_output.hpp"
#include "rcbf/walking/plant/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

namespace {

using namespace rcbf::walking;
using Clock = std::chrono::steady_clock;

// Median wall time (us) of model.evaluate + controller.compute over the recorded states (each with its step's
// control model and data, built outside the timed part).
double medianControlStep(const rcbf::bench::detail::RecordedStates& st, const Walker& walker, ControllerKind kind) {
  const ControllerSpec& spec = walker.setup().controller(kind);
  rcbf::control::Controller ctrl(spec.dims, spec.settings, spec.bounds);
  rcbf::control::AffineTerms terms(spec.dims);
  Eigen::VectorXd x(kNx);
  std::vector<double> times;
  times.reserve(st.x.size());
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    const auto m = static_cast<std::size_t>(st.model[i]);
    x = st.x[i];
    const auto t0 = Clock::now();
    st.models[m]->evaluate(*st.data[m], x, terms);
    ctrl.compute(terms);
    times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

}  // namespace

namespace rcbf::bench {

nlohmann::json benchControl(const ControlBenchSettings& s) {
  const ExperimentConfig cfg = detail::benchConfig(s.config);
  const std::vector<ControllerKind> kinds{ControllerKind::Nominal, ControllerKind::Robust};
  Walker walker(loadWalkSetup(cfg, kinds));
  WalkOptions o = detail::benchWalk();
  const WalkResult rec = walker.walk(o);
  const detail::RecordedStates st = detail::recordedStates(cfg, walker, rec);
  nlohmann::json j;
  const ControllerKind nominal = ControllerKind::Nominal, robust = ControllerKind::Robust;
  j["control_step_us"] = {{toString(nominal), medianControlStep(st, walker, nominal)},
                          {toString(robust), medianControlStep(st, walker, robust)},
                          {"states", st.x.size()}};
  // Best of several passes (the machine may be shared): the same walk, no recording.
  o.record = false;
  const int passes = 5;
  WalkResult w = walker.walk(o);
  for (int p = 1; p < passes; ++p) {
    const WalkResult again = walker.walk(o);
    if (again.wall_time < w.wall_time) w = again;
  }
  j["walk"] = {{"controller", toString(o.controller)}, {"load_kg", 15.0}, {"seed", 3},       {"steps", w.landings.size()},
               {"sim_time_s", w.sim_time}, {"wall_time_s", w.wall_time}, {"realtime_factor", w.sim_time / w.wall_time},
               {"passes", passes}};
  // The same walk on the MuJoCo plant (docs/mujoco.md), best of the same number of passes: the real-time factor
  // of what was simulated (a walk that fails stops early; `steps` and `success` say how far it got).
  ExperimentConfig on_mujoco = cfg;
  on_mujoco.plant.kind = PlantKind::Mujoco;
  Walker mujoco(loadWalkSetup(on_mujoco, kinds));
  WalkResult wm = mujoco.walk(o);
  for (int p = 1; p < passes; ++p) {
    const WalkResult again = mujoco.walk(o);
    if (again.wall_time < wm.wall_time) wm = again;
  }
  // MuJoCo's own stepping, in the same run: mj_step alone on the walk's model (15 kg), from its qpos0 with zero
  // torques, as many steps as the walk simulated (the feet spheres are its only collisions: 0-2 contacts, as in
  // the walk), best of the same passes.
  MujocoRabbitModel alone(walker.setup().description, Options{15.0, cfg.load_position, cfg.rotor_inertia},
                          on_mujoco.plant.mujoco);
  mjModel* mm = alone.model();
  mjData* md = alone.data();
  const long mj_steps = std::lround(wm.sim_time / mm->opt.timestep);
  double mj_best = 1e30;
  for (int p = 0; p < passes; ++p) {
    mj_resetData(mm, md);
    const auto t0 = Clock::now();
    for (long k = 0; k < mj_steps; ++k) mj_step(mm, md);
    mj_best = std::min(mj_best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  j["walk_mujoco"] = {{"controller", toString(o.controller)}, {"load_kg", 15.0}, {"seed", 3},
                      {"steps", wm.landings.size()}, {"success", wm.success}, {"sim_time_s", wm.sim_time},
                      {"wall_time_s", wm.wall_time}, {"realtime_factor", wm.sim_time / wm.wall_time},
                      {"passes", passes}, {"mj_steps", mj_steps}, {"mujoco_alone_wall_time_s", mj_best},
                      {"mujoco_alone_realtime_factor", wm.sim_time / mj_best},
                      {"fraction_of_mujoco_alone", mj_best / wm.wall_time}};
  const auto dir = std::filesystem::temp_directory_path() / "rcbf_bench_campaign";
  for (int jobs : {1, 2}) {
    std::filesystem::remove_all(dir);
    CampaignSettings cs;
    cs.runs = s.runs;
    cs.seed = 1;
    cs.jobs = jobs;
    cs.out_dir = dir.string();
    const CampaignResult r = runCampaign(cs, cfg, walkWorkers(cfg, cs.controllers));
    j["campaign"]["runs"] = s.runs;
    j["campaign"]["controllers"] = names(cs.controllers);
    j["campaign"]["wall_time_s_j" + std::to_string(jobs)] = r.wall_time;
  }
  std::filesystem::remove_all(dir);
  return j;
}

}  // namespace rcbf::bench

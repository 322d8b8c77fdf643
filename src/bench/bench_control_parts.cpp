// `rcbf bench control --parts`: where the microseconds of a control step and of one walk sample go.
//
// Control step (over the states of a recorded 15 kg robust walk, each with its step's gait and footstep barrier):
// the control model's parts by prefix differences (loop k runs parts 1..k on every state, exactly as
// RabbitControlModel::evaluate orders them, so the kinematics cache hits and misses as there; part k = loop k -
// loop k-1, each loop the best of `passes`), the controller's phases by ControllerSettings::timing (clock reads
// between the phases; their cost is measured and reported).
// Walk sample: a profiled walk (WalkOptions::profile: a clock read between the parts of the sample loop), the
// plant's share split with its work counters and the cost of one flow and one guard evaluation on the true model.
#include "rcbf/bench/bench.hpp"

#include "recorded_walk.hpp"

#include "rcbf/walking/robot/contact.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <vector>

namespace rcbf::bench {
namespace {

using namespace rcbf::walking;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The cost of one steady_clock read (us): the bias each timed phase carries.
double clockReadUs() {
  const int n = 100000;
  const auto t0 = Clock::now();
  Clock::time_point t{};
  for (int i = 0; i < n; ++i) t = std::max(t, Clock::now());
  return seconds(t0, Clock::now()) * 1e6 / n;
}

// The control step of `kind` on the recorded states, in parts (us per state).
nlohmann::json controlStepParts(const ExperimentConfig& cfg, const Walker& walker, const detail::RecordedStates& st,
                                ControllerKind kind, int passes) {
  const Rabbit& rabbit = walker.nominal();
  const RabbitControlSettings rs = rabbitControlSettings(cfg);
  const ContactLimits limits = contactLimits(rabbit, rs.min_normal_fraction, rs.friction);
  RabbitWorkspace ws(rabbit);
  const auto& data = st.data;
  const ControllerSpec& spec = walker.setup().controller(kind);
  control::AffineTerms terms(spec.dims);
  OutputTerms outputs;
  Eigen::VectorXd xv(kNx);  // the AffineSystem interface's vector, allocated once (as the walk's feedback)
  double sink = 0.0;  // keeps every part's result alive
  // Loop `upto`: parts 1..upto on every state; 6 = the whole control model (evaluate), 7 = evaluate + compute.
  const auto loop = [&](int upto) {
    control::Controller ctrl(spec.dims, spec.settings, spec.bounds);
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < st.x.size(); ++i) {
      const Vec10& x = st.x[i];
      const RabbitControlModel& model = *st.models[static_cast<std::size_t>(st.model[i])];
      if (upto >= 6) {
        xv = x;
        model.evaluate(*data[static_cast<std::size_t>(st.model[i])], xv, terms);
        if (upto == 7) sink += ctrl.compute(terms).u[0];
        sink += terms.y[0];
        continue;
      }
      const Vec5 q = x.head<5>(), dq = x.tail<5>();
      pinnedDynamics(rabbit, ws, q, dq);
      sink += ws.D(0, 0);
      if (upto < 2) continue;
      const Cholesky5& llt = pinnedFactor(ws);
      const Mat54 Dinv_B = llt.solve(inputMatrix());
      const Vec5 Dinv_H = llt.solve(ws.H);
      sink += Dinv_B(0, 0) + Dinv_H[0];
      if (upto < 3) continue;
      outputDynamicsFromSolved(model.gait(), q, dq, Dinv_B, Dinv_H, outputs);
      sink += outputs.Lf2y[0];
      if (upto < 4) continue;
      sink += swingFoot(rabbit, ws, x).Jdot_dq[0];
      if (upto < 5) continue;
      sink += contactRows(groundReaction(rabbit, ws, x, Dinv_B, Dinv_H), limits).b[0];
    }
    return seconds(t0, Clock::now()) * 1e6 / static_cast<double>(st.x.size());
  };
  std::array<double, 8> best{};  // best[k]: loop k, us per state (best[0] = 0: nothing)
  for (int k = 1; k <= 7; ++k) best[k] = 1e30;
  for (int p = 0; p < passes; ++p)
    for (int k = 1; k <= 7; ++k) best[k] = std::min(best[k], loop(k));
  const auto part = [&](int k) { return std::max(0.0, best[k] - best[k - 1]); };
  // The controller's phases: one timed pass (medians per state).
  control::ControllerSettings timed = spec.settings;
  timed.timing = true;
  control::Controller ctrl(spec.dims, timed, spec.bounds);
  std::vector<double> validate, terms_t, build, solve, finish, iterations;
  for (std::size_t i = 0; i < st.x.size(); ++i) {
    const std::size_t m = static_cast<std::size_t>(st.model[i]);
    xv = st.x[i];
    st.models[m]->evaluate(*data[m], xv, terms);
    const control::ControlResult& r = ctrl.compute(terms);
    validate.push_back(r.timing.validate * 1e6);
    terms_t.push_back(r.timing.terms * 1e6);
    build.push_back(r.timing.build * 1e6);
    solve.push_back(r.timing.solve * 1e6);
    finish.push_back(r.timing.finish * 1e6);
    iterations.push_back(r.qp_iterations);
  }
  nlohmann::json j;
  j["model"] = {{"dynamics", part(1)},      {"factorisation", part(2)}, {"outputs", part(3)},
                {"swing_foot", part(4)},    {"contact_rows", part(5)},  {"barriers_and_copy", part(6)},
                {"total", best[6]}};
  j["controller"] = {{"validate", median(validate)},     {"terms", median(terms_t)}, {"qp_build", median(build)},
                     {"qp_solve", median(solve)},        {"finish", median(finish)},
                     {"total_untimed", part(7)},         {"qp_iterations_median", median(iterations)}};
  j["step_mean"] = best[7];
  j["sink"] = sink == 12345.678 ? 1 : 0;  // (never: the parts must not be optimised away)
  return j;
}

// One profiled walk: per-sample means (us) of the sample loop's parts and the plant's work.
nlohmann::json walkSampleParts(const ExperimentConfig& cfg, Walker& walker, const WalkResult& rec, double load,
                               int passes) {
  WalkOptions o;
  o.controller = ControllerKind::Robust;
  o.load = load;
  o.seed = rec.options.seed;
  o.profile = true;
  WalkResult w = walker.walk(o);
  for (int p = 1; p < passes; ++p) {
    WalkResult again = walker.walk(o);
    if (again.profile.total() < w.profile.total()) w = std::move(again);
  }
  const WalkProfile& pr = w.profile;
  const double n = static_cast<double>(std::max(1L, pr.samples));
  const auto us = [n](double s) { return s * 1e6 / n; };
  // One flow evaluation (the true model's acceleration) and one guard (the swing foot's height) on the recorded
  // states, and the ground reaction the rigid plant computes at each sample.
  const Rabbit truth(walker.setup().description, Options{load, cfg.load_position, cfg.rotor_inertia, {}});
  RabbitWorkspace ws(truth);
  std::vector<Vec10> xs;
  std::vector<Vec4> us_;
  for (const auto& s : rec.trajectory) {
    xs.push_back(s.x);
    us_.push_back(s.u);
  }
  double sink = 0.0;
  const auto each = [&](auto&& f) {
    double best = 1e30;
    for (int p = 0; p < passes; ++p) {
      const auto t0 = Clock::now();
      for (std::size_t i = 0; i < xs.size(); ++i) sink += f(i);
      best = std::min(best, seconds(t0, Clock::now()) * 1e6 / static_cast<double>(xs.size()));
    }
    return best;
  };
  // Each sample's first stage repeats the state of the last stage before it (the dynamics cache: only the solve
  // remains), and so does the ground reaction at the sample.
  const double flow_us = each([&](std::size_t i) { return acceleration(truth, ws, xs[i], us_[i])[0]; });
  const double repeat_us = each([&](std::size_t i) {
                             acceleration(truth, ws, xs[i], us_[i]);
                             return acceleration(truth, ws, xs[i], -us_[i])[0];
                           }) - flow_us;
  const double guard_us = each([&](std::size_t i) { return swingFootHeight(truth, ws, xs[i].head<5>()); });
  const double reaction_us = each([&](std::size_t i) {
                               acceleration(truth, ws, xs[i], us_[i]);
                               return groundReactionForce(truth, ws, xs[i], us_[i])[1];
                             }) - flow_us;
  const double flows = static_cast<double>(pr.plant_work.flow_evaluations) / n;
  const double new_flows = std::max(0.0, flows - 1.0);  // at states the flow had not seen
  const double guards = static_cast<double>(pr.plant_work.guard_evaluations) / n;
  const double plant = us(pr.plant);
  const double parts = new_flows * flow_us + repeat_us + guards * guard_us + reaction_us;
  nlohmann::json j;
  j["walk"] = {{"controller", "robust"}, {"load_kg", load}, {"seed", o.seed}, {"samples", pr.samples},
               {"steps", w.landings.size()}, {"success", w.success}, {"passes", passes}};
  j["sample_us"] = {{"read", us(pr.read)},       {"policy", us(pr.policy)},   {"model", us(pr.model)},
                    {"controller", us(pr.compute)}, {"plant", plant},       {"monitor", us(pr.monitor)},
                    {"record", us(pr.record)},   {"step", us(pr.step)},       {"total", us(pr.total())},
                    {"unprofiled", w.wall_time * 1e6 / n}};
  j["controller_us"] = {{"validate", us(pr.controller.validate)}, {"terms", us(pr.controller.terms)},
                        {"qp_build", us(pr.controller.build)},    {"qp_solve", us(pr.controller.solve)},
                        {"finish", us(pr.controller.finish)}};
  j["plant_us"] = {{"flow_evaluations_per_sample", flows},
                   {"guard_evaluations_per_sample", guards},
                   {"integrator_steps_per_sample", static_cast<double>(pr.plant_work.steps) / n},
                   {"flow_evaluation", flow_us},
                   {"flow_evaluation_repeated_state", repeat_us},
                   {"guard_evaluation", guard_us},
                   {"flows", new_flows * flow_us + repeat_us},
                   {"guards", guards * guard_us},
                   {"ground_reaction", reaction_us},
                   {"integrator_and_events", plant - parts}};
  j["sink"] = sink == 12345.678 ? 1 : 0;
  return j;
}

}  // namespace

nlohmann::json benchControlParts(const ControlBenchSettings& s) {
  const ExperimentConfig cfg = detail::benchConfig(s.config);
  const std::vector<ControllerKind> kinds = controllerKinds();
  Walker walker(loadWalkSetup(cfg, kinds));
  const WalkOptions o = detail::benchWalk();
  const WalkResult rec = walker.walk(o);
  const detail::RecordedStates st = detail::recordedStates(cfg, walker, rec);
  const int passes = 5;
  nlohmann::json j;
  j["method"] = "model parts: prefix differences over the recorded states, best of passes; controller phases: "
                "ControllerSettings::timing medians (each carries about one clock read); walk: WalkOptions::profile";
  j["states"] = st.x.size();
  j["clock_read_us"] = clockReadUs();
  for (ControllerKind k : {ControllerKind::Nominal, ControllerKind::Robust})
    j["control_step_parts_us"][toString(k)] = controlStepParts(cfg, walker, st, k, passes);
  // Every kind in a live walk (15 kg, seed 3): the median of policy + model + compute() per sample.
  for (ControllerKind k : kinds) {
    WalkOptions ok = o;
    ok.controller = k;
    ok.record = false;
    ok.profile = true;
    double best = 1e30;
    long samples = 0;
    for (int p = 0; p < 3; ++p) {
      const WalkResult w = walker.walk(ok);
      best = std::min(best, median(w.profile.control_per_sample) * 1e6);
      samples = w.profile.samples;
    }
    j["control_step_walk_us"][toString(k)] = {{"median", best}, {"samples", samples}};
  }
  j["walk_sample_parts"] = walkSampleParts(cfg, walker, rec, 15.0, passes);
  return j;
}

}  // namespace rcbf::bench

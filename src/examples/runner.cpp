// The common closed loop of the examples: estimate the bounds, build the controller, simulate the true model.
#include "setup.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/hybrid/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rcbf::control {

std::vector<std::string> exampleNames() { return {"point-mass", "acc"}; }

void ExampleConfig::validate() const {
  const std::vector<std::string> names = exampleNames();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw rcbf::InputError("example '" + name + "': expected point-mass or acc");
  auto finite = [](const char* f, double v) {
    if (!std::isfinite(v)) throw rcbf::InputError(std::string("example.") + f + " must be finite");
  };
  finite("t_final", t_final);
  finite("dt", dt);
  finite("force_x", force_x);
  finite("force_y", force_y);
  if (t_final < 0.0) throw rcbf::InputError("example.t_final must be >= 0 (0 = default)");
  if (dt < 0.0) throw rcbf::InputError("example.dt must be >= 0 (0 = default)");
  if (!(mass_factor_min > 0.0 && mass_factor_min <= 1.0 && mass_factor_max >= 1.0))
    throw rcbf::InputError("example.mass_factor_min/max: expected 0 < min <= 1 <= max");
  if (!(mass_factor > 0.0)) throw rcbf::InputError("example.mass_factor must be > 0");
  if (!(drag_factor_min > 0.0 && drag_factor_min <= 1.0 && drag_factor_max >= 1.0))
    throw rcbf::InputError("example.drag_factor_min/max: expected 0 < min <= 1 <= max");
  if (!(drag_factor > 0.0)) throw rcbf::InputError("example.drag_factor must be > 0");
  if (!(force_max >= 0.0)) throw rcbf::InputError("example.force_max must be >= 0");
  if (!(margin >= 1.0)) throw rcbf::InputError("example.margin must be >= 1");
}

ExampleRun runExample(const ExampleConfig& config_in) {
  config_in.validate();
  ExampleRun run;
  run.config = config_in;
  detail::ExampleSetup s = run.config.name == "acc" ? detail::makeAcc(run.config) : detail::makePointMass(run.config);
  if (!(s.dt > 0.0 && s.t_final > s.dt)) throw rcbf::InputError("example: expected 0 < dt < t_final");
  run.state_names = s.state_names;
  run.input_names = s.input_names;

  // Uncertainty bounds over the model family (recorded for every run; used by the robust modes).
  std::vector<const AffineSystem*> family;
  for (const auto& f : s.family) family.push_back(f.get());
  EstimatorSettings es;
  es.margin = run.config.margin;
  es.u_min = s.settings.u_min;
  es.u_max = s.settings.u_max;
  const UncertaintyEstimate est = estimateUncertainty(*s.nominal, family, s.states, es);
  run.summary.bounds = est.bounds;

  s.settings.mode = run.config.mode;
  Controller controller(s.nominal->dimensions(), s.settings, est.bounds);
  std::vector<double> step_us;
  step_us.reserve(static_cast<std::size_t>(s.t_final / s.dt) + 2);
  const std::unique_ptr<SystemData> data = s.nominal->createData();
  hybrid::FunctionController law([&](double t, const Eigen::VectorXd& x) {
    const auto t0 = std::chrono::steady_clock::now();
    const ControlResult& r = controller.compute(*s.nominal, *data, x);
    step_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    ExampleSample row;
    row.t = t;
    row.x = x;
    row.u = r.u;
    row.mu = r.mu;
    row.V = r.V;
    row.safety = s.safety(x);
    row.cbf_h = s.cbf_h(x);
    row.barrier_margin = r.barrier_margin(0);
    row.clf_margin = r.clf_margin;
    row.tracking_error = s.tracking_error(x);
    row.fallback = r.fallback;
    row.status = r.status;
    run.samples.push_back(row);
    return r.u;
  });
  hybrid::SimulationSettings ss;
  ss.t_final = s.t_final;
  ss.control_period = s.dt;
  ss.rtol = 1e-9;
  ss.atol = 1e-10;
  const hybrid::SimulationResult sim = hybrid::simulate(*s.truth, 0.0, s.x0, law, ss);

  ExampleSummary& sum = run.summary;
  sum.stop_reason = hybrid::toString(sim.reason);
  sum.samples = static_cast<long>(run.samples.size());
  sum.input_limit = s.input_limit;
  sum.min_barrier = s.safety(sim.x_end);
  sum.min_cbf_h = s.cbf_h(sim.x_end);
  const double du_tol = 1e-6 * s.input_limit;
  Eigen::VectorXd last_du;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const ExampleSample& r = run.samples[k];
    sum.min_barrier = std::min(sum.min_barrier, r.safety);
    sum.min_cbf_h = std::min(sum.min_cbf_h, r.cbf_h);
    sum.max_abs_input = std::max(sum.max_abs_input, r.u.cwiseAbs().maxCoeff());
    if (r.fallback != Fallback::None) ++sum.qp_fallbacks;
    if (k == 0) continue;
    const Eigen::VectorXd du = r.u - run.samples[k - 1].u;
    sum.max_du = std::max(sum.max_du, du.cwiseAbs().maxCoeff());
    if (last_du.size() == du.size())
      for (Eigen::Index i = 0; i < du.size(); ++i)
        if (std::abs(du(i)) > du_tol && std::abs(last_du(i)) > du_tol && (du(i) > 0) != (last_du(i) > 0))
          ++sum.du_sign_changes;
    last_du = du;
  }
  sum.final_tracking_error = s.tracking_error(sim.x_end);
  const double t_tail = 0.75 * s.t_final;
  for (const ExampleSample& r : run.samples)
    if (r.t >= t_tail) sum.tail_tracking_error = std::max(sum.tail_tracking_error, r.tracking_error);
  if (!step_us.empty()) {
    std::nth_element(step_us.begin(), step_us.begin() + step_us.size() / 2, step_us.end());
    sum.control_step_median_us = step_us[step_us.size() / 2];
  }
  return run;
}

}  // namespace rcbf::control

// `rcbf example NAME --controller nominal|robust-clf|robust --out DIR`: the small closed-loop examples of the control
// layer (point mass behind a wall, adaptive cruise control). Writes trajectory.csv and summary.json.
#include "command.hpp"
#include "rcbf/examples/control.hpp"
#include "rcbf/walking/walk/controller_kind.hpp"
#include "rcbf/version.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

namespace {

using rcbf::control::ExampleConfig;
using rcbf::control::ExampleRun;

nlohmann::json boundsJson(const rcbf::control::UncertaintyBounds& b) {
  auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  return {{"delta_H_max", b.delta_H_max},           {"delta_G_max", b.delta_G_max},
          {"barrier_delta1", vec(b.barrier_delta1)}, {"barrier_delta2", vec(b.barrier_delta2)},
          {"constraint_delta1", vec(b.constraint_delta1)}, {"constraint_delta2", vec(b.constraint_delta2)},
          {"margin", b.margin}};
}

void writeTrajectory(const std::filesystem::path& file, const ExampleRun& run) {
  std::ofstream out(file);
  if (!out) throw rcbf::cli::InputError("cannot write " + file.string());
  out << std::setprecision(12) << "t";
  for (const auto& n : run.state_names) out << "," << n;
  for (const auto& n : run.input_names) out << "," << n;
  for (const auto& n : run.input_names) out << ",mu_" << n;
  out << ",V,safety,cbf_h,barrier_margin,clf_margin,tracking_error,fallback,qp_status\n";
  for (const auto& s : run.samples) {
    out << s.t;
    for (Eigen::Index i = 0; i < s.x.size(); ++i) out << "," << s.x(i);
    for (Eigen::Index i = 0; i < s.u.size(); ++i) out << "," << s.u(i);
    for (Eigen::Index i = 0; i < s.mu.size(); ++i) out << "," << s.mu(i);
    out << "," << s.V << "," << s.safety << "," << s.cbf_h << "," << s.barrier_margin << "," << s.clf_margin << ","
        << s.tracking_error << "," << rcbf::control::toString(s.fallback) << "," << rcbf::qp::toString(s.status)
        << "\n";
  }
}

nlohmann::json summaryJson(const ExampleRun& run, rcbf::walking::ControllerKind kind) {
  const ExampleConfig& c = run.config;
  const auto& s = run.summary;
  nlohmann::json config = {{"example", c.name},
                           {"controller", rcbf::walking::toString(kind)},
                           {"barrier", rcbf::control::toString(c.barrier)},
                           {"t_final", c.t_final},
                           {"dt", c.dt},
                           {"mass_factor", c.mass_factor},
                           {"mass_factor_range", {c.mass_factor_min, c.mass_factor_max}},
                           {"margin", c.margin}};
  if (c.name == "point-mass") {
    config["force"] = {c.force_x, c.force_y};
    config["force_max"] = c.force_max;
    config["target"] = {c.target_x, c.target_y};
  } else {
    config["drag_factor"] = c.drag_factor;
    config["drag_factor_range"] = {c.drag_factor_min, c.drag_factor_max};
  }
  return {{"version", rcbf::kVersion},
          {"git", rcbf::kGitDescribe},
          {"config", config},
          {"uncertainty_bounds", boundsJson(s.bounds)},
          {"min_barrier", s.min_barrier},
          {"min_cbf_h", s.min_cbf_h},
          {"max_abs_input", s.max_abs_input},
          {"input_limit", s.input_limit},
          {"qp_fallbacks", s.qp_fallbacks},
          {"max_du", s.max_du},
          {"du_sign_changes", s.du_sign_changes},
          {"final_tracking_error", s.final_tracking_error},
          {"tail_tracking_error", s.tail_tracking_error},
          {"control_step_median_us", s.control_step_median_us},
          {"samples", s.samples},
          {"stop_reason", s.stop_reason}};
}

}  // namespace

RCBF_COMMAND(300, [](CLI::App& app, std::function<int()>& run) {
  auto* sub = app.add_subcommand("example", "Run a small control example (point-mass, acc): trajectory.csv, summary.json");
  auto cfg = std::make_shared<ExampleConfig>();
  auto controller = std::make_shared<std::string>(rcbf::walking::toString(rcbf::walking::ControllerKind::Nominal));
  auto barrier = std::make_shared<std::string>("exponential");
  auto out = std::make_shared<std::string>();
  sub->add_option("name", cfg->name, "point-mass or acc")->required();
  sub->add_option("--controller", *controller, "nominal | robust-clf | robust");
  sub->add_option("--barrier", *barrier, "exponential | reciprocal");
  sub->add_option("--out", *out, "output folder")->required();
  sub->add_option("--t-final", cfg->t_final, "s (0 = example default)");
  sub->add_option("--dt", cfg->dt, "control period s (0 = example default)");
  sub->add_option("--mass-factor", cfg->mass_factor, "true mass / nominal mass");
  sub->add_option("--force-x", cfg->force_x, "point-mass: unknown force x [N]");
  sub->add_option("--force-y", cfg->force_y, "point-mass: unknown force y [N]");
  sub->add_option("--drag-factor", cfg->drag_factor, "acc: true drag / nominal drag");
  sub->add_option("--margin", cfg->margin, "factor on the estimated uncertainty bounds (>= 1)");
  sub->add_option("--target-x", cfg->target_x, "point-mass target x [m]");
  sub->add_option("--target-y", cfg->target_y, "point-mass target y [m]");
  sub->callback([&run, cfg, controller, barrier, out] {
    run = [cfg, controller, barrier, out] {
      ExampleConfig c = *cfg;
      // The experiment's controller names (controller_kind.hpp); an example has no footstep barriers and no
      // load estimate, so of them only the three QP forms.
      using rcbf::walking::ControllerKind;
      const ControllerKind kind = rcbf::walking::controllerKindFromString(*controller);
      if (kind != ControllerKind::Nominal && kind != ControllerKind::RobustClf && kind != ControllerKind::Robust)
        throw rcbf::InputError("--controller: expected nominal, robust-clf or robust for an example, got '" +
                               *controller + "'");
      c.mode = rcbf::walking::controlMode(kind);
      if (*barrier == "exponential") c.barrier = rcbf::control::BarrierKind::Exponential;
      else if (*barrier == "reciprocal") c.barrier = rcbf::control::BarrierKind::Reciprocal;
      else throw rcbf::cli::InputError("--barrier '" + *barrier + "': expected exponential or reciprocal");
      const ExampleRun r = rcbf::control::runExample(c);
      const std::filesystem::path dir(*out);
      std::filesystem::create_directories(dir);
      writeTrajectory(dir / "trajectory.csv", r);
      const nlohmann::json j = summaryJson(r, kind);
      std::ofstream(dir / "summary.json") << j.dump(2) << "\n";
      std::cout << c.name << " (" << rcbf::walking::toString(kind) << "): min_barrier " << r.summary.min_barrier
                << ", max |u| " << r.summary.max_abs_input << " (limit " << r.summary.input_limit << "), qp_fallbacks "
                << r.summary.qp_fallbacks << ", max du " << r.summary.max_du << " -> " << dir.string() << "\n";
      return rcbf::cli::kExitOk;
    };
  });
});

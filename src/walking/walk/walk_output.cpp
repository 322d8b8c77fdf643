// Files of one stepping-stone run.
#include "rcbf/walking/walk/walk_output.hpp"

#include "rcbf/walking/plant/plant_kind.hpp"

#include "rcbf/hybrid/csv_writer.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/version.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace rcbf::walking {

void writeTrajectoryCsv(const WalkResult& r, double nominal_mass, double gravity, const std::string& path) {
  std::vector<std::string> cols{"t", "step", "gait", "stance_x"};
  for (const char* n : kCoordinateNames) cols.push_back(n);
  for (const char* n : kCoordinateNames) cols.push_back(std::string("d") + n);
  for (const char* n : {"u31", "u32", "u41", "u42"}) cols.push_back(n);
  for (const char* n : {"F", "N", "N_over_mg", "F_over_N", "swing_x", "swing_z", "g1", "g2", "g3", "h1", "h2", "h3", "V",
                        "fallback", "slip", "stance_contact", "swing_contact"})
    cols.push_back(n);
  for (const char* n : {"stance_foot", "stance_knee", "hip", "swing_knee", "swing_foot", "torso_top"}) {
    cols.push_back(std::string(n) + "_x");
    cols.push_back(std::string(n) + "_z");
  }
  hybrid::CsvWriter csv(path, cols);
  const double mg = nominal_mass * gravity;
  for (const auto& s : r.trajectory) {
    csv.add(s.t).add(s.step).add(s.gait).add(s.stance_x);
    csv.add(Eigen::VectorXd(s.x)).add(Eigen::VectorXd(s.u));
    csv.add(s.lambda[0]).add(s.lambda[1]).add(s.lambda[1] / mg).add(s.lambda[0] / s.lambda[1]);
    csv.add(s.swing[0]).add(s.swing[1]);
    csv.add(s.footstep.g1).add(s.footstep.g2).add(s.footstep.g3);
    csv.add(s.footstep.h1).add(s.footstep.h2).add(s.footstep.h3).add(s.V).add(s.fallback);
    csv.add(s.slip).add(s.stance_contact ? 1 : 0).add(s.swing_contact ? 1 : 0);
    const Points& w = s.world;
    for (const Vec2* p : {&w.stance_foot, &w.stance_knee, &w.hip, &w.swing_knee, &w.swing_foot, &w.torso_top})
      csv.add((*p)[0]).add((*p)[1]);
    csv.endRow();
  }
}

void writeImpactsCsv(const WalkResult& r, const std::string& path) {
  hybrid::CsvWriter csv(path, {"step", "t", "foot_x", "stone_lo", "stone_hi", "step_length", "margin", "inside",
                               "impact_valid", "gait", "stone_top", "foot_z"});
  for (const auto& l : r.landings) {
    const int g = l.step - 1 < static_cast<int>(r.gait_per_step.size()) ? r.gait_per_step[l.step - 1] : -1;
    csv.add(l.step).add(l.t).add(l.foot_x).add(l.stone_lo).add(l.stone_hi).add(l.step_length).add(l.margin);
    csv.add(l.inside ? 1.0 : 0.0).add(l.impact_valid ? 1.0 : 0.0).add(g).add(l.stone_top).add(l.foot_z);
    csv.endRow();
  }
}

namespace {
double finiteOr(double v, double alt) { return std::isfinite(v) && std::abs(v) < 1e299 ? v : alt; }

nlohmann::json circleJson(const char* name, const Eigen::Vector2d& center, double radius, const char* keep) {
  return {{"name", name}, {"cx", center[0]}, {"cz", center[1]}, {"r", radius}, {"keep", keep}};
}
}  // namespace

std::string barrierCirclesJson(const WalkResult& r, const ExperimentConfig& config) {
  nlohmann::json out = nlohmann::json::array();
  const FootstepBarrierShape& shape = config.barriers;
  int step = -1;
  double stance_x = 0.0;
  for (const WalkSample& s : r.trajectory) {
    if (s.step == step && s.stance_x == stance_x) continue;
    step = s.step;
    stance_x = s.stance_x;
    // The window the monitor's footstep values use (WalkMonitor::currentWindow).
    const int target = std::min(step + 1, r.terrain.steps());
    const FootstepWindow w = barrierWindow(stepWindow(r.terrain, target, stance_x), shape);
    const Circle o2 = footstepCircle2(w, shape), o3 = footstepCircle3(w, shape);
    out.push_back({{"t", s.t},
                   {"step", step},
                   {"stance_x", stance_x},
                   {"l_min", w.l_min},
                   {"l_max", w.l_max},
                   {"circles",
                    {circleJson("O1", Eigen::Vector2d(-shape.R1, w.height), shape.R1 + w.l_max, "inside"),
                     circleJson("O2", o2.center, o2.radius, "outside"),
                     circleJson("O3", o3.center, o3.radius, "outside")}},
                   // g3's exit line (barriers.exit_line): g3 = max(O3's value, l_f - exit_line); null without it.
                   {"exit_line", shape.exit_line ? nlohmann::json(2.0 * o3.center.x()) : nlohmann::json(nullptr)}});
    // Stones at different heights: the target's top above the stance top and g3's "behind the corner" line
    // (g3 = max(..., corner - l_f)).
    if (hasHeights(w)) {
      out.back()["height"] = w.height;
      out.back()["corner"] = footstepCorner(w);
      if (shape.exit_line) out.back()["exit_line"] = o2.center.x();
    }
  }
  return out.dump();
}

std::string summaryJson(const WalkResult& r, const ExperimentConfig& config) {
  nlohmann::json j;
  j["version"] = std::string(kVersion) + " (" + kGitDescribe + ")";
  j["qp_kernel"] = qp::toString(qp::autoKernel());  // the controllers' QPs agree across kernels to round-off only
  j["controller"] = toString(r.options.controller);
  j["plant"] = toString(r.plant);
  j["seed"] = r.options.seed;
  j["load_kg"] = r.options.load;
  j["model_options"] = {{"load_mass", r.options.load},
                        {"load_position", r.options.load_position || config.load_position
                                              ? nlohmann::json(r.load_position)
                                              : nlohmann::json("torso_com")},
                        {"rotor_inertia", config.rotor_inertia},
                        {"nominal_model", "32 kg, no load"}};
  if (r.options.link_errors.any()) {
    nlohmann::json le = nlohmann::json::object();
    for (int i = 0; i < walking::LinkErrors::kLinks; ++i) {
      const auto& e = r.options.link_errors.links[static_cast<std::size_t>(i)];
      le[walking::LinkErrors::kNames[i]] = {{"mass", e.mass}, {"inertia", e.inertia}, {"com", e.com}};
    }
    j["model_options"]["link_errors"] = le;
  }
  j["model_options"]["link_hash"] = hexHash(linkErrorsHash(r.options.link_errors));
  j["model_options"]["load_position_m"] = r.load_position;
  // The MuJoCo plant's contact of the walk (drawn: from uncertainty.contact; else the config's plant: values; the
  // rigid plant ignores it).
  j["contact"] = {{"time_constant", r.contact.timeconst},
                  {"damping_ratio", r.contact.dampratio},
                  {"friction", r.contact.friction},
                  {"foot_radius", r.contact.foot_radius},
                  {"drawn", r.options.contact.has_value()}};
  j["success"] = r.success;
  if (r.failure) {
    const Failure& f = *r.failure;
    j["failure"] = {{"reason", toString(f.reason)}, {"time", f.t},        {"step", f.step},
                    {"value", f.value},             {"limit", f.limit},   {"margin", f.margin},
                    {"detail", f.detail}};
  } else {
    j["failure"] = nullptr;
  }
  j["steps"] = r.landings.size();
  j["landings"] = nlohmann::json::array();
  for (const auto& l : r.landings)
    j["landings"].push_back({{"step", l.step},
                             {"t", l.t},
                             {"foot_x", l.foot_x},
                             {"stone", {l.stone_lo, l.stone_hi}},
                             {"step_length", l.step_length},
                             {"margin", l.margin},
                             {"inside", l.inside},
                             {"impact_valid", l.impact_valid},
                             {"stone_top", l.stone_top},
                             {"foot_z", l.foot_z}});
  j["stones"] = nlohmann::json::array();
  for (const auto& s : r.terrain.stones)
    j["stones"].push_back({{"center", s.center}, {"width", s.width}, {"top", s.top}});
  j["terrain_heights"] = r.terrain.heights;
  j["floor"] = r.terrain.floor;
  j["max_height_change"] = r.terrain.maxHeightChange();
  j["gait_per_step"] = r.gait_per_step;
  if (!r.trajectory.empty()) {
    j["barrier_circles"] = nlohmann::json::parse(barrierCirclesJson(r, config));
    j["barrier_circles_in_qp"] = usesFootstepBarriers(r.options.controller);
  }
  if (!r.load_choices.empty()) {
    nlohmann::json lc = nlohmann::json::array();
    for (const auto& c : r.load_choices)
      lc.push_back({{"t", c.t}, {"mass", c.mass}, {"position", c.position}, {"samples", c.samples}});
    j["load_choices"] = lc;  // the adaptive controller's load estimate at each gait choice
  }
  const RunExtremes& e = r.extremes;
  j["min_h1"] = finiteOr(e.min_h1, 0.0);
  j["min_h2"] = finiteOr(e.min_h2, 0.0);
  j["min_h3"] = finiteOr(e.min_h3, 0.0);
  j["min_g3"] = finiteOr(e.min_g3, 0.0);
  j["min_g1"] = finiteOr(e.min_g1, 0.0);
  j["min_g2"] = finiteOr(e.min_g2, 0.0);
  j["min_normal_ratio"] = finiteOr(e.min_normal_ratio, 0.0);
  j["max_friction_ratio"] = e.max_friction_ratio;
  j["max_slip"] = e.max_slip;
  j["max_abs_u"] = e.max_abs_u;
  j["qp_fallbacks"] = r.qp_fallbacks;
  j["control_steps"] = r.control_steps;
  j["sim_time"] = r.sim_time;
  j["wall_time"] = r.wall_time;
  if (r.sensing.on) {  // the sensing model's draw and what the controller's reading missed (docs/sensing.md)
    nlohmann::json stones = nlohmann::json::array();
    for (const auto& s : r.sensing.stone_error) stones.push_back({s[0], s[1]});
    j["sensing"] = {{"torso_bias", r.sensing.torso_bias},
                    {"gain_error", r.sensing.gain_error},
                    {"stone_error", stones},
                    {"max_angle_error", r.sensing_stats.max_angle_error},
                    {"max_velocity_error", r.sensing_stats.max_velocity_error}};
  }
  j["config"] = nlohmann::json::parse(toJson(config));
  return j.dump(2);
}
}  // namespace rcbf::walking

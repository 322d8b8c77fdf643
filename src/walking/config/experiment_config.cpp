// Reading, validating and writing the experiment configuration.
#include "rcbf/walking/config/experiment_config.hpp"

#include "section_reader.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"
#include "rcbf/walking/robot/biped.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <limits>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace {

using yaml::join;

using config_detail::Reader;

void check(bool ok, const std::string& source, const std::string& key, const std::string& expected, double got) {
  if (!ok) {
    std::ostringstream s;
    s << source << ": " << key << ": expected " << expected << ", got " << got;
    throw rcbf::InputError(s.str());
  }
}

}  // namespace

void ExperimentConfig::validate() const {
  const auto& c = controller;
  const std::string& s = source;
  check(c.eps > 0 && c.eps < 1, s, "controller.eps", "a value in (0, 1)", c.eps);
  check(c.p > 0, s, "controller.p", "> 0", c.p);
  check(c.p1 > 0, s, "controller.p1", "> 0", c.p1);
  check(c.p2 > 0, s, "controller.p2", "> 0", c.p2);
  check(c.gamma > 0, s, "controller.gamma", "> 0", c.gamma);
  check(c.gamma_b > 0, s, "controller.gamma_b", "> 0", c.gamma_b);
  check(c.torque_limit > 0 && c.torque_limit <= 150.0, s, "controller.torque_limit",
        "a value in (0, 150] N m (the motors' limit)", c.torque_limit);
  check(c.contact_normal_min >= 0.1, s, "controller.contact_normal_min", ">= 0.1 (times m g)", c.contact_normal_min);
  check(c.contact_pull_mass >= 0 && c.contact_pull_mass <= 1000, s, "controller.contact_pull_mass",
        "a value in [0, 1000] kg (0: none)", c.contact_pull_mass);
  check(c.contact_friction > 0 && c.contact_friction <= 0.8, s, "controller.contact_friction", "a value in (0, 0.8]",
        c.contact_friction);
  check(barriers.R1 > 0, s, "barriers.R1", "> 0 m", barriers.R1);
  check(barriers.clearance > 0 && barriers.clearance < 0.1, s, "barriers.clearance", "a value in (0, 0.1) m",
        barriers.clearance);
  check(barriers.angle2 > 0 && barriers.angle2 < 1.5707963267948966, s, "barriers.angle2_deg", "a value in (0, 90) deg",
        barriers.angle2 * 180.0 / M_PI);
  check(barriers.inset >= 0 && 2 * barriers.inset < terrain.width, s, "barriers.inset",
        "a value in [0, terrain.width / 2) m", barriers.inset);
  try {
    walking::validate(terrain);
  } catch (const std::invalid_argument& e) {
    throw rcbf::InputError(s + ": " + e.what());
  }
  check(load_min >= 0, s, "load.min", ">= 0 kg", load_min);
  check(load_max >= load_min && load_max <= kLoadMassMax, s, "load.max", "a value in [load.min, 100] kg", load_max);
  // The upper limits of the positions are the torso's length: validateFor (the model file's).
  if (load_position) check(*load_position >= 0, s, "load.position", "a value >= 0 m (along the torso from the hip)",
                           *load_position);
  if (load_position_max) {
    if (!load_position)
      throw rcbf::InputError(s + ": uncertainty.load_position.min: expected a value with max");
    check(*load_position_max >= *load_position, s, "uncertainty.load_position.max", "a value >= min m",
          *load_position_max);
  }
  check(link_errors.mass >= 0 && link_errors.mass <= 0.5, s, "uncertainty.links.mass",
        "a relative error in [0, 0.5]", link_errors.mass);
  check(link_errors.inertia >= 0 && link_errors.inertia <= 0.5, s, "uncertainty.links.inertia",
        "a relative error in [0, 0.5]", link_errors.inertia);
  check(link_errors.com >= 0 && link_errors.com <= 0.5, s, "uncertainty.links.com", "a relative error in [0, 0.5]",
        link_errors.com);
  {
    const ContactSet& k = contact;
    const double ts = plant.mujoco.timestep;
    std::ostringstream two;
    two << "a time constant >= 2 MuJoCo timesteps (" << 2 * ts << " s; plant.timestep " << ts << " s)";
    auto both = [&](const std::optional<ContactRange>& r, const char* key, bool (*ok_min)(double, double),
                    const std::string& expected_min, double hi, const std::string& expected_max) {
      if (!r) return;
      const std::string p = std::string("uncertainty.contact.") + key;
      check(ok_min(r->min, ts), s, p + ".min", expected_min, r->min);
      check(r->max >= r->min, s, p + ".max", "a value >= min", r->max);
      check(r->max <= hi, s, p + ".max", expected_max, r->max);
    };
    both(k.timeconst, "time_constant", [](double v, double t) { return v >= 2 * t; }, two.str(), 1.0,
         "a time constant <= 1 s");
    both(k.dampratio, "damping_ratio", [](double v, double) { return v > 0; }, "a damping ratio > 0", 10.0,
         "a damping ratio <= 10");
    both(k.friction, "friction", [](double v, double) { return v > 0; }, "a friction coefficient > 0", 3.0,
         "a friction coefficient <= 3");
    both(k.foot_radius, "foot_radius", [](double v, double) { return v > 0; }, "a foot radius > 0 m", 0.05,
         "a foot radius <= 0.05 m");
  }
  check(failure.normal_min >= 0.1, s, "failure.normal_min",
        ">= 0.1 (paper: N >= 0.1 m g; criteria may be tightened, never loosened)", failure.normal_min);
  check(failure.friction > 0 && failure.friction <= 0.8, s, "failure.friction",
        "a value in (0, 0.8] (paper: |F/N| <= 0.8; criteria may be tightened, never loosened)", failure.friction);
  check(failure.hip_height_min > 0 && failure.hip_height_min < 0.8, s, "failure.hip_height_min",
        "a value in (0, 0.8) m", failure.hip_height_min);
  check(failure.torso_angle_max > 0 && failure.torso_angle_max < 1.6, s, "failure.torso_angle_max",
        "a value in (0, 1.6) rad", failure.torso_angle_max);
  check(failure.time_limit > 0 && failure.time_limit <= 600, s, "failure.time_limit", "a value in (0, 600] s",
        failure.time_limit);
  check(failure.slip_max > 0 && failure.slip_max <= 0.005, s, "failure.slip_max",
        "a value in (0, 0.005] m (stance-foot slip over 5 mm in a step fails; criteria may be tightened, never loosened)",
        failure.slip_max);
  check(control_period > 0 && control_period <= 0.01, s, "simulation.control_period", "a value in (0, 0.01] s",
        control_period);
  if (gaits.files.empty()) throw rcbf::InputError(s + ": gaits: expected at least one gait file");
  check(height_gaits.min <= height_gaits.max && height_gaits.min >= -1.0 && height_gaits.max <= 1.0, s,
        "height_gaits.max", "a value in [height_gaits.min, 1] m", height_gaits.max);
  for (std::size_t i = 0; i < height_gaits.masses.size(); ++i)
    check(height_gaits.masses[i] >= 0 && height_gaits.masses[i] <= kLoadMassMax &&
              (i == 0 || height_gaits.masses[i] > height_gaits.masses[i - 1]),
          s, "height_gaits.masses", "increasing values in [0, 100] kg", height_gaits.masses[i]);
  if (height_gaits.grid.empty() != height_gaits.masses.empty())
    throw rcbf::InputError(s + ": height_gaits.grid, height_gaits.masses: expected both or neither");
  check(adaptive.estimate_after > 0 && adaptive.estimate_after <= 1.0, s, "adaptive.estimate_after",
        "a value in (0, 1] s", adaptive.estimate_after);
  for (std::size_t i = 0; i < adaptive.masses.size(); ++i)
    check(adaptive.masses[i] >= 0 && adaptive.masses[i] <= kLoadMassMax && (i == 0 || adaptive.masses[i] > adaptive.masses[i - 1]),
          s, "adaptive.masses", "increasing values in [0, 100] kg", adaptive.masses[i]);
  for (std::size_t i = 0; i < adaptive.positions.size(); ++i)
    check(adaptive.positions[i] >= 0 &&
              (i == 0 || adaptive.positions[i] > adaptive.positions[i - 1]),
          s, "adaptive.positions", "increasing values >= 0 m", adaptive.positions[i]);
  if (adaptive.masses.empty() || adaptive.positions.empty())
    throw rcbf::InputError(s + ": adaptive.masses, adaptive.positions: expected at least one value each");
  if (model.empty()) throw rcbf::InputError(s + ": model: expected a model file path");
  if (bounds.empty()) throw rcbf::InputError(s + ": bounds: expected a bounds file path");
  // plant: (mujoco_settings.cpp); the MuJoCo timestep must divide the control period.
  walking::validate(plant.mujoco, s);
  if (plant.kind == PlantKind::Mujoco) {
    const double n = std::round(control_period / plant.mujoco.timestep);
    check(n >= 1 && std::abs(n * plant.mujoco.timestep - control_period) <= 1e-9 * control_period, s,
          "plant.timestep", "a divisor of simulation.control_period", plant.mujoco.timestep);
  }
  walking::validate(sensing, s, control_period);
}

namespace {

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw rcbf::InputError(source + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " +
                           e.msg);
  }
}

// `over` merged into a copy of `base`: mappings key by key (recursively), anything else replaced.
YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string k = kv.first.as<std::string>();
    out[k] = out[k] ? merged(out[k], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

// The document with its `base:` chain resolved (depth-limited against cycles).
YAML::Node withBase(YAML::Node root, const std::string& source, int depth = 0) {
  if (!root.IsMap() || !root["base"]) return root;
  const Reader r{source};
  if (!root["base"].IsScalar()) r.fail("base", "expected the path of a base experiment config");
  if (depth > 8) r.fail("base", "expected a chain of at most 8 base configs (a cycle?)");
  const std::string name = r.pathText(root["base"], "base");
  namespace fs = std::filesystem;
  fs::path path = fs::path(source).parent_path() / name;
  std::error_code ec;  // a name the system refuses (e.g. longer than 255 bytes: found by fuzz_config) is "not there"
  if (fs::path(name).is_absolute() || !fs::exists(path, ec)) {
    try {
      path = rcbf::resolveDataPath(name);
    } catch (const std::invalid_argument&) {
      r.fail("base", "cannot open the base config '" + name + "'");
    }
  }
  std::ifstream in(path);
  if (!in) r.fail("base", "cannot open the base config '" + name + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  YAML::Node base = withBase(parseYaml(ss.str(), path.string()), path.string(), depth + 1);
  if (base.IsNull()) base = YAML::Node(YAML::NodeType::Map);
  if (!base.IsMap()) r.fail("base", "the base config '" + name + "' is not a mapping");
  root.remove("base");
  // The uncertainty section's load and terrain replace the base's top-level ones (and the reverse).
  const YAML::Node u = root["uncertainty"];
  if (u && u.IsMap() && u["load"]) base.remove("load");
  if (u && u.IsMap() && u["terrain"]) base.remove("terrain");
  if (u && u.IsMap() && u["load_position"] && base["load"] && base["load"].IsMap()) base["load"].remove("position");
  YAML::Node bu = base["uncertainty"];
  if (bu && bu.IsMap()) {
    if (root["load"]) bu.remove("load");
    if (root["load"] && root["load"].IsMap() && root["load"]["position"]) bu.remove("load_position");
    if (root["terrain"]) bu.remove("terrain");
  }
  return merged(base, root);
}

// A range {min, max} or a single number (min = max) at node[key]; checks min >= lo, max >= min and max <= hi.
void range(const Reader& r, const YAML::Node& node, const std::string& path, const char* key, double lo, double hi,
           const char* unit, double& min, double& max) {
  const YAML::Node v = node[key];
  const std::string p = join(path, key);
  auto show = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  if (v.IsScalar()) {
    r.number(node, path, key, min);
    max = min;
    if (!(min >= lo && min <= hi))
      r.fail(p, "expected a value in [" + show(lo) + ", " + show(hi) + "] " + unit + ", got " + show(min));
    return;
  }
  r.keys(v, p, {"min", "max"});
  if (!v["min"] || !v["max"]) r.fail(p, "expected a number or a mapping with min and max");
  r.number(v, p, "min", min);
  r.number(v, p, "max", max);
  if (!(min >= lo && min <= hi))
    r.fail(p + ".min", "expected a value in [" + show(lo) + ", " + show(hi) + "] " + unit + ", got " + show(min));
  if (!(max >= min)) r.fail(p + ".max", "expected a value >= min (" + show(min) + "), got " + show(max));
  if (!(max <= hi)) r.fail(p + ".max", "expected a value <= " + show(hi) + " " + unit + ", got " + show(max));
}

// terrain: stones, step_min, step_max, width; heights: height {min, max} (or height_min / height_max), drift_max,
// floor; kind: stones | stairs (rise, up). The ranges are checked by walking::validate(TerrainSettings).
void terrainKeys(const Reader& r, const YAML::Node& n, const std::string& path, TerrainSettings& t) {
  r.keys(n, path, {"kind", "stones", "step_min", "step_max", "width", "height", "height_min", "height_max",
                   "drift_max", "floor", "rise", "up"});
  if (const YAML::Node k = n["kind"]) {
    if (!k.IsScalar() || !parseTerrainKind(k.Scalar(), t.kind))
      r.fail(join(path, "kind"), "expected stones or stairs, got '" + (k.IsScalar() ? k.Scalar() : std::string("?")) + "'");
  }
  r.integer(n, path, "stones", t.stones);
  r.number(n, path, "step_min", t.step_min);
  r.number(n, path, "step_max", t.step_max);
  r.number(n, path, "width", t.width);
  if (n["height"] && (n["height_min"] || n["height_max"]))
    r.fail(join(path, "height"), "expected height: {min, max} or height_min / height_max, not both");
  if (const YAML::Node h = n["height"]) {
    if (h.IsScalar()) {
      r.number(n, path, "height", t.height_min);
      t.height_max = t.height_min;
    } else {
      r.keys(h, join(path, "height"), {"min", "max"});
      if (!h["min"] || !h["max"]) r.fail(join(path, "height"), "expected a number or a mapping with min and max");
      r.number(h, join(path, "height"), "min", t.height_min);
      r.number(h, join(path, "height"), "max", t.height_max);
    }
  }
  r.number(n, path, "height_min", t.height_min);
  r.number(n, path, "height_max", t.height_max);
  r.number(n, path, "drift_max", t.drift_max);
  r.number(n, path, "floor", t.floor);
  r.number(n, path, "rise", t.stair_rise);
  r.integer(n, path, "up", t.stair_up);
}

void uncertaintyKeys(const Reader& r, const YAML::Node& root, ExperimentConfig& cfg) {
  const YAML::Node n = root["uncertainty"];
  const std::string u = "uncertainty";
  r.keys(n, u, {"load", "load_position", "links", "terrain", "contact"});
  if (n["load"]) {
    if (root["load"]) r.fail("uncertainty.load", "expected the load in one place (this file also has load:)");
    range(r, n, u, "load", 0.0, kLoadMassMax, "kg", cfg.load_min, cfg.load_max);
  }
  if (n["load_position"]) {
    if (root["load"] && root["load"].IsMap() && root["load"]["position"])
      r.fail("uncertainty.load_position", "expected the load position in one place (this file also has load.position)");
    const YAML::Node p = n["load_position"];
    if (p.IsScalar() && p.Scalar() == "torso_com") {
      cfg.load_position.reset();
      cfg.load_position_max.reset();
    } else {
      double lo = 0, hi = 0;
      range(r, n, u, "load_position", 0.0, std::numeric_limits<double>::infinity(), "m (along the torso from the hip)",
            lo, hi);
      cfg.load_position = lo;
      if (hi > lo)
        cfg.load_position_max = hi;
      else
        cfg.load_position_max.reset();
    }
  }
  if (const auto l = n["links"]) {
    r.keys(l, "uncertainty.links", {"mass", "inertia", "com"});
    const std::string lp = "uncertainty.links";
    for (auto [key, out] : {std::pair{"mass", &cfg.link_errors.mass}, {"inertia", &cfg.link_errors.inertia},
                            {"com", &cfg.link_errors.com}}) {
      r.number(l, lp, key, *out);
      if (!(*out >= 0.0 && *out <= 0.5)) {
        std::ostringstream o;
        o << "expected a relative error in [0, 0.5] (e.g. 0.1 for +-10 %), got " << *out;
        r.fail(join(lp, key), o.str());
      }
    }
  }
  if (const auto c = n["contact"]) {
    // Each a number (fixed) or {min, max}; the ranges against the plant's timestep and limits: validate().
    const std::string cp = "uncertainty.contact";
    r.keys(c, cp, {"time_constant", "damping_ratio", "friction", "foot_radius"});
    const double inf = std::numeric_limits<double>::infinity();
    for (auto [key, out] : {std::pair{"time_constant", &cfg.contact.timeconst}, {"damping_ratio", &cfg.contact.dampratio},
                            {"friction", &cfg.contact.friction}, {"foot_radius", &cfg.contact.foot_radius}}) {
      if (!c[key]) continue;
      ContactRange v;
      range(r, c, cp, key, -inf, inf, "", v.min, v.max);
      *out = v;
    }
  }
  if (const auto t = n["terrain"]) {
    if (root["terrain"]) r.fail("uncertainty.terrain", "expected the terrain in one place (this file also has terrain:)");
    terrainKeys(r, t, "uncertainty.terrain", cfg.terrain);
    if (!(cfg.terrain.step_max >= cfg.terrain.step_min)) {
      std::ostringstream o;
      o << "expected a value >= step_min (" << cfg.terrain.step_min << "), got " << cfg.terrain.step_max;
      r.fail("uncertainty.terrain.step_max", o.str());
    }
  }
}

ExperimentConfig parseConfig(const std::string& yaml_text, const std::string& source) {
  ExperimentConfig cfg;
  cfg.source = source;
  YAML::Node root = withBase(parseYaml(yaml_text, source), source);
  if (root.IsNull()) {
    cfg.validate();
    return cfg;
  }
  const Reader r{source};
  r.keys(root, "", {"controller", "barriers", "terrain", "load", "uncertainty", "model", "rotor_inertia", "bounds",
                    "gaits", "height_gaits", "adaptive", "failure", "simulation", "plant", "sensing"});
  if (const auto n = root["controller"]) {
    r.keys(n, "controller", {"eps", "p", "p1", "p2", "gamma", "gamma_b", "reciprocal", "torque_limit",
                             "contact_normal_min", "contact_pull_mass", "contact_friction", "post_impact_correction",
                             "project_velocity", "viol_variables"});
    auto& c = cfg.controller;
    r.number(n, "controller", "eps", c.eps);
    r.number(n, "controller", "p", c.p);
    r.number(n, "controller", "p1", c.p1);
    r.number(n, "controller", "p2", c.p2);
    r.number(n, "controller", "gamma", c.gamma);
    r.number(n, "controller", "gamma_b", c.gamma_b);
    r.boolean(n, "controller", "reciprocal", c.reciprocal);
    r.number(n, "controller", "torque_limit", c.torque_limit);
    r.number(n, "controller", "contact_normal_min", c.contact_normal_min);
    r.number(n, "controller", "contact_pull_mass", c.contact_pull_mass);
    r.number(n, "controller", "contact_friction", c.contact_friction);
    r.boolean(n, "controller", "post_impact_correction", c.post_impact_correction);
    r.boolean(n, "controller", "project_velocity", c.project_velocity);
    r.boolean(n, "controller", "viol_variables", c.viol_variables);
  }
  if (const auto n = root["barriers"]) {
    r.keys(n, "barriers", {"R1", "clearance", "angle2_deg", "inset", "exit_line"});
    double deg = cfg.barriers.angle2 * 180.0 / M_PI;
    r.number(n, "barriers", "angle2_deg", deg);
    cfg.barriers.angle2 = deg * M_PI / 180.0;
    r.number(n, "barriers", "R1", cfg.barriers.R1);
    r.number(n, "barriers", "clearance", cfg.barriers.clearance);
    r.number(n, "barriers", "inset", cfg.barriers.inset);
    r.boolean(n, "barriers", "exit_line", cfg.barriers.exit_line);
  }
  if (const auto n = root["terrain"]) terrainKeys(r, n, "terrain", cfg.terrain);
  if (const auto n = root["load"]) {
    r.keys(n, "load", {"min", "max", "position"});
    r.number(n, "load", "min", cfg.load_min);
    r.number(n, "load", "max", cfg.load_max);
    if (n["position"] && !n["position"].IsNull()) {
      double p = 0;
      r.number(n, "load", "position", p);
      cfg.load_position = p;
    }
  }
  if (root["uncertainty"]) uncertaintyKeys(r, root, cfg);
  r.text(root, "", "model", cfg.model);
  r.boolean(root, "", "rotor_inertia", cfg.rotor_inertia);
  r.text(root, "", "bounds", cfg.bounds);
  if (const auto n = root["gaits"]) {
    if (n.IsScalar()) {
      cfg.gaits.files = {r.pathText(n, "gaits")};
    } else if (n.IsSequence()) {
      cfg.gaits.files.clear();
      for (const auto& g : n) {
        if (!g.IsScalar()) r.fail("gaits", "expected a list of gait file paths");
        cfg.gaits.files.push_back(r.pathText(g, "gaits"));
      }
    } else {
      r.fail("gaits", "expected a gait file path or a list of them");
    }
  }
  if (const auto n = root["height_gaits"]) {
    if (!n.IsMap()) r.fail("height_gaits", "expected {folder: DIR, min: M, max: M}");
    r.keys(n, "height_gaits", {"folder", "min", "max", "transition", "grid", "masses"});
    r.boolean(n, "height_gaits", "transition", cfg.height_gaits.transition);
    r.text(n, "height_gaits", "grid", cfg.height_gaits.grid);
    if (const auto m = n["masses"]) {
      if (!m.IsSequence()) r.fail("height_gaits.masses", "expected a list of numbers");
      cfg.height_gaits.masses.clear();
      for (const auto& x : m) {
        const std::optional<double> d = yaml::number(x);
        if (!d) r.fail("height_gaits.masses", "expected a list of numbers");
        cfg.height_gaits.masses.push_back(*d);
      }
    }
    r.text(n, "height_gaits", "folder", cfg.height_gaits.folder);
    r.number(n, "height_gaits", "min", cfg.height_gaits.min);
    r.number(n, "height_gaits", "max", cfg.height_gaits.max);
  }
  if (const auto n = root["adaptive"]) {
    r.keys(n, "adaptive", {"grid", "masses", "positions", "estimate_after", "mid_step_switch", "estimated_model",
                           "oracle", "design_load"});
    auto& a = cfg.adaptive;
    r.text(n, "adaptive", "grid", a.grid);
    for (const char* key : {"masses", "positions"}) {
      if (!n[key]) continue;
      if (!n[key].IsSequence()) r.fail(join("adaptive", key), "expected a list of numbers");
      std::vector<double>& v = std::string(key) == "masses" ? a.masses : a.positions;
      v.clear();
      for (const auto& x : n[key]) {
        const std::optional<double> d = yaml::number(x);
        if (!d) r.fail(join("adaptive", key), "expected a list of numbers");
        v.push_back(*d);
      }
    }
    r.number(n, "adaptive", "estimate_after", a.estimate_after);
    r.boolean(n, "adaptive", "mid_step_switch", a.mid_step_switch);
    r.boolean(n, "adaptive", "estimated_model", a.estimated_model);
    r.boolean(n, "adaptive", "oracle", a.oracle);
    if (const auto d = n["design_load"]) {
      double m = 0.0, pos = 0.0;
      if (!d.IsMap()) r.fail("adaptive.design_load", "expected {mass: KG, position: M}");
      r.keys(d, "adaptive.design_load", {"mass", "position"});
      r.number(d, "adaptive.design_load", "mass", m);
      r.number(d, "adaptive.design_load", "position", pos);
      check(m >= 0 && m <= kLoadMassMax, source, "adaptive.design_load.mass", "a value in [0, 100] kg", m);
      check(pos >= 0, source, "adaptive.design_load.position", "a value >= 0 m", pos);
      a.design_load = std::make_pair(m, pos);
    }
  }
  if (const auto n = root["failure"]) {
    r.keys(n, "failure", {"normal_min", "friction", "hip_height_min", "torso_angle_max", "time_limit", "slip_max"});
    r.number(n, "failure", "normal_min", cfg.failure.normal_min);
    r.number(n, "failure", "friction", cfg.failure.friction);
    r.number(n, "failure", "hip_height_min", cfg.failure.hip_height_min);
    r.number(n, "failure", "torso_angle_max", cfg.failure.torso_angle_max);
    r.number(n, "failure", "time_limit", cfg.failure.time_limit);
    r.number(n, "failure", "slip_max", cfg.failure.slip_max);
  }
  if (const auto n = root["simulation"]) {
    r.keys(n, "simulation", {"control_period"});
    r.number(n, "simulation", "control_period", cfg.control_period);
  }
  if (const auto n = root["plant"]) cfg.plant = parsePlantConfig(n, source);
  if (const auto n = root["sensing"]) cfg.sensing = parseSensing(n, source, cfg.control_period);
  cfg.validate();
  return cfg;
}

}  // namespace

namespace {
// The contact set's ranges with their config keys, in the draw's order.
std::array<std::pair<const char*, const std::optional<ContactRange>*>, 4> contactRanges(const ContactSet& c) {
  return {{{"time_constant", &c.timeconst}, {"damping_ratio", &c.dampratio}, {"friction", &c.friction},
           {"foot_radius", &c.foot_radius}}};
}
}  // namespace

ExperimentConfig parseExperimentConfig(const std::string& yaml_text, const std::string& source) {
  return yaml::guarded(source, [&] { return parseConfig(yaml_text, source); });
}

ExperimentConfig loadExperimentConfig(const std::string& path) {
  return parseExperimentConfig(yaml::readFile(path, "the experiment config file"), path);
}

std::string toYaml(const ExperimentConfig& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "eps" << YAML::Value << c.controller.eps << YAML::Key << "p" << YAML::Value << c.controller.p
    << YAML::Key << "p1" << YAML::Value << c.controller.p1 << YAML::Key << "p2" << YAML::Value << c.controller.p2
    << YAML::Key << "gamma" << YAML::Value << c.controller.gamma << YAML::Key << "gamma_b" << YAML::Value
    << c.controller.gamma_b << YAML::Key << "reciprocal" << YAML::Value << c.controller.reciprocal << YAML::Key
    << "torque_limit" << YAML::Value << c.controller.torque_limit << YAML::Key << "contact_normal_min"
    << YAML::Value << c.controller.contact_normal_min << YAML::Key << "contact_friction" << YAML::Value
    << c.controller.contact_friction << YAML::Key << "post_impact_correction" << YAML::Value
    << c.controller.post_impact_correction << YAML::Key << "project_velocity" << YAML::Value
    << c.controller.project_velocity << YAML::Key << "viol_variables" << YAML::Value << c.controller.viol_variables;
  if (c.controller.contact_pull_mass != 0.0)  // written only when set: configs without it read back as they were
    e << YAML::Key << "contact_pull_mass" << YAML::Value << c.controller.contact_pull_mass;
  e << YAML::EndMap;
  e << YAML::Key << "barriers" << YAML::Value << YAML::BeginMap << YAML::Key << "R1" << YAML::Value << c.barriers.R1
    << YAML::Key << "clearance" << YAML::Value << c.barriers.clearance << YAML::Key << "angle2_deg" << YAML::Value
    << c.barriers.angle2 * 180.0 / M_PI << YAML::Key << "inset" << YAML::Value
    << c.barriers.inset << YAML::Key << "exit_line" << YAML::Value << c.barriers.exit_line << YAML::EndMap;
  e << YAML::Key << "terrain" << YAML::Value << YAML::BeginMap << YAML::Key << "stones" << YAML::Value
    << c.terrain.stones << YAML::Key << "step_min" << YAML::Value << c.terrain.step_min << YAML::Key << "step_max"
    << YAML::Value << c.terrain.step_max << YAML::Key << "width" << YAML::Value << c.terrain.width;
  // The keys of stones at different heights only when they are not the flat defaults (flat records unchanged).
  const TerrainSettings& t = c.terrain;
  if (t.kind != TerrainKind::Stones)
    e << YAML::Key << "kind" << YAML::Value << toString(t.kind) << YAML::Key << "rise" << YAML::Value << t.stair_rise
      << YAML::Key << "up" << YAML::Value << t.stair_up;
  if (t.height_min != 0.0 || t.height_max != 0.0)
    e << YAML::Key << "height" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "min" << YAML::Value
      << t.height_min << YAML::Key << "max" << YAML::Value << t.height_max << YAML::EndMap;
  if (t.drift_max != 0.0) e << YAML::Key << "drift_max" << YAML::Value << t.drift_max;
  if (t.hasHeights()) e << YAML::Key << "floor" << YAML::Value << t.floor;
  e << YAML::EndMap;
  e << YAML::Key << "load" << YAML::Value << YAML::BeginMap << YAML::Key << "min" << YAML::Value << c.load_min
    << YAML::Key << "max" << YAML::Value << c.load_max;
  if (c.load_position && !c.load_position_max) e << YAML::Key << "position" << YAML::Value << *c.load_position;
  e << YAML::EndMap;
  if (c.load_position_max || c.link_errors.any() || c.contact.any()) {
    e << YAML::Key << "uncertainty" << YAML::Value << YAML::BeginMap;
    if (c.load_position_max)
      e << YAML::Key << "load_position" << YAML::Value << YAML::BeginMap << YAML::Key << "min" << YAML::Value
        << c.load_position.value_or(0.0) << YAML::Key << "max" << YAML::Value << *c.load_position_max << YAML::EndMap;
    if (c.link_errors.any())
      e << YAML::Key << "links" << YAML::Value << YAML::BeginMap << YAML::Key << "mass" << YAML::Value
        << c.link_errors.mass << YAML::Key << "inertia" << YAML::Value << c.link_errors.inertia << YAML::Key << "com"
        << YAML::Value << c.link_errors.com << YAML::EndMap;
    if (c.contact.any()) {
      e << YAML::Key << "contact" << YAML::Value << YAML::BeginMap;
      for (auto [key, v] : contactRanges(c.contact))
        if (*v)
          e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "min" << YAML::Value
            << (*v)->min << YAML::Key << "max" << YAML::Value << (*v)->max << YAML::EndMap;
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "model" << YAML::Value << c.model << YAML::Key << "rotor_inertia" << YAML::Value << c.rotor_inertia << YAML::Key << "bounds" << YAML::Value << c.bounds;
  e << YAML::Key << "gaits" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : c.gaits.files) e << g;
  e << YAML::EndSeq;
  if (!c.height_gaits.folder.empty()) {
    e << YAML::Key << "height_gaits" << YAML::Value << YAML::BeginMap << YAML::Key << "folder" << YAML::Value
      << c.height_gaits.folder << YAML::Key << "min" << YAML::Value << c.height_gaits.min << YAML::Key << "max"
      << YAML::Value << c.height_gaits.max << YAML::Key << "transition" << YAML::Value << c.height_gaits.transition;
    if (!c.height_gaits.grid.empty())
      e << YAML::Key << "grid" << YAML::Value << c.height_gaits.grid << YAML::Key << "masses" << YAML::Value
        << YAML::Flow << c.height_gaits.masses;
    e << YAML::EndMap;
  }
  e << YAML::Key << "adaptive" << YAML::Value << YAML::BeginMap << YAML::Key << "grid" << YAML::Value
    << c.adaptive.grid << YAML::Key << "masses" << YAML::Value << YAML::Flow << c.adaptive.masses << YAML::Key
    << "positions" << YAML::Value << YAML::Flow << c.adaptive.positions << YAML::Key << "estimate_after"
    << YAML::Value << c.adaptive.estimate_after << YAML::Key << "mid_step_switch" << YAML::Value
    << c.adaptive.mid_step_switch << YAML::Key << "estimated_model" << YAML::Value << c.adaptive.estimated_model
    << YAML::Key << "oracle" << YAML::Value << c.adaptive.oracle;
  if (c.adaptive.design_load)
    e << YAML::Key << "design_load" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mass"
      << YAML::Value << c.adaptive.design_load->first << YAML::Key << "position" << YAML::Value
      << c.adaptive.design_load->second << YAML::EndMap;
  e << YAML::EndMap;
  e << YAML::Key << "failure" << YAML::Value << YAML::BeginMap << YAML::Key << "normal_min" << YAML::Value
    << c.failure.normal_min << YAML::Key << "friction" << YAML::Value << c.failure.friction << YAML::Key
    << "hip_height_min" << YAML::Value << c.failure.hip_height_min << YAML::Key << "torso_angle_max" << YAML::Value
    << c.failure.torso_angle_max << YAML::Key << "time_limit" << YAML::Value << c.failure.time_limit
    << YAML::Key << "slip_max" << YAML::Value << c.failure.slip_max << YAML::EndMap;
  e << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap << YAML::Key << "control_period" << YAML::Value
    << c.control_period << YAML::EndMap;
  e << YAML::Key << "plant" << YAML::Value;
  emitYaml(e, c.plant);
  // Only when on, so that the records of configs without it stay as they were.
  if (c.sensing.enabled()) {
    e << YAML::Key << "sensing" << YAML::Value;
    emitYaml(e, c.sensing);
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::string toJson(const ExperimentConfig& c) {
  nlohmann::json j;
  j["source"] = c.source;
  j["controller"] = {{"eps", c.controller.eps},
                     {"p", c.controller.p},
                     {"p1", c.controller.p1},
                     {"p2", c.controller.p2},
                     {"gamma", c.controller.gamma},
                     {"gamma_b", c.controller.gamma_b},
                     {"reciprocal", c.controller.reciprocal},
                     {"torque_limit", c.controller.torque_limit},
                     {"contact_normal_min", c.controller.contact_normal_min},
                     {"contact_friction", c.controller.contact_friction},
                     {"post_impact_correction", c.controller.post_impact_correction},
                     {"project_velocity", c.controller.project_velocity},
                     {"viol_variables", c.controller.viol_variables}};
  if (c.controller.contact_pull_mass != 0.0) j["controller"]["contact_pull_mass"] = c.controller.contact_pull_mass;
  j["barriers"] = {{"R1", c.barriers.R1},
                   {"clearance", c.barriers.clearance},
                   {"angle2_deg", c.barriers.angle2 * 180.0 / M_PI},
                   {"inset", c.barriers.inset},
                   {"exit_line", c.barriers.exit_line}};
  j["terrain"] = {{"stones", c.terrain.stones},
                  {"step_min", c.terrain.step_min},
                  {"step_max", c.terrain.step_max},
                  {"width", c.terrain.width}};
  if (c.terrain.kind != TerrainKind::Stones) {
    j["terrain"]["kind"] = toString(c.terrain.kind);
    j["terrain"]["rise"] = c.terrain.stair_rise;
    j["terrain"]["up"] = c.terrain.stair_up;
  }
  if (c.terrain.height_min != 0.0 || c.terrain.height_max != 0.0)
    j["terrain"]["height"] = {{"min", c.terrain.height_min}, {"max", c.terrain.height_max}};
  if (c.terrain.drift_max != 0.0) j["terrain"]["drift_max"] = c.terrain.drift_max;
  if (c.terrain.hasHeights()) j["terrain"]["floor"] = c.terrain.floor;
  j["load"] = {{"min", c.load_min}, {"max", c.load_max}};
  j["rotor_inertia"] = c.rotor_inertia;
  j["load"]["position"] = c.load_position ? nlohmann::json(*c.load_position) : nlohmann::json("torso_com");
  // The declared set beyond the paper's (absent for the paper's set, so that its records stay as they were).
  if (c.load_position_max) j["load"]["position_max"] = *c.load_position_max;
  if (c.link_errors.any())
    j["uncertainty"]["links"] = {
        {"mass", c.link_errors.mass}, {"inertia", c.link_errors.inertia}, {"com", c.link_errors.com}};
  if (c.contact.any())
    for (auto [key, v] : contactRanges(c.contact))
      if (*v) j["uncertainty"]["contact"][key] = {{"min", (*v)->min}, {"max", (*v)->max}};
  j["model"] = c.model;
  j["bounds"] = c.bounds;
  j["gaits"] = c.gaits.files;
  // Only when set, so that the records of configs without it stay as they were.
  if (!c.height_gaits.folder.empty())
    j["height_gaits"] = {{"folder", c.height_gaits.folder},
                         {"min", c.height_gaits.min},
                         {"max", c.height_gaits.max},
                         {"transition", c.height_gaits.transition}};
  if (!c.height_gaits.grid.empty()) {
    j["height_gaits"]["grid"] = c.height_gaits.grid;
    j["height_gaits"]["masses"] = c.height_gaits.masses;
  }
  j["adaptive"] = {{"grid", c.adaptive.grid},
                   {"masses", c.adaptive.masses},
                   {"positions", c.adaptive.positions},
                   {"estimate_after", c.adaptive.estimate_after},
                   {"mid_step_switch", c.adaptive.mid_step_switch},
                   {"estimated_model", c.adaptive.estimated_model},
                   {"oracle", c.adaptive.oracle}};
  if (c.adaptive.design_load)
    j["adaptive"]["design_load"] = {{"mass", c.adaptive.design_load->first},
                                    {"position", c.adaptive.design_load->second}};
  j["failure"] = {{"normal_min", c.failure.normal_min},
                  {"friction", c.failure.friction},
                  {"hip_height_min", c.failure.hip_height_min},
                  {"torso_angle_max", c.failure.torso_angle_max},
                  {"time_limit", c.failure.time_limit},
                  {"slip_max", c.failure.slip_max}};
  j["simulation"] = {{"control_period", c.control_period}};
  j["plant"] = nlohmann::json::parse(toJson(c.plant));
  if (c.sensing.enabled()) j["sensing"] = nlohmann::json::parse(toJson(c.sensing));
  // A file name that is no valid UTF-8 (a config is bytes) is written with U+FFFD in its place instead of ending the
  // command with nlohmann's type_error 316 (exit 3; found by fuzz_config: corpus/config/crash-non-utf8-bounds).
  // Valid UTF-8, all the shipped files, is written as before.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void ExperimentConfig::validateFor(const Description& model) const {
  const double L = model.torso.length;
  std::ostringstream range;
  range << "a value in [0, " << L << "] m (along the torso of " << this->model << " from the hip)";
  const std::string& s = source;
  if (load_position) check(*load_position <= L, s, "load.position", range.str(), *load_position);
  if (load_position_max) check(*load_position_max <= L, s, "uncertainty.load_position.max", range.str(), *load_position_max);
  for (double p : adaptive.positions) check(p <= L, s, "adaptive.positions", range.str(), p);
  if (adaptive.design_load) check(adaptive.design_load->second <= L, s, "adaptive.design_load.position", range.str(),
                                  adaptive.design_load->second);
}

std::pair<double, double> designLoad(const ExperimentConfig& c, double torso_com) {
  if (c.adaptive.design_load) return *c.adaptive.design_load;
  return {c.load_min, c.load_position.value_or(torso_com)};
}

}  // namespace rcbf::walking

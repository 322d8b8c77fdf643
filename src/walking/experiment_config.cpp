// Reading, validating and writing the experiment configuration.
#include "rcbf/walking/experiment_config.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace {

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(source + ": " + key + ": " + what);
  }
  void keys(const YAML::Node& node, const std::string& path, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(path.empty() ? "<root>" : path, "expected a mapping");
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(path.empty() ? k : path + "." + k, "unknown key (expected one of: " + list + ")");
      }
    }
  }
  void number(const YAML::Node& node, const std::string& path, const char* key, double& out) const {
    const YAML::Node v = node[key];
    if (!v) return;
    try {
      out = v.as<double>();
    } catch (const YAML::Exception&) {
      fail(join(path, key), "expected a number, got '" + v.Scalar() + "'");
    }
    if (!std::isfinite(out)) fail(join(path, key), "expected a finite number");
  }
  void integer(const YAML::Node& node, const std::string& path, const char* key, int& out) const {
    const YAML::Node v = node[key];
    if (!v) return;
    try {
      out = v.as<int>();
    } catch (const YAML::Exception&) {
      fail(join(path, key), "expected an integer, got '" + v.Scalar() + "'");
    }
  }
  void boolean(const YAML::Node& node, const std::string& path, const char* key, bool& out) const {
    const YAML::Node v = node[key];
    if (!v) return;
    try {
      out = v.as<bool>();
    } catch (const YAML::Exception&) {
      fail(join(path, key), "expected true or false, got '" + v.Scalar() + "'");
    }
  }
  void text(const YAML::Node& node, const std::string& path, const char* key, std::string& out) const {
    const YAML::Node v = node[key];
    if (!v) return;
    if (!v.IsScalar()) fail(join(path, key), "expected a string");
    out = v.as<std::string>();
  }
};

void check(bool ok, const std::string& source, const std::string& key, const std::string& expected, double got) {
  if (!ok) {
    std::ostringstream s;
    s << source << ": " << key << ": expected " << expected << ", got " << got;
    throw std::invalid_argument(s.str());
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
    throw std::invalid_argument(s + ": " + e.what());
  }
  check(load_min >= 0, s, "load.min", ">= 0 kg", load_min);
  check(load_max >= load_min && load_max <= 100, s, "load.max", "a value in [load.min, 100] kg", load_max);
  if (load_position) check(*load_position >= 0 && *load_position <= 0.63, s, "load.position",
                           "a value in [0, 0.63] m (along the torso from the hip)", *load_position);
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
  check(control_period > 0 && control_period <= 0.01, s, "simulation.control_period", "a value in (0, 0.01] s",
        control_period);
  if (gaits.files.empty()) throw std::invalid_argument(s + ": gaits: expected at least one gait file");
  if (model.empty()) throw std::invalid_argument(s + ": model: expected a model file path");
  if (bounds.empty()) throw std::invalid_argument(s + ": bounds: expected a bounds file path");
  // plant: (mujoco_settings.cpp); the MuJoCo timestep must divide the control period.
  walking::validate(plant.mujoco, s);
  if (plant.kind == PlantKind::kMujoco) {
    const double n = std::round(control_period / plant.mujoco.timestep);
    check(n >= 1 && std::abs(n * plant.mujoco.timestep - control_period) <= 1e-9 * control_period, s,
          "plant.timestep", "a divisor of simulation.control_period", plant.mujoco.timestep);
  }
}

ExperimentConfig parseExperimentConfig(const std::string& yaml_text, const std::string& source) {
  ExperimentConfig cfg;
  cfg.source = source;
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " +
                                e.msg);
  }
  if (root.IsNull()) {
    cfg.validate();
    return cfg;
  }
  const Reader r{source};
  r.keys(root, "", {"controller", "barriers", "terrain", "load", "model", "rotor_inertia", "bounds", "gaits", "failure", "simulation", "plant"});
  if (const auto n = root["controller"]) {
    r.keys(n, "controller", {"eps", "p", "p1", "p2", "gamma", "gamma_b", "reciprocal", "torque_limit",
                             "contact_normal_min", "contact_friction", "post_impact_correction"});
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
    r.number(n, "controller", "contact_friction", c.contact_friction);
    r.boolean(n, "controller", "post_impact_correction", c.post_impact_correction);
  }
  if (const auto n = root["barriers"]) {
    r.keys(n, "barriers", {"R1", "clearance", "angle2_deg", "inset"});
    double deg = cfg.barriers.angle2 * 180.0 / M_PI;
    r.number(n, "barriers", "angle2_deg", deg);
    cfg.barriers.angle2 = deg * M_PI / 180.0;
    r.number(n, "barriers", "R1", cfg.barriers.R1);
    r.number(n, "barriers", "clearance", cfg.barriers.clearance);
    r.number(n, "barriers", "inset", cfg.barriers.inset);
  }
  if (const auto n = root["terrain"]) {
    r.keys(n, "terrain", {"stones", "step_min", "step_max", "width"});
    r.integer(n, "terrain", "stones", cfg.terrain.stones);
    r.number(n, "terrain", "step_min", cfg.terrain.step_min);
    r.number(n, "terrain", "step_max", cfg.terrain.step_max);
    r.number(n, "terrain", "width", cfg.terrain.width);
  }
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
  r.text(root, "", "model", cfg.model);
  r.boolean(root, "", "rotor_inertia", cfg.rotor_inertia);
  r.text(root, "", "bounds", cfg.bounds);
  if (const auto n = root["gaits"]) {
    if (n.IsScalar()) {
      cfg.gaits.files = {n.as<std::string>()};
    } else if (n.IsSequence()) {
      cfg.gaits.files.clear();
      for (const auto& g : n) {
        if (!g.IsScalar()) r.fail("gaits", "expected a list of gait file paths");
        cfg.gaits.files.push_back(g.as<std::string>());
      }
    } else {
      r.fail("gaits", "expected a gait file path or a list of them");
    }
  }
  if (const auto n = root["failure"]) {
    r.keys(n, "failure", {"normal_min", "friction", "hip_height_min", "torso_angle_max", "time_limit"});
    r.number(n, "failure", "normal_min", cfg.failure.normal_min);
    r.number(n, "failure", "friction", cfg.failure.friction);
    r.number(n, "failure", "hip_height_min", cfg.failure.hip_height_min);
    r.number(n, "failure", "torso_angle_max", cfg.failure.torso_angle_max);
    r.number(n, "failure", "time_limit", cfg.failure.time_limit);
  }
  if (const auto n = root["simulation"]) {
    r.keys(n, "simulation", {"control_period"});
    r.number(n, "simulation", "control_period", cfg.control_period);
  }
  if (const auto n = root["plant"]) cfg.plant = parsePlantConfig(n, source);
  cfg.validate();
  return cfg;
}

ExperimentConfig loadExperimentConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the experiment config file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseExperimentConfig(ss.str(), path);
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
    << c.controller.post_impact_correction << YAML::EndMap;
  e << YAML::Key << "barriers" << YAML::Value << YAML::BeginMap << YAML::Key << "R1" << YAML::Value << c.barriers.R1
    << YAML::Key << "clearance" << YAML::Value << c.barriers.clearance << YAML::Key << "angle2_deg" << YAML::Value
    << c.barriers.angle2 * 180.0 / M_PI << YAML::Key << "inset" << YAML::Value
    << c.barriers.inset << YAML::EndMap;
  e << YAML::Key << "terrain" << YAML::Value << YAML::BeginMap << YAML::Key << "stones" << YAML::Value
    << c.terrain.stones << YAML::Key << "step_min" << YAML::Value << c.terrain.step_min << YAML::Key << "step_max"
    << YAML::Value << c.terrain.step_max << YAML::Key << "width" << YAML::Value << c.terrain.width << YAML::EndMap;
  e << YAML::Key << "load" << YAML::Value << YAML::BeginMap << YAML::Key << "min" << YAML::Value << c.load_min
    << YAML::Key << "max" << YAML::Value << c.load_max;
  if (c.load_position) e << YAML::Key << "position" << YAML::Value << *c.load_position;
  e << YAML::EndMap;
  e << YAML::Key << "model" << YAML::Value << c.model << YAML::Key << "rotor_inertia" << YAML::Value << c.rotor_inertia << YAML::Key << "bounds" << YAML::Value << c.bounds;
  e << YAML::Key << "gaits" << YAML::Value << YAML::BeginSeq;
  for (const auto& g : c.gaits.files) e << g;
  e << YAML::EndSeq;
  e << YAML::Key << "failure" << YAML::Value << YAML::BeginMap << YAML::Key << "normal_min" << YAML::Value
    << c.failure.normal_min << YAML::Key << "friction" << YAML::Value << c.failure.friction << YAML::Key
    << "hip_height_min" << YAML::Value << c.failure.hip_height_min << YAML::Key << "torso_angle_max" << YAML::Value
    << c.failure.torso_angle_max << YAML::Key << "time_limit" << YAML::Value << c.failure.time_limit
    << YAML::EndMap;
  e << YAML::Key << "simulation" << YAML::Value << YAML::BeginMap << YAML::Key << "control_period" << YAML::Value
    << c.control_period << YAML::EndMap;
  e << YAML::Key << "plant" << YAML::Value;
  emitYaml(e, c.plant);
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
                     {"post_impact_correction", c.controller.post_impact_correction}};
  j["barriers"] = {{"R1", c.barriers.R1},
                   {"clearance", c.barriers.clearance},
                   {"angle2_deg", c.barriers.angle2 * 180.0 / M_PI},
                   {"inset", c.barriers.inset}};
  j["terrain"] = {{"stones", c.terrain.stones},
                  {"step_min", c.terrain.step_min},
                  {"step_max", c.terrain.step_max},
                  {"width", c.terrain.width}};
  j["load"] = {{"min", c.load_min}, {"max", c.load_max}};
  j["rotor_inertia"] = c.rotor_inertia;
  j["load"]["position"] = c.load_position ? nlohmann::json(*c.load_position) : nlohmann::json("torso_com");
  j["model"] = c.model;
  j["bounds"] = c.bounds;
  j["gaits"] = c.gaits.files;
  j["failure"] = {{"normal_min", c.failure.normal_min},
                  {"friction", c.failure.friction},
                  {"hip_height_min", c.failure.hip_height_min},
                  {"torso_angle_max", c.failure.torso_angle_max},
                  {"time_limit", c.failure.time_limit}};
  j["simulation"] = {{"control_period", c.control_period}};
  j["plant"] = nlohmann::json::parse(toJson(c.plant));
  return j.dump();
}

std::string resolvePath(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.is_absolute() || fs::exists(p)) return p.string();
  // This file is src/walking/experiment_config.cpp of the source tree.
  const fs::path root = fs::path(__FILE__).parent_path().parent_path().parent_path();
  return (root / p).string();
}

}  // namespace rcbf::walking

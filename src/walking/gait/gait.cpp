#include "rcbf/walking/gait/gait.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"
#include "rcbf/walking/gait/bezier.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace {

using yaml::fail;

YAML::Node child(const YAML::Node& node, const std::string& key, const std::string& path, const std::string& src) {
  if (!node.IsMap()) fail(src, path, "expected a map");
  const YAML::Node c = node[key];
  if (!c) fail(src, yaml::join(path, key), "missing key");
  return c;
}

double number(const YAML::Node& node, const std::string& key, const std::string& path, const std::string& src) {
  const YAML::Node c = child(node, key, path, src);
  const std::string full = path + "." + key;
  const std::optional<double> v = yaml::number(c);
  if (!v) fail(src, full, "expected a number, got '" + (c.IsScalar() ? c.Scalar() : std::string("a non-scalar")) + "'");
  if (!std::isfinite(*v)) fail(src, full, "expected a finite number");
  return *v;
}

}  // namespace

void validateGait(const Gait& gait, const std::string& source) {
  const int M = gait.degree();
  if (M < kMinGaitDegree || M > kMaxBezierDegree)
    fail(source, "bezier.degree", "expected " + std::to_string(kMinGaitDegree) + ".." +
                                      std::to_string(kMaxBezierDegree) + ", got " + std::to_string(M));
  if (!gait.alpha.allFinite()) fail(source, "bezier.coefficients", "expected finite numbers");
  if (!(gait.phase.femur_length > 0.0) || !(gait.phase.tibia_length > 0.0))
    fail(source, "model.femur_length/tibia_length", "expected lengths > 0");
  if (!(gait.phase.theta_minus > gait.phase.theta_plus))
    fail(source, "phase", "expected theta_minus > theta_plus (a strictly increasing phase), got theta_plus = " +
                              std::to_string(gait.phase.theta_plus) +
                              ", theta_minus = " + std::to_string(gait.phase.theta_minus));
}

namespace {

GaitFile parseGaitFile(const std::string& text, const std::string& src) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    fail(src, "(syntax)", std::string("YAML error: ") + e.what());
  }
  if (!root.IsMap()) fail(src, "(root)", "expected a map of sections");
  GaitFile f;
  const YAML::Node format = child(root, "format", "", src);
  if (!format.IsScalar() || format.Scalar() != kGaitFormat)
    fail(src, "format", std::string("expected '") + kGaitFormat + "', got '" +
                            (format.IsScalar() ? format.Scalar() : "a non-scalar") + "'");

  const YAML::Node model = child(root, "model", "", src);
  f.model_file = yaml::path(child(model, "file", "model", src), src, "model.file");
  f.load_mass = number(model, "load_mass", "model", src);
  if (model["load_position"]) f.load_position = number(model, "load_position", "model", src);
  try {
    f.rotor_inertia = child(model, "rotor_inertia", "model", src).as<bool>();
  } catch (const YAML::Exception&) {
    fail(src, "model.rotor_inertia", "expected true or false");
  }
  f.gait.phase.femur_length = number(model, "femur_length", "model", src);
  f.gait.phase.tibia_length = number(model, "tibia_length", "model", src);

  const YAML::Node phase = child(root, "phase", "", src);
  f.gait.phase.theta_plus = number(phase, "theta_plus", "phase", src);
  f.gait.phase.theta_minus = number(phase, "theta_minus", "phase", src);

  const YAML::Node bez = child(root, "bezier", "", src);
  const double degree = number(bez, "degree", "bezier", src);
  if (degree != std::floor(degree) || degree < kMinGaitDegree || degree > kMaxBezierDegree)
    fail(src, "bezier.degree", "expected an integer in " + std::to_string(kMinGaitDegree) + ".." +
                                   std::to_string(kMaxBezierDegree) + ", got " + std::to_string(degree));
  const int M = static_cast<int>(degree);
  const YAML::Node coeffs = child(bez, "coefficients", "bezier", src);
  f.gait.alpha.resize(kNu, M + 1);
  for (int i = 0; i < kNu; ++i) {
    const std::string key = std::string("bezier.coefficients.") + kOutputNames[i];
    const YAML::Node row = child(coeffs, kOutputNames[i], "bezier.coefficients", src);
    if (!row.IsSequence() || static_cast<int>(row.size()) != M + 1)
      fail(src, key, "expected a list of degree + 1 = " + std::to_string(M + 1) + " numbers, got " +
                         (row.IsSequence() ? std::to_string(row.size()) + " entries" : "a non-list"));
    for (int k = 0; k <= M; ++k) {
      const std::optional<double> a = yaml::number(row[k]);
      if (!a) fail(src, key + "[" + std::to_string(k) + "]", "expected a number");
      f.gait.alpha(i, k) = *a;
    }
  }
  validateGait(f.gait, src);

  const YAML::Node props = child(root, "properties", "", src);
  GaitProperties& p = f.properties;
  p.dtheta_plus = number(props, "dtheta_plus", "properties", src);
  if (!(p.dtheta_plus > 0.0))
    fail(src, "properties.dtheta_plus", "expected > 0 (the phase must increase), got " +
                                            std::to_string(p.dtheta_plus));
  p.step_length = number(props, "step_length", "properties", src);
  if (props["step_height"]) p.step_height = number(props, "step_height", "properties", src);
  p.step_duration = number(props, "step_duration", "properties", src);
  p.speed = number(props, "speed", "properties", src);
  p.max_abs_torque = number(props, "max_abs_torque", "properties", src);
  p.min_normal_force = number(props, "min_normal_force_mg", "properties", src);
  p.max_friction_ratio = number(props, "max_friction_ratio", "properties", src);
  p.min_clearance_mid = number(props, "swing_clearance_mid", "properties", src);
  p.cost_of_transport = number(props, "cost_of_transport", "properties", src);
  p.torque_cost = number(props, "torque_cost", "properties", src);
  p.zero_dynamics_eigenvalue = number(props, "zero_dynamics_eigenvalue", "properties", src);
  p.impact_friction_ratio = number(props, "impact_friction_ratio", "properties", src);
  p.liftoff_velocity = number(props, "liftoff_velocity", "properties", src);

  if (const YAML::Node prov = root["provenance"]) {
    if (!prov.IsMap()) fail(src, "provenance", "expected a map of strings");
    for (const auto& kv : prov) f.provenance.emplace_back(kv.first.as<std::string>(), kv.second.as<std::string>());
  }
  return f;
}

}  // namespace

GaitFile parseGait(const std::string& text, const std::string& src) {
  return yaml::guarded(src, [&] { return parseGaitFile(text, src); });
}

GaitFile loadGait(const std::string& path) {
  return parseGait(yaml::readFile(path, "gait file"), path);
}

std::string gaitToYaml(const GaitFile& f) {
  validateGait(f.gait, "gait");
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << kGaitFormat;
  e << YAML::Key << "model" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "file" << YAML::Value << f.model_file;
  e << YAML::Key << "load_mass" << YAML::Value << f.load_mass;
  if (f.load_position) e << YAML::Key << "load_position" << YAML::Value << *f.load_position;
  e << YAML::Key << "rotor_inertia" << YAML::Value << f.rotor_inertia;
  e << YAML::Key << "femur_length" << YAML::Value << f.gait.phase.femur_length;
  e << YAML::Key << "tibia_length" << YAML::Value << f.gait.phase.tibia_length;
  e << YAML::EndMap;
  e << YAML::Key << "phase" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "theta_plus" << YAML::Value << f.gait.phase.theta_plus;
  e << YAML::Key << "theta_minus" << YAML::Value << f.gait.phase.theta_minus;
  e << YAML::EndMap;
  e << YAML::Key << "bezier" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "degree" << YAML::Value << f.gait.degree();
  e << YAML::Key << "coefficients" << YAML::Value << YAML::BeginMap;
  for (int i = 0; i < kNu; ++i) {
    e << YAML::Key << kOutputNames[i] << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int k = 0; k <= f.gait.degree(); ++k) e << f.gait.alpha(i, k);
    e << YAML::EndSeq;
  }
  e << YAML::EndMap << YAML::EndMap;
  const GaitProperties& p = f.properties;
  e << YAML::Key << "properties" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "dtheta_plus" << YAML::Value << p.dtheta_plus;
  e << YAML::Key << "step_length" << YAML::Value << p.step_length;
  if (p.step_height != 0.0) e << YAML::Key << "step_height" << YAML::Value << p.step_height;  // absent = flat
  e << YAML::Key << "step_duration" << YAML::Value << p.step_duration;
  e << YAML::Key << "speed" << YAML::Value << p.speed;
  e << YAML::Key << "max_abs_torque" << YAML::Value << p.max_abs_torque;
  e << YAML::Key << "min_normal_force_mg" << YAML::Value << p.min_normal_force;
  e << YAML::Key << "max_friction_ratio" << YAML::Value << p.max_friction_ratio;
  e << YAML::Key << "swing_clearance_mid" << YAML::Value << p.min_clearance_mid;
  e << YAML::Key << "cost_of_transport" << YAML::Value << p.cost_of_transport;
  e << YAML::Key << "torque_cost" << YAML::Value << p.torque_cost;
  e << YAML::Key << "zero_dynamics_eigenvalue" << YAML::Value << p.zero_dynamics_eigenvalue;
  e << YAML::Key << "impact_friction_ratio" << YAML::Value << p.impact_friction_ratio;
  e << YAML::Key << "liftoff_velocity" << YAML::Value << p.liftoff_velocity;
  e << YAML::EndMap;
  e << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : f.provenance) e << YAML::Key << k << YAML::Value << v;
  e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void saveGait(const GaitFile& f, const std::string& path) {
  const std::string text = gaitToYaml(f);
  std::ofstream out(path);
  if (!out) throw rcbf::InputError(path + ": cannot write gait file");
  out << text;
}

std::string defaultGaitPath() { return dataPath("gaits/rabbit_0.45.yaml"); }

}  // namespace rcbf::walking

// Reading, validating and writing the `plant:` section.
#include "rcbf/walking/plant/plant_config.hpp"

#include "rcbf/core/yaml_read.hpp"
#include "rcbf/walking/plant/plant_kind.hpp"

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace {

using yaml::describe;

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& expected,
                       const std::string& got) {
  yaml::fail(source, "plant." + key, "expected " + expected + ", got " + got);
}

std::string str(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

void check(bool ok, const std::string& source, const std::string& key, const std::string& expected, double got) {
  if (!ok) fail(source, key, expected, str(got));
}

double number(const YAML::Node& v, const std::string& source, const std::string& key) {
  const std::optional<double> x = yaml::number(v);
  if (!x) fail(source, key, "a number", describe(v));
  const double out = *x;
  if (!std::isfinite(out)) fail(source, key, "a finite number", describe(v));
  return out;
}

template <class E, std::size_t N>
E choice(const YAML::Node& v, const std::string& source, const std::string& key, const E (&options)[N]) {
  std::string list;
  for (E o : options) list += (list.empty() ? "" : " or ") + std::string(toString(o));
  if (v.IsScalar())
    for (E o : options)
      if (v.Scalar() == toString(o)) return o;
  fail(source, key, list, describe(v));
}

}  // namespace

const char* toString(MujocoSolver s) {
  return s == MujocoSolver::kNewton ? "newton" : s == MujocoSolver::kCG ? "cg" : "pgs";
}
const char* toString(MujocoIntegrator i) {
  return i == MujocoIntegrator::kEuler ? "euler" : i == MujocoIntegrator::kRK4 ? "rk4" : "implicit";
}
const char* toString(MujocoCone c) { return c == MujocoCone::kElliptic ? "elliptic" : "pyramidal"; }

ContactParameters contactOf(const MujocoSettings& s) {
  return {s.timeconst, s.dampratio, s.friction, s.foot_radius};
}

void applyContact(MujocoSettings& s, const ContactParameters& c) {
  s.timeconst = c.timeconst;
  s.dampratio = c.dampratio;
  s.friction = c.friction;
  s.foot_radius = c.foot_radius;
}

void validate(const MujocoSettings& s, const std::string& src) {
  check(s.timestep > 0 && s.timestep <= 0.001, src, "timestep", "a value in (0, 0.001] s", s.timestep);
  check(s.solver_iterations >= 1 && s.solver_iterations <= 10000, src, "solver_iterations",
        "an integer in [1, 10000]", s.solver_iterations);
  check(s.solver_tolerance >= 0 && s.solver_tolerance <= 1e-3, src, "solver_tolerance", "a value in [0, 1e-3]",
        s.solver_tolerance);
  check(s.friction > 0 && s.friction <= 3, src, "friction", "a value in (0, 3]", s.friction);
  // MuJoCo clamps a time constant below 2 timesteps silently (its `refsafe` flag): refuse it instead.
  check(s.timeconst >= 2 * s.timestep && s.timeconst <= 1.0, src, "solref",
        "a time constant in [2 timestep, 1] s (timestep " + str(s.timestep) + " s)", s.timeconst);
  check(s.dampratio > 0 && s.dampratio <= 10, src, "solref", "a damping ratio in (0, 10]", s.dampratio);
  check(s.impratio >= 1 && s.impratio <= 100, src, "impratio", "a value in [1, 100]", s.impratio);
  const auto& i = s.solimp;
  check(i[0] > 0 && i[0] < 1, src, "solimp", "dmin in (0, 1)", i[0]);
  check(i[1] >= i[0] && i[1] < 1, src, "solimp", "dmax in [dmin, 1)", i[1]);
  check(i[2] > 0 && i[2] <= 0.1, src, "solimp", "width in (0, 0.1] m", i[2]);
  check(i[3] > 0 && i[3] < 1, src, "solimp", "midpoint in (0, 1)", i[3]);
  check(i[4] >= 1 && i[4] <= 10, src, "solimp", "power in [1, 10]", i[4]);
  check(s.foot_radius > 0 && s.foot_radius <= 0.05, src, "foot_radius", "a value in (0, 0.05] m", s.foot_radius);
  check(s.touchdown_force > 0 && s.touchdown_force <= 300, src, "touchdown_force", "a value in (0, 300] N",
        s.touchdown_force);
}

PlantConfig parsePlantConfig(const YAML::Node& node, const std::string& src) {
  PlantConfig c;
  if (!node || node.IsNull()) return c;
  if (!node.IsMap()) yaml::fail(src, "plant", "expected a mapping, got " + describe(node));
  static const std::set<std::string> allowed = [] {
    std::set<std::string> keys{"kind"};
    for (const PlantKindRow& r : plantKinds()) keys.insert(r.keys.begin(), r.keys.end());
    return keys;
  }();
  for (const auto& kv : node) {
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      yaml::fail(src, "plant." + k, "unknown key (expected one of: " + list + ")");
    }
  }
  MujocoSettings& s = c.mujoco;
  if (const auto v = node["kind"]) {
    const std::optional<PlantKind> k = v.IsScalar() ? parsePlantKind(v.Scalar()) : std::nullopt;
    if (!k) fail(src, "kind", plantKindNames(), describe(v));
    c.kind = *k;
  }
  if (const auto v = node["timestep"]) s.timestep = number(v, src, "timestep");
  if (const auto v = node["solver"])
    s.solver = choice(v, src, "solver", {MujocoSolver::kNewton, MujocoSolver::kCG, MujocoSolver::kPGS});
  if (const auto v = node["solver_iterations"]) {
    const double n = number(v, src, "solver_iterations");
    if (n != std::floor(n) || n < 1 || n > 10000)
      fail(src, "solver_iterations", "an integer in [1, 10000]", describe(v));
    s.solver_iterations = static_cast<int>(n);
  }
  if (const auto v = node["solver_tolerance"]) s.solver_tolerance = number(v, src, "solver_tolerance");
  if (const auto v = node["integrator"])
    s.integrator = choice(v, src, "integrator",
                          {MujocoIntegrator::kEuler, MujocoIntegrator::kRK4, MujocoIntegrator::kImplicit});
  if (const auto v = node["cone"]) s.cone = choice(v, src, "cone", {MujocoCone::kElliptic, MujocoCone::kPyramidal});
  if (const auto v = node["friction"]) s.friction = number(v, src, "friction");
  if (const auto v = node["solref"]) {
    if (!v.IsSequence() || v.size() != 2)
      fail(src, "solref", "a list [time constant s, damping ratio]", describe(v));
    s.timeconst = number(v[0], src, "solref");
    s.dampratio = number(v[1], src, "solref");
  }
  if (const auto v = node["solimp"]) {
    if (!v.IsSequence() || v.size() != 5)
      fail(src, "solimp", "a list [dmin, dmax, width m, midpoint, power]", describe(v));
    for (std::size_t i = 0; i < 5; ++i) s.solimp[i] = number(v[i], src, "solimp");
  }
  if (const auto v = node["impratio"]) s.impratio = number(v, src, "impratio");
  if (const auto v = node["foot_radius"]) s.foot_radius = number(v, src, "foot_radius");
  if (const auto v = node["touchdown_force"]) s.touchdown_force = number(v, src, "touchdown_force");
  validate(s, src);
  return c;
}

void emitYaml(YAML::Emitter& e, const PlantConfig& c) {
  const MujocoSettings& s = c.mujoco;
  e << YAML::BeginMap;
  e << YAML::Key << "kind" << YAML::Value << toString(c.kind);
  e << YAML::Key << "timestep" << YAML::Value << s.timestep;
  e << YAML::Key << "solver" << YAML::Value << toString(s.solver);
  e << YAML::Key << "solver_iterations" << YAML::Value << s.solver_iterations;
  e << YAML::Key << "solver_tolerance" << YAML::Value << s.solver_tolerance;
  e << YAML::Key << "integrator" << YAML::Value << toString(s.integrator);
  e << YAML::Key << "cone" << YAML::Value << toString(s.cone);
  e << YAML::Key << "friction" << YAML::Value << s.friction;
  e << YAML::Key << "solref" << YAML::Value << YAML::Flow << YAML::BeginSeq << s.timeconst << s.dampratio
    << YAML::EndSeq;
  e << YAML::Key << "solimp" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (double v : s.solimp) e << v;
  e << YAML::EndSeq;
  e << YAML::Key << "impratio" << YAML::Value << s.impratio;
  e << YAML::Key << "foot_radius" << YAML::Value << s.foot_radius;
  e << YAML::Key << "touchdown_force" << YAML::Value << s.touchdown_force;
  e << YAML::EndMap;
}

std::string toYaml(const PlantConfig& c) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  emitYaml(e, c);
  return std::string(e.c_str()) + "\n";
}

std::string toJson(const PlantConfig& c) {
  const MujocoSettings& s = c.mujoco;
  nlohmann::json j = {{"kind", toString(c.kind)},
                      {"timestep", s.timestep},
                      {"solver", toString(s.solver)},
                      {"solver_iterations", s.solver_iterations},
                      {"solver_tolerance", s.solver_tolerance},
                      {"integrator", toString(s.integrator)},
                      {"cone", toString(s.cone)},
                      {"friction", s.friction},
                      {"solref", {s.timeconst, s.dampratio}},
                      {"solimp", s.solimp},
                      {"impratio", s.impratio},
                      {"foot_radius", s.foot_radius},
                      {"touchdown_force", s.touchdown_force}};
  return j.dump();
}

}  // namespace rcbf::walking

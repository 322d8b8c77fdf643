// Reading a biped model file (YAML), with one-line errors naming the file, the key path and the expectation.
#include "rcbf/walking/robot/model_file.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"
#include "rcbf/walking/robot/urdf_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

namespace {

struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const { yaml::fail(source, path, what); }

  // The map at `path`, with exactly the keys `allowed`.
  void checkMap(const YAML::Node& node, const std::string& path, std::initializer_list<const char*> allowed) const {
    std::string list;
    for (const char* k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
    if (!node.IsMap()) fail(path.empty() ? "(top level)" : path, "expected a map with keys " + list);
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      bool known = false;
      for (const char* k : allowed) known = known || key == k;
      if (!known) fail(yaml::join(path, key), "unknown key (expected one of " + list + ")");
    }
  }

  YAML::Node child(const YAML::Node& node, const std::string& path, const char* key, const char* expect) const {
    const YAML::Node c = node[key];
    const std::string p = yaml::join(path, key);
    if (!c) fail(p, std::string("missing (expected ") + expect + ")");
    return c;
  }

  // A number at node[key] satisfying ok(x), described by `expect` ("a number > 0").
  double number(const YAML::Node& node, const std::string& path, const char* key, const char* expect,
                const std::function<bool(double)>& ok) const {
    const YAML::Node c = child(node, path, key, expect);
    const std::string p = yaml::join(path, key);
    const std::optional<double> v = c.IsScalar() ? yaml::number(c) : std::nullopt;
    if (!v) fail(p, std::string("expected ") + expect);
    const double x = *v;
    if (!std::isfinite(x) || !ok(x)) {
      std::ostringstream s;
      s << "expected " << expect << ", got " << c.as<std::string>();
      fail(p, s.str());
    }
    return x;
  }

  LinkParams link(const YAML::Node& links, const char* name) const {
    const std::string path = std::string("links.") + name;
    const YAML::Node n = child(links, "links", name, "a map with mass, length, inertia, com");
    checkMap(n, path, {"mass", "length", "inertia", "com"});
    LinkParams l;
    l.mass = number(n, path, "mass", "a number > 0 (kg)", [](double x) { return x > 0.0; });
    l.length = number(n, path, "length", "a number > 0 (m)", [](double x) { return x > 0.0; });
    l.inertia = number(n, path, "inertia", "a number >= 0 (kg m^2)", [](double x) { return x >= 0.0; });
    const double len = l.length;
    l.com = number(n, path, "com", "a number in [0, length] (m)", [len](double x) { return x >= 0.0 && x <= len; });
    return l;
  }
};

Description parseModelText(const std::string& yaml_text, const std::string& source) {
  const Reader r{source};
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw rcbf::InputError(source + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                           ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  r.checkMap(root, "", {"name", "gravity", "links", "actuators"});
  Description d;
  d.source = source;
  const YAML::Node name = r.child(root, "", "name", "a string");
  if (!name.IsScalar()) r.fail("name", "expected a string");
  d.name = name.as<std::string>();
  d.gravity = r.number(root, "", "gravity", "a number > 0 (m/s^2)", [](double x) { return x > 0.0; });
  const YAML::Node links = r.child(root, "", "links", "a map with torso, femur, tibia");
  r.checkMap(links, "links", {"torso", "femur", "tibia"});
  d.torso = r.link(links, "torso");
  d.femur = r.link(links, "femur");
  d.tibia = r.link(links, "tibia");
  const YAML::Node act = r.child(root, "", "actuators", "a map with gear_ratio, rotor_inertia");
  r.checkMap(act, "actuators", {"gear_ratio", "rotor_inertia"});
  d.actuators.gear_ratio = r.number(act, "actuators", "gear_ratio", "a number > 0", [](double x) { return x > 0.0; });
  d.actuators.rotor_inertia =
      r.number(act, "actuators", "rotor_inertia", "a number >= 0 (kg m^2)", [](double x) { return x >= 0.0; });
  return d;
}

}  // namespace

std::string defaultModelPath() { return dataPath("models/rabbit.yaml"); }

Description parseModel(const std::string& yaml_text, const std::string& source) {
  return yaml::guarded(source, [&] { return parseModelText(yaml_text, source); });
}

Description loadModel(const std::string& path) {
  if (isUrdfPath(path)) return readUrdf(path).description;
  return parseModel(yaml::readFile(path, "the model file"), path);
}

std::string writeModel(const Description& d) {
  auto num = [](double x) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
  };
  YAML::Emitter name;
  name << d.name;  // quoted when it needs to be
  std::ostringstream s;
  s << "# A biped model file (docs/model.md), written by rcbf from " << d.source << ".\n"
    << "name: " << name.c_str() << "\n"
    << "gravity: " << num(d.gravity) << "\n"
    << "links:\n";
  for (const auto& [key, l] : {std::pair{"torso", &d.torso}, {"femur", &d.femur}, {"tibia", &d.tibia}})
    s << "  " << key << ":\n    mass: " << num(l->mass) << "\n    length: " << num(l->length)
      << "\n    inertia: " << num(l->inertia) << "\n    com: " << num(l->com) << "\n";
  s << "actuators:\n  gear_ratio: " << num(d.actuators.gear_ratio) << "\n  rotor_inertia: "
    << num(d.actuators.rotor_inertia) << "\n";
  return s.str();
}

}  // namespace rcbf::walking

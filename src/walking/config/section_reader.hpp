#pragma once
// The config readers' section reader (experiment_config.cpp, sensing_config.cpp): typed optional keys of a YAML
// mapping, each refused with one rcbf::InputError line naming `source` and the key (rcbf/core/yaml_read.hpp).
#include "rcbf/core/yaml_read.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>
#include <string>

namespace rcbf::walking::config_detail {

using yaml::join;

struct Reader {
  const std::string& source;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const { yaml::fail(source, key, what); }
  void keys(const YAML::Node& node, const std::string& path, const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(path.empty() ? "<root>" : path, "expected a mapping");
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(join(path, k), "unknown key (expected one of: " + list + ")");
      }
    }
  }
  void number(const YAML::Node& node, const std::string& path, const char* key, double& out) const {
    const YAML::Node v = node[key];
    if (!v) return;
    const std::optional<double> x = yaml::number(v);
    if (!x) fail(join(path, key), "expected a number, got '" + v.Scalar() + "'");
    out = *x;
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
    out = pathText(v, join(path, key));
  }
  std::string pathText(const YAML::Node& v, const std::string& key) const { return yaml::path(v, source, key); }
};

}  // namespace rcbf::walking::config_detail

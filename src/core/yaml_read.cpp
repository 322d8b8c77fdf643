// The shared helpers of the YAML data-file readers (yaml_read.hpp).
#include "rcbf/core/yaml_read.hpp"

#include "rcbf/core/input_error.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rcbf::yaml {

std::string readFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw rcbf::InputError(path + ": is a folder, expected " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw rcbf::InputError(path + ": cannot open " + what);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw rcbf::InputError(source + ": " + key + ": " + what);
}

std::string join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::optional<double> number(const YAML::Node& node) {
  double x = 0.0;
  if (!node.IsDefined() || !YAML::convert<double>::decode(node, x)) return std::nullopt;
  return x;
}

std::string path(const YAML::Node& node, const std::string& source, const std::string& key) {
  const std::string s = node.as<std::string>();
  for (const unsigned char ch : s)
    if (ch < 0x20 || ch == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", ch);
      fail(source, key, std::string("expected a path without control characters (found byte ") + hex + ")");
    }
  return s;
}

std::string describe(const YAML::Node& v) {
  if (!v.IsDefined()) return "nothing";  // also an absent key of a const node (whose IsScalar() would throw)
  if (v.IsScalar()) return "'" + v.Scalar() + "'";
  if (v.IsSequence()) return "a list of " + std::to_string(v.size());
  if (v.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace rcbf::yaml

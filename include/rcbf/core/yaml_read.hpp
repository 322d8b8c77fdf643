#pragma once
// The one set of helpers of the data-file readers (model, gait, experiment config with its plant and uncertainty
// sections, bounds files): the error format every one of them uses,
//   "<source>: <key path>: <what>"   (one line, rcbf::InputError: the CLI exits 2),
// and the conversions they share. Each reader keeps its own wording of <what> (the tests pin it).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

namespace rcbf::yaml {

// The whole text of the data file `path`; rcbf::InputError "PATH: cannot open WHAT" when it cannot be read, and
// "PATH: is a folder, expected WHAT" for a folder (which a std::ifstream opens and reads as empty text: a folder
// given as --config would otherwise run on the defaults).
std::string readFile(const std::string& path, const std::string& what);

// Throws rcbf::InputError(source + ": " + key + ": " + what).
[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what);

// The key path "path.key", or "key" at the top level (path empty).
std::string join(const std::string& path, const std::string& key);

// The node as a number by YAML's own conversion (Node::as<double>), or nothing when it is not one (not a scalar,
// not a number, an absent node). Any number, also inf and nan: the caller checks finiteness and range.
std::optional<double> number(const YAML::Node& node);

// Returns read(); a yaml-cpp exception escaping it (a value of another type where the reader converts without a
// check) becomes fail(source, "(yaml)", its message): bad file content is always an InputError, never a crash.
template <class Read>
auto guarded(const std::string& source, Read&& read) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    fail(source, "(yaml)", e.what());
  }
}

// The scalar node as a file path: fail(source, key, "expected a path without control characters (found byte 0x0d)")
// for a byte below 0x20 or 0x7f. yaml-cpp keeps a lone carriage return inside a plain scalar and its emitter writes
// it back unquoted, so such a path did not survive a reader's own writer (fuzz_config: corpus/config/
// crash-cr-in-bounds); no file name needs one.
std::string path(const YAML::Node& node, const std::string& source, const std::string& key);

// The node for a message: its scalar in quotes ('abc'), "a list of N", "a mapping", or "nothing" (null, absent).
std::string describe(const YAML::Node& node);

}  // namespace rcbf::yaml

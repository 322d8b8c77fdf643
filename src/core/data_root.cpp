// The data folder: set once (CLI, tests, Python module); relative data paths resolved against it. The library reads
// no environment variable (the CLI and the Python module read RCBF_DATA_DIR and set it).
#include "rcbf/core/data_root.hpp"

#include "rcbf/core/input_error.hpp"

#include <stdexcept>
#include <system_error>

namespace rcbf {

namespace fs = std::filesystem;

namespace {

fs::path& storedRoot() {
  static fs::path root;
  return root;
}

std::string& missingMessage() {
  static std::string message =
      "no data folder: set RCBF_DATA_DIR to the folder holding models/, gaits/ and config/ (the source checkout)";
  return message;
}

bool isFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

void setDataRoot(const fs::path& root) {
  if (!isFolder(root))
    throw rcbf::InputError("data folder " + root.string() + ": expected an existing folder");
  storedRoot() = root;
}

void setNoDataRootMessage(const std::string& message) { missingMessage() = message; }

bool setDataRootFromSetting(const std::string& value, const std::string& source) {
  if (value.empty()) return false;
  std::error_code ec;
  if (fs::is_directory(value, ec))
    setDataRoot(value);
  else
    setNoDataRootMessage(source + ": expected an existing folder, got " + value);
  return true;
}

fs::path dataRoot() {
  if (!storedRoot().empty()) return storedRoot();
  throw rcbf::InputError(missingMessage());
}

std::optional<fs::path> findDataRoot(const fs::path& start) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(start, ec);
  if (ec) p = start;
  auto holdsData = [](const fs::path& d) {
    return isFile(d / "models" / "rabbit.yaml") && isFile(d / "config" / "experiment.yaml");
  };
  while (true) {
    if (holdsData(p)) return p;
    if (holdsData(p / "share" / "rcbf")) return p / "share" / "rcbf";  // an install: PREFIX/bin -> PREFIX/share/rcbf
    if (!p.has_parent_path() || p.parent_path() == p) return std::nullopt;
    p = p.parent_path();
  }
}

std::string dataPath(const std::string& relative) { return (dataRoot() / relative).string(); }

std::string resolveDataPath(const std::string& path) {
  const fs::path p(path);
  std::error_code ec;
  if (p.is_absolute() || fs::exists(p, ec)) return p.string();
  const fs::path root = dataRoot();
  const fs::path in_root = root / p;
  if (fs::exists(in_root, ec)) return in_root.string();
  throw rcbf::InputError(path + ": no such file, neither in the current folder (" +
                         fs::current_path(ec).string() + ") nor in the data folder (" + root.string() +
                         "; RCBF_DATA_DIR sets another)");
}

}  // namespace rcbf

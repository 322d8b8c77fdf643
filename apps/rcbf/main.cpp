// rcbf: optimal robust control of constrained hybrid systems with QPs (Nguyen & Sreenath, ACC 2016).
#include "command.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/version.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <system_error>

namespace {

// The data folder (models/, gaits/, config/, python/plots/): RCBF_DATA_DIR if set, else the source checkout this
// program was built in, found above its own location (build/rcbf -> the checkout), whatever the current folder.
// Neither: commands that need a data file say so (exit 2).
void setDataRootFromExecutable() {
  const char* env = std::getenv("RCBF_DATA_DIR");
  if (env != nullptr && *env != '\0') return;  // rcbf::dataRoot() reads it
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return;
  if (const auto root = rcbf::findDataRoot(exe.parent_path())) rcbf::setDataRoot(*root);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rcbf::cli;
  setDataRootFromExecutable();
  CLI::App app{"rcbf: robust CBF-CLF-QP control of hybrid systems, and RABBIT walking on stepping stones"};
  app.set_version_flag("--version", std::string(rcbf::kVersion) + " (" + rcbf::kGitDescribe + ")");
  app.require_subcommand(1);
  std::function<int()> run;
  auto entries = Registry::entries();
  std::stable_sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.order < b.order; });
  for (auto& e : entries) e.setup(app, run);
  try {
    app.parse(argc, argv);
    return run ? run() : kExitOk;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "rcbf: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "rcbf: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rcbf: error: " << e.what() << "\n";
    return kExitFailure;
  }
}

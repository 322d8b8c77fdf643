// rcbf: optimal robust control of constrained hybrid systems with QPs (Nguyen & Sreenath, ACC 2016).
#include "command.hpp"
#include "rcbf/version.hpp"

#include <algorithm>
#include <iostream>

int main(int argc, char** argv) {
  using namespace rcbf::cli;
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

// rcbf: optimal robust control of constrained hybrid systems with QPs (Nguyen & Sreenath, ACC 2016).
#include "command.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/version.hpp"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>

namespace {

// The data folder (models/, gaits/, config/, python/plots/): RCBF_DATA_DIR if set, else the source checkout this
// program was built in, found above its own location (build/rcbf -> the checkout), whatever the current folder.
// Neither, or an RCBF_DATA_DIR that names no folder: commands that need a data file say so (exit 2).
void setDataRootFromEnvironmentOrExecutable() {
  const char* env = std::getenv("RCBF_DATA_DIR");
  if (rcbf::setDataRootFromSetting(env ? env : "", "RCBF_DATA_DIR")) return;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return;
  if (const auto root = rcbf::findDataRoot(exe.parent_path())) rcbf::setDataRoot(*root);
}

// The QP kernel of every solver of this process (qp::setDefaultKernel): RCBF_QP_KERNEL = auto (the default: AVX2 +
// FMA where the CPU has them), generic or avx2-fma. Anything else, or avx2-fma on a CPU without it: one line, exit 2.
void setQpKernelFromEnvironment() {
  const char* env = std::getenv("RCBF_QP_KERNEL");
  if (env == nullptr || *env == '\0') return;
  const std::optional<rcbf::qp::Kernel> kernel = rcbf::qp::parseKernel(env);
  if (!kernel)
    throw rcbf::InputError(std::string("RCBF_QP_KERNEL: expected auto, generic or avx2-fma, got '") + env + "'");
  if (!rcbf::qp::kernelAvailable(*kernel))
    throw rcbf::InputError("RCBF_QP_KERNEL: avx2-fma is not available on this CPU or build (expected auto or generic)");
  rcbf::qp::setDefaultKernel(*kernel);
}

// Reports the exception that ended the command on `err` and returns its exit code: bad user input (rcbf::InputError,
// a file or folder that cannot be read or written) one line and 2; anything else is a bug in rcbf: 3, with how to
// report it.
int reportError(const std::exception_ptr& error, std::ostream& err) {
  using namespace rcbf::cli;
  try {
    std::rethrow_exception(error);
  } catch (const rcbf::InputError& e) {
    err << "rcbf: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {  // a file or folder a command could not read or write
    err << "rcbf: " << e.path1().string() << ": " << e.code().message() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "rcbf: internal error (a bug in rcbf, not in your input): " << e.what() << "\n"
        << "rcbf: please report it with the command line, this message and the output of `rcbf version` (rcbf "
        << rcbf::kVersion << " (" << rcbf::kGitDescribe << "))\n";
    return kExitBug;
  } catch (...) {
    err << "rcbf: internal error (a bug in rcbf, not in your input): an exception of unknown type\n"
        << "rcbf: please report it with the command line, this message and the output of `rcbf version` (rcbf "
        << rcbf::kVersion << " (" << rcbf::kGitDescribe << "))\n";
    return kExitBug;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rcbf::cli;
  setDataRootFromEnvironmentOrExecutable();
  CLI::App app{"rcbf: robust CBF-CLF-QP control of hybrid systems, and RABBIT walking on stepping stones"};
  app.set_version_flag("--version", std::string(rcbf::kVersion) + " (" + rcbf::kGitDescribe + ")");
  app.require_subcommand(1);
  std::function<int()> run;
  auto entries = Registry::entries();
  std::stable_sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.order < b.order; });
  for (auto& e : entries) e.setup(app, run);
  try {
    setQpKernelFromEnvironment();
    app.parse(argc, argv);
    return run ? run() : kExitOk;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help: the help text, exit 0
    // A bad flag: one line naming it (CLI11's own text, e.g. "Could not convert: --runs = many"), exit 2.
    std::cerr << "rcbf: " << e.what() << "\n";
    return kExitBadInput;
  } catch (...) {
    return reportError(std::current_exception(), std::cerr);
  }
}

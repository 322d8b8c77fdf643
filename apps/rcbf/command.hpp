#pragma once
// The `rcbf` command line: each apps/rcbf/cmd_*.cpp registers its subcommand with RCBF_COMMAND.
#include "rcbf/core/input_error.hpp"

#include <CLI/CLI.hpp>


#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rcbf::cli {

// Exit codes shared by all subcommands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // the job ran and reported failure (e.g. a failed walk)
inline constexpr int kExitBadInput = 2;  // bad flag, config, model, gait or bounds file (rcbf::InputError)
inline constexpr int kExitBug = 3;       // an internal error: a broken invariant, an unexpected exception

// A user-facing error (rcbf/core/input_error.hpp): printed as one line "rcbf: <what>", exit kExitBadInput.
using InputError = rcbf::InputError;

// "a,b,c" (the default of a comma-separated list option).
inline std::string joinComma(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

// A subcommand adds itself to `app` and sets `run`, which returns the exit code.
using Setup = std::function<void(CLI::App& app, std::function<int()>& run)>;

struct Registry {
  struct Entry {
    int order;
    Setup setup;
  };
  static std::vector<Entry>& entries() {
    static std::vector<Entry> e;
    return e;
  }
};

// The parent subcommand `name` (e.g. "bench", "gait"), created on first use, so that several files can add
// their own children to it: `rcbf bench qp`, `rcbf bench dynamics`, ...
inline CLI::App& group(CLI::App& app, const std::string& name, const std::string& description) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    if (sub->get_name() == name) return *sub;
  CLI::App* sub = app.add_subcommand(name, description);
  sub->require_subcommand(1);
  return *sub;
}

// Runs `f`; a filesystem error on `dir` or a path below it (an output folder that cannot be created or written,
// e.g. --out /proc/x) becomes one rcbf::InputError line naming `flag` (exit 2). Other errors pass through.
template <class F>
auto namingOutput(const std::string& flag, const std::string& dir, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::filesystem::filesystem_error& e) {
    const std::string p = e.path1().string();
    if (dir.empty() || p.rfind(dir, 0) != 0) throw;
    throw rcbf::InputError(flag + ": cannot create or write '" + p + "': " + e.code().message());
  }
}

struct Registrar {
  Registrar(int order, Setup setup) { Registry::entries().push_back({order, std::move(setup)}); }
};

}  // namespace rcbf::cli

#define RCBF_CONCAT2(a, b) a##b
#define RCBF_CONCAT(a, b) RCBF_CONCAT2(a, b)
// RCBF_COMMAND(order, [](CLI::App& app, std::function<int()>& run) { ... });
#define RCBF_COMMAND(order, fn) static ::rcbf::cli::Registrar RCBF_CONCAT(rcbf_cmd_, __LINE__)(order, fn)

// `rcbf debug-internal-error [--kind K]` (hidden from --help): throws the exception K so that the tests can check
// how the CLI maps errors to exit codes (README "Exit codes"): input -> rcbf::InputError (2), the others a bug (3).
#include "command.hpp"

#include <memory>
#include <stdexcept>
#include <string>

RCBF_COMMAND(2000, [](CLI::App& app, std::function<int()>& run) {
  auto kind = std::make_shared<std::string>("logic");
  auto* sub = app.add_subcommand("debug-internal-error", "throw an exception (tests of the exit codes)");
  sub->group("");  // hidden
  sub->add_option("--kind", *kind, "logic | out-of-range | invalid-argument | runtime | input");
  sub->callback([&run, kind] {
    run = [kind]() -> int {
      const std::string what = "debug-internal-error: a deliberate " + *kind + " exception";
      if (*kind == "logic") throw std::logic_error(what);
      if (*kind == "out-of-range") throw std::out_of_range(what);
      if (*kind == "invalid-argument") throw std::invalid_argument(what);  // a library precondition: a bug
      if (*kind == "runtime") throw std::runtime_error(what);
      if (*kind == "input") throw rcbf::cli::InputError("--kind: " + what);
      throw rcbf::cli::InputError("--kind: expected logic, out-of-range, invalid-argument, runtime or input, got '" +
                                  *kind + "'");
    };
  });
});

#pragma once
// The error of bad user input: a flag, a config field, a model, gait or bounds file, a data path. Its message is one
// line naming the field (or file and key) and the expected value; the CLI prints it and exits 2. Everything else
// that reaches the CLI (std::logic_error, std::out_of_range, a plain std::invalid_argument of a library
// precondition, ...) is a bug: exit 3 (apps/rcbf/main.cpp).
// Derived from std::invalid_argument, so code that catches that still catches it.
#include <stdexcept>

namespace rcbf {

struct InputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

}  // namespace rcbf

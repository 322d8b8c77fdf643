// `rcbf version`: the version that stamps every result file.
#include "command.hpp"
#include "rcbf/version.hpp"

#include <iostream>

RCBF_COMMAND(1000, [](CLI::App& app, std::function<int()>& run) {
  auto* sub = app.add_subcommand("version", "Print the rcbf version and git revision");
  sub->callback([&run] {
    run = [] {
      std::cout << "rcbf " << rcbf::kVersion << " (" << rcbf::kGitDescribe << ")\n";
      return 0;
    };
  });
});

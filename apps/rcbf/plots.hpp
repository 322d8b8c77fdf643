#pragma once
// Running the figure and page scripts python/plots/*.py with /usr/bin/python3 (matplotlib, Agg; the pages:
// standard library only). A missing python or matplotlib is reported on stderr and the command goes on (the data
// files are already written).
#include "rcbf/core/data_root.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace rcbf::cli {

// Returns true if the script ran and succeeded. needs_matplotlib = false: the script reports a missing matplotlib
// itself (plot_walk.py writes viewer.html without it) or does not use it (report.py).
inline bool runPlot(const std::string& script, const std::vector<std::string>& args, bool needs_matplotlib = true) {
  const std::string python = "/usr/bin/python3";
  std::filesystem::path path;
  try {
    path = rcbf::dataPath("python/plots/" + script);
  } catch (const std::invalid_argument& e) {
    std::cerr << "rcbf: " << e.what() << ": figures skipped (data files are written)\n";
    return false;
  }
  if (!std::filesystem::exists(python)) {
    std::cerr << "rcbf: " << python << " not found: figures skipped (data files are written)\n";
    return false;
  }
  if (needs_matplotlib && std::system((python + " -c 'import matplotlib' > /dev/null 2>&1").c_str()) != 0) {
    std::cerr << "rcbf: matplotlib is missing for " << python << ": figures skipped (data files are written)\n";
    return false;
  }
  std::string cmd = python + " '" + path.string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "rcbf: " << script << " failed: figures incomplete\n";
    return false;
  }
  return true;
}

}  // namespace rcbf::cli

#pragma once
// Small file helpers shared by the test programs.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace rcbf::testing {

// A fresh (emptied) folder `<tmp>/<prefix><name>`.
inline std::filesystem::path tempDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / (prefix + name);
  std::filesystem::remove_all(p);
  return p;
}

// The lines of a text file, sorted (order-insensitive comparison of files appended by several threads).
inline std::vector<std::string> sortedLines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  std::sort(lines.begin(), lines.end());
  return lines;
}

}  // namespace rcbf::testing

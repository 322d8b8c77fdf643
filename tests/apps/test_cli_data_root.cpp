// The CLI's data folder: found above the program's own location whatever the current folder, overridden by
// RCBF_DATA_DIR, and a data file in neither folder is one line naming it, exit 2.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;

// Runs `prefix RCBF_BINARY_DIR/rcbf args` in the folder `cwd`.
Output run(const fs::path& cwd, const std::string& prefix, const std::string& args) {
  return rcbf::testing::runCommand("cd '" + cwd.string() + "' && " + prefix + " '" + std::string(RCBF_BINARY_DIR) +
                                   "/rcbf' " + args);
}

}  // namespace

TEST(CliDataRoot, TheDefaultModelIsFoundFromAnyFolder) {
  const fs::path elsewhere = rcbf::testing::tempDir("rcbf_test_cli_", "data_root_cwd");
  fs::create_directories(elsewhere);
  const Output o = run(elsewhere, "env -u RCBF_DATA_DIR", "model --json");
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("rabbit"), std::string::npos) << o.text;
}

TEST(CliDataRoot, RcbfDataDirOverridesAndAMissingFileIsOneLineExitTwo) {
  const fs::path empty = rcbf::testing::tempDir("rcbf_test_cli_", "data_root_empty");
  fs::create_directories(empty);
  const Output o = run(empty, "RCBF_DATA_DIR='" + empty.string() + "'", "walk --controller robust --seed 1 --out x");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(o.text.rfind("rcbf: config/experiment.yaml: no such file", 0), 0u) << o.text;
  EXPECT_NE(o.text.find(empty.string()), std::string::npos) << o.text;
  EXPECT_EQ(o.text.find('\n'), o.text.size() - 1) << o.text;  // one line
}

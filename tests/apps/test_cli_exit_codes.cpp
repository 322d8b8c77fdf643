// The CLI's exit codes (README "Exit codes"): bad user input is one line naming the field and exit 2; any other
// exception is a bug: exit 3 with a message that says so and how to report it (with `rcbf version`'s output).
// The bug path is triggered by the hidden `rcbf debug-internal-error --kind K`.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;

Output runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

int countLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(CliExitCodes, InternalErrorsExitThreeAndSayHowToReport) {
  const Output version = runRcbf("version");
  ASSERT_EQ(version.code, 0) << version.text;
  const std::string v = version.text.substr(0, version.text.find('\n'));  // "rcbf X (git)"
  ASSERT_EQ(v.rfind("rcbf ", 0), 0u) << version.text;
  // A broken invariant, an out-of-range index, a library precondition (a plain std::invalid_argument), a runtime
  // failure: all bugs.
  for (const std::string kind : {"logic", "out-of-range", "invalid-argument", "runtime"}) {
    const Output o = runRcbf("debug-internal-error --kind " + kind);
    EXPECT_EQ(o.code, 3) << kind << ": " << o.text;
    EXPECT_EQ(o.text.rfind("rcbf: internal error (a bug in rcbf, not in your input): debug-internal-error: a "
                           "deliberate " + kind + " exception\n", 0),
              0u)
        << o.text;
    EXPECT_NE(o.text.find("please report it"), std::string::npos) << o.text;
    EXPECT_NE(o.text.find("`rcbf version` (" + v + ")"), std::string::npos) << o.text;
  }
  const Output input = runRcbf("debug-internal-error --kind input");
  EXPECT_EQ(input.code, 2) << input.text;
  EXPECT_EQ(input.text, "rcbf: --kind: debug-internal-error: a deliberate input exception\n");
}

TEST(CliExitCodes, TheDebugCommandIsHidden) {
  const Output help = runRcbf("--help");
  ASSERT_EQ(help.code, 0) << help.text;
  EXPECT_NE(help.text.find("campaign"), std::string::npos) << help.text;
  EXPECT_EQ(help.text.find("debug-internal-error"), std::string::npos) << help.text;
}

TEST(CliExitCodes, BadInputExitsTwoWithOneLineNamingTheField) {
  const fs::path dir = rcbf::testing::tempDir("rcbf_test_cli_", "exit_codes");
  fs::create_directories(dir);
  { std::ofstream(dir / "gamma.yaml") << "controller: {gamma_b: -1}\n"; }
  { std::ofstream(dir / "typo.yaml") << "controller: {epss: 0.1}\n"; }
  { std::ofstream(dir / "model.yaml") << "name: x\ngravity: fast\nlinks: {}\nactuators: {}\n"; }
  { std::ofstream(dir / "key.yaml") << "? [1, 2]\n: 3\n"; }  // a key that is no string: yaml-cpp throws
  struct Case {
    std::string args, line;
  };
  const std::string g = (dir / "gamma.yaml").string(), t = (dir / "typo.yaml").string(),
                    m = (dir / "model.yaml").string();
  const std::vector<Case> cases{
      {"walk --config " + g + " --out " + dir.string(), "rcbf: " + g + ": controller.gamma_b: expected > 0, got -1\n"},
      {"walk --config " + t + " --out " + dir.string(),
       "rcbf: " + t + ": controller.epss: unknown key (expected one of: "},
      {"model --model " + m, "rcbf: " + m + ": gravity: expected a number > 0 (m/s^2)\n"},
      {"walk --config " + (dir / "key.yaml").string() + " --out " + dir.string(),
       "rcbf: " + (dir / "key.yaml").string() + ": (yaml): yaml-cpp: error at line 1, column 3: bad conversion\n"},
      {"walk --controller fast --out " + dir.string(),
       "rcbf: controller: expected nominal, robust, clf, robust-clf or adaptive, got 'fast'\n"},
      {"example acc --controller adaptive --out " + dir.string(),
       "rcbf: --controller: expected nominal, robust-clf or robust for an example, got 'adaptive'\n"},
      {"example acc --margin 0.5 --out " + dir.string(), "rcbf: example.margin must be >= 1\n"},
  };
  for (const auto& c : cases) {
    const Output o = runRcbf(c.args);
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << c.args << "\n" << o.text;
    EXPECT_EQ(o.text.rfind(c.line, 0), 0u) << c.args << "\n" << o.text;
  }
}

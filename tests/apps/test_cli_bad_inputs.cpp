// The bad-input corpus (tests/apps/bad_inputs/cases.txt, docs/reliability.md): files and flags a user can get
// wrong, each exiting 2 with one line that names the field, and leaving no half-written output (the --out folder
// absent afterwards, or, for a campaign folder given to --resume, every file unchanged).
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(RCBF_SOURCE_DIR) / "tests/apps/bad_inputs";

struct Case {
  int line = 0;
  std::string name, setup, args, needle;
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Case> readCases() {
  std::ifstream in(kCorpus / "cases.txt");
  std::vector<Case> cases;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> f;
    std::size_t pos = 0;
    for (std::size_t cut; (cut = line.find(" | ", pos)) != std::string::npos; pos = cut + 3)
      f.push_back(trim(line.substr(pos, cut - pos)));
    f.push_back(trim(line.substr(pos)));
    if (f.size() != 4) {
      ADD_FAILURE() << "cases.txt:" << n << ": expected 'name | setup | arguments | substring', got: " << line;
      continue;
    }
    cases.push_back({n, f[0], f[1], f[2], f[3]});
  }
  return cases;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

// Every file under `dir` (relative path -> contents).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    files[fs::relative(e.path(), dir).string()] =
        std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  return files;
}

rcbf::testing::CommandOutput runIn(const fs::path& cwd, const std::string& args) {
  return rcbf::testing::runCommand("cd '" + cwd.string() + "' && " + std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

}  // namespace

TEST(CliBadInputs, EveryCaseExitsTwoWithOneLineAndNoOutput) {
  const std::vector<Case> cases = readCases();
  ASSERT_GE(cases.size(), 50u);
  const fs::path tmp = rcbf::testing::tempDir("rcbf_test_bad_inputs", "");
  fs::create_directories(tmp);
  // The template of the `campaign:` cases: a finished 2-run campaign of seed 1 (nominal and robust).
  const fs::path finished = tmp / "finished";
  const auto made = rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) +
                                              "/rcbf campaign --runs 2 --seed 1 --jobs 1 --no-plots --out " +
                                              finished.string());
  ASSERT_EQ(made.code, 0) << made.text;
  ASSERT_TRUE(fs::exists(finished / "summary.json"));
  std::vector<std::string> names;
  for (const Case& c : cases) {
    SCOPED_TRACE("cases.txt:" + std::to_string(c.line) + " " + c.name);
    EXPECT_EQ(std::count(names.begin(), names.end(), c.name), 0) << "a second case named " << c.name;
    names.push_back(c.name);
    const fs::path out = tmp / c.name;
    std::map<std::string, std::string> before;
    if (c.setup.rfind("campaign:", 0) == 0) {
      fs::copy(finished, out, fs::copy_options::recursive);
      const fs::path overlay = kCorpus / "campaigns" / c.setup.substr(9);
      ASSERT_TRUE(fs::is_directory(overlay)) << overlay;
      for (const auto& e : fs::directory_iterator(overlay))
        fs::copy_file(e.path(), out / e.path().filename(), fs::copy_options::overwrite_existing);
      before = snapshot(out);
    } else {
      ASSERT_EQ(c.setup, "-");
    }
    const auto o = runIn(kCorpus / "files", replaceAll(c.args, "{out}", out.string()));
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.text;
    EXPECT_EQ(std::count(o.text.begin(), o.text.end(), '\n'), 1) << c.args << "\n" << o.text;
    EXPECT_EQ(o.text.rfind("rcbf: ", 0), 0u) << o.text;
    EXPECT_NE(o.text.find(c.needle), std::string::npos) << c.args << "\n" << o.text;
    if (c.setup == "-")
      EXPECT_FALSE(fs::exists(out)) << c.args << ": left " << out;
    else
      EXPECT_EQ(snapshot(out), before) << c.args << ": changed " << out;
  }
}

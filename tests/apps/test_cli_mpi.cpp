// `mpirun -np 2 rcbf campaign` and `mpirun -np 2 rcbf stress` end to end (apps/rcbf/mpi_campaign.hpp): the records
// of two MPI ranks with dynamic scheduling equal those of one thread (`--jobs 1`), both ranks ran some, and a
// campaign or suite stopped under MPI (the stop-after hook, then a half-written last line as a kill leaves it)
// completes with --resume to the same result.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;
using rcbf::testing::sortedLines;

const std::string kCampaign =
    "campaign --runs 6 --seed 3 --controllers nominal,robust --jobs 1 --no-plots --no-progress";

Output runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}
Output mpirunRcbf(int ranks, const std::string& args) {
  return rcbf::testing::runCommand("mpirun -np " + std::to_string(ranks) + " --allow-run-as-root --oversubscribe " +
                                   std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}
bool haveMpirun() { return rcbf::testing::runCommand("command -v mpirun").code == 0; }

fs::path tempDir(const std::string& name) { return rcbf::testing::tempDir("rcbf_test_cli_mpi_", name); }

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A small stress suite: two scenarios of three stones (the paper's set; a wide one with link errors), 3 runs each,
// in a folder of the calling test's own (`name`: ctest -j runs the tests that use it at the same time).
fs::path stressScenarios(const std::string& name) {
  const fs::path d = tempDir(name + "_scenarios");
  fs::create_directories(d);
  std::ofstream(d / "paper.yaml") << "base: config/experiment.yaml\nterrain: {stones: 3}\n";
  std::ofstream(d / "mixed.yaml") << "base: config/experiment.yaml\nuncertainty:\n  load: {min: 0, max: 20}\n"
                                     "  links: {mass: 0.1, inertia: 0.1, com: 0.1}\n"
                                     "  terrain: {stones: 3, step_min: 0.3, step_max: 0.6}\n";
  return d;
}
std::string stressArgs(const fs::path& scenarios) {
  return "stress --runs 3 --seed 2 --controllers nominal,robust,adaptive --no-plots --no-progress --scenario-dir " +
         scenarios.string();
}

// Two suites' folders agree: each scenario's sorted runs.csv, summary.json and campaign.json, and stress.json and
// stress.md byte for byte.
void expectSameSuite(const fs::path& a, const fs::path& b) {
  for (const char* s : {"paper", "mixed"}) {
    EXPECT_EQ(sortedLines(a / s / "runs.csv"), sortedLines(b / s / "runs.csv")) << s;
    EXPECT_EQ(sortedLines(a / s / "runs.csv").size(), 1u + 9u) << s;
    EXPECT_EQ(readText(a / s / "summary.json"), readText(b / s / "summary.json")) << s;
    EXPECT_EQ(readText(a / s / "campaign.json"), readText(b / s / "campaign.json")) << s;
  }
  EXPECT_EQ(readText(a / "stress.json"), readText(b / "stress.json"));
  EXPECT_EQ(readText(a / "stress.md"), readText(b / "stress.md"));
  EXPECT_NE(readText(a / "stress.md").find("| mixed |"), std::string::npos);
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// "MPI ranks, new runs each: 0: A 1: B" -> {A, B}.
std::vector<int> ranCounts(const std::string& text) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex("MPI ranks, new runs each: 0: (\\d+) 1: (\\d+)"))) return {};
  return {std::stoi(m[1]), std::stoi(m[2])};
}

}  // namespace

TEST(CliMpi, TwoRanksEqualOneThread) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (scripts/install-deps.sh installs openmpi-bin)";
  const fs::path one = tempDir("jobs1"), two = tempDir("np2");
  const Output a = runRcbf(kCampaign + " --out " + one.string());
  ASSERT_EQ(a.code, 0) << a.text;
  const Output b = mpirunRcbf(2, kCampaign + " --out " + two.string());
  ASSERT_EQ(b.code, 0) << b.text;
  // One campaign over two ranks (not two one-rank campaigns writing the same folder): rank 0 says so, once.
  EXPECT_NE(b.text.find("campaign: 12 new runs"), std::string::npos) << b.text;
  EXPECT_NE(b.text.find("on 2 MPI ranks"), std::string::npos) << b.text;
  EXPECT_EQ(b.text.find("on 2 MPI ranks"), b.text.rfind("on 2 MPI ranks")) << b.text;
  const std::vector<int> ran = ranCounts(b.text);
  ASSERT_EQ(ran.size(), 2u) << b.text;
  EXPECT_EQ(ran[0] + ran[1], 12);
  EXPECT_GE(ran[1], 1) << "rank 1 ran nothing: " << b.text;
  EXPECT_EQ(sortedLines(two / "runs.csv"), sortedLines(one / "runs.csv"));
  EXPECT_EQ(sortedLines(two / "runs.csv").size(), 1u + 12u);
  EXPECT_EQ(readJson(two / "summary.json"), readJson(one / "summary.json"));  // rates, intervals, config, version
  EXPECT_EQ(readJson(two / "campaign.json"), readJson(one / "campaign.json"));
  EXPECT_EQ(readJson(two / "summary.json")["controllers"]["robust"]["runs"].get<int>(), 6);
}

TEST(CliMpi, StoppedCampaignResumesUnderMpiToTheSameResult) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (scripts/install-deps.sh installs openmpi-bin)";
  const fs::path one = tempDir("resume_jobs1"), two = tempDir("resume_np2");
  ASSERT_EQ(runRcbf(kCampaign + " --out " + one.string()).code, 0);
  const Output stopped = mpirunRcbf(2, kCampaign + " --stop-after 5 --out " + two.string());
  ASSERT_EQ(stopped.code, 0) << stopped.text;
  EXPECT_NE(stopped.text.find("(incomplete: rerun with --resume)"), std::string::npos) << stopped.text;
  EXPECT_FALSE(fs::exists(two / "summary.json"));
  ASSERT_EQ(sortedLines(two / "runs.csv").size(), 1u + 5u);  // every record rank 0 accepted is on disk
  {  // a kill in the middle of a line: half of a record, no newline
    std::ifstream in(one / "runs.csv");
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    std::ofstream(two / "runs.csv", std::ios::app) << line.substr(0, line.size() / 2);
  }
  const Output resumed = mpirunRcbf(2, kCampaign + " --resume --out " + two.string());
  ASSERT_EQ(resumed.code, 0) << resumed.text;
  EXPECT_NE(resumed.text.find("campaign: 7 new runs"), std::string::npos) << resumed.text;
  EXPECT_EQ(sortedLines(two / "runs.csv"), sortedLines(one / "runs.csv"));
  EXPECT_EQ(readJson(two / "summary.json"), readJson(one / "summary.json"));
}

TEST(CliMpi, StressOnTwoRanksEqualsOneThread) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (scripts/install-deps.sh installs openmpi-bin)";
  const fs::path sc = stressScenarios("stress"), one = tempDir("stress_jobs1"), two = tempDir("stress_np2");
  const Output a = runRcbf(stressArgs(sc) + " --jobs 1 --out " + one.string());
  ASSERT_EQ(a.code, 0) << a.text;
  const Output b = mpirunRcbf(2, stressArgs(sc) + " --jobs 1 --out " + two.string());
  ASSERT_EQ(b.code, 0) << b.text;
  // One suite over two ranks, both scenarios through one pool: rank 0 says so, once.
  EXPECT_NE(b.text.find("stress: 18 new runs"), std::string::npos) << b.text;
  EXPECT_NE(b.text.find("on 2 MPI ranks"), std::string::npos) << b.text;
  EXPECT_EQ(b.text.find("on 2 MPI ranks"), b.text.rfind("on 2 MPI ranks")) << b.text;
  const std::vector<int> ran = ranCounts(b.text);
  ASSERT_EQ(ran.size(), 2u) << b.text;
  EXPECT_EQ(ran[0] + ran[1], 18);
  EXPECT_GE(ran[1], 1) << "rank 1 ran nothing: " << b.text;
  expectSameSuite(one, two);
  const auto j = readJson(two / "stress.json");
  EXPECT_EQ(j["order"], nlohmann::json({"paper", "mixed"}));
  EXPECT_EQ(j["scenarios"]["mixed"]["controllers"]["adaptive"]["runs"].get<int>(), 3);
}

TEST(CliMpi, StoppedStressResumesUnderMpiToTheSameResult) {
  if (!haveMpirun()) GTEST_SKIP() << "mpirun not installed (scripts/install-deps.sh installs openmpi-bin)";
  const fs::path sc = stressScenarios("stress_resume"), one = tempDir("stress_resume_jobs1"),
                 two = tempDir("stress_resume_np2");
  ASSERT_EQ(runRcbf(stressArgs(sc) + " --jobs 1 --out " + one.string()).code, 0);
  // Two threads in each rank: 4 workers ask for items.
  const Output stopped = mpirunRcbf(2, stressArgs(sc) + " --jobs 2 --stop-after 5 --out " + two.string());
  ASSERT_EQ(stopped.code, 0) << stopped.text;
  EXPECT_NE(stopped.text.find("stress: incomplete (rerun with --resume)"), std::string::npos) << stopped.text;
  EXPECT_FALSE(fs::exists(two / "stress.json"));
  EXPECT_FALSE(fs::exists(two / "paper" / "summary.json"));
  // Every record rank 0 accepted is on disk: 5 over both scenarios (each runs.csv has its header).
  ASSERT_EQ(sortedLines(two / "paper" / "runs.csv").size() + sortedLines(two / "mixed" / "runs.csv").size(), 2u + 5u);
  {  // a kill in the middle of a line: half of a record of the second scenario, no newline
    std::ifstream in(one / "mixed" / "runs.csv");
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    std::ofstream(two / "mixed" / "runs.csv", std::ios::app) << line.substr(0, line.size() / 2);
  }
  const Output resumed = mpirunRcbf(2, stressArgs(sc) + " --jobs 2 --resume --out " + two.string());
  ASSERT_EQ(resumed.code, 0) << resumed.text;
  EXPECT_NE(resumed.text.find("stress: 13 new runs"), std::string::npos) << resumed.text;
  expectSameSuite(one, two);
}

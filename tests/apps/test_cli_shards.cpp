// `rcbf campaign --shard I/K` and `rcbf campaign merge` end to end with the real walking pipeline (6 runs, nominal
// only, to keep it short): three shards merged equal the whole campaign, merge refuses a foreign shard, a gap and
// an overlap, bad --shard values get one line and exit 2, and summary.json's Wilson interval is recomputed here;
// `rcbf stress --shard I/K` and `rcbf stress merge` likewise for a small suite.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;

Output runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

fs::path tempDir(const std::string& name) { return rcbf::testing::tempDir("rcbf_test_cli_shards_", name); }
using rcbf::testing::sortedLines;

int countLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

const std::string kCampaign = "campaign --runs 6 --seed 3 --controllers nominal --jobs 2 --no-plots --no-progress";

// The Wilson score interval written out independently of wilson.hpp (Brown, Cai, DasGupta 2001, eq. 4).
std::pair<double, double> wilson(int k, int n) {
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace

TEST(CliShards, ThreeShardsMergedEqualTheWholeAndMergeRefusesBadSets) {
  const fs::path whole = tempDir("whole"), merged = tempDir("merged");
  const Output w = runRcbf(kCampaign + " --out " + whole.string());
  ASSERT_EQ(w.code, 0) << w.text;
  std::vector<fs::path> shard;
  for (int i = 0; i < 3; ++i) {
    shard.push_back(tempDir(std::string("s").append(std::to_string(i))));
    const Output o = runRcbf(kCampaign + " --shard " + std::to_string(i) + "/3 --out " + shard.back().string());
    ASSERT_EQ(o.code, 0) << o.text;
    EXPECT_NE(o.text.find("campaign shard " + std::to_string(i) + "/3: 2 new runs"), std::string::npos) << o.text;
    EXPECT_EQ(readJson(shard.back() / "campaign.json")["shard"]["count"].get<int>(), 3);
    EXPECT_EQ(readJson(shard.back() / "summary.json")["shard"]["index"].get<int>(), i);
    EXPECT_EQ(readJson(shard.back() / "summary.json")["controllers"]["nominal"]["runs"].get<int>(), 2);
  }
  const std::string dirs = shard[0].string() + " " + shard[1].string() + " " + shard[2].string();
  const Output m = runRcbf("campaign merge " + dirs + " --no-plots --out " + merged.string());
  ASSERT_EQ(m.code, 0) << m.text;
  EXPECT_EQ(sortedLines(merged / "runs.csv"), sortedLines(whole / "runs.csv"));
  EXPECT_EQ(sortedLines(merged / "runs.csv").size(), 1u + 6u);
  const auto a = readJson(whole / "summary.json"), b = readJson(merged / "summary.json");
  EXPECT_EQ(a, b);  // rates, counts, intervals, config, version: all of it
  EXPECT_FALSE(b.contains("shard"));
  const auto& c = b["controllers"]["nominal"];
  const auto [lo, hi] = wilson(c["successes"].get<int>(), c["runs"].get<int>());
  EXPECT_NEAR(c["wilson95"][0].get<double>(), lo, 1e-12);
  EXPECT_NEAR(c["wilson95"][1].get<double>(), hi, 1e-12);

  // A foreign shard (another seed), a gap (a shard missing) and an overlap (a shard given twice): exit 2, one line.
  const fs::path foreign = tempDir("foreign"), out = tempDir("refused");
  ASSERT_EQ(runRcbf("campaign --runs 6 --seed 4 --controllers nominal --jobs 2 --no-plots --no-progress --shard 2/3 "
                    "--out " + foreign.string()).code, 0);
  struct Case {
    std::string dirs, needle;
  };
  const std::vector<Case> cases{
      {shard[0].string() + " " + shard[1].string() + " " + foreign.string(), "foreign shard: seed 4, expected 3"},
      {shard[0].string() + " " + shard[2].string(), "gap: run 1 (nominal) is in none of the 2 folders: shard 1/3"},
      {dirs + " " + shard[1].string(), "overlap: " + shard[1].string() + " is shard 1/3"},
  };
  for (const auto& k : cases) {
    const Output o = runRcbf("campaign merge " + k.dirs + " --no-plots --out " + out.string());
    EXPECT_EQ(o.code, 2) << k.dirs << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << o.text;
    EXPECT_NE(o.text.find(k.needle), std::string::npos) << o.text;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliShards, BadShardValuesExitTwoNamingTheFlag) {
  const fs::path dir = tempDir("bad");
  for (const char* v : {"3/3", "1/0", "a/b", "1", "-1/3", "0/7"}) {  // 0/7: more shards than the 6 runs
    const Output o = runRcbf(kCampaign + " --shard=" + v + " --out " + dir.string());
    EXPECT_EQ(o.code, 2) << v << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << v << "\n" << o.text;
    EXPECT_NE(o.text.find("--shard"), std::string::npos) << v << "\n" << o.text;
  }
  const Output s = runRcbf("stress --runs 2 --shard 2/2 --no-plots --no-progress --out " + dir.string());
  EXPECT_EQ(s.code, 2) << s.text;
  EXPECT_NE(s.text.find("--shard"), std::string::npos) << s.text;
  const Output n = runRcbf("campaign merge --out " + dir.string());  // no shard folders
  EXPECT_EQ(n.code, 2) << n.text;
  EXPECT_FALSE(fs::exists(dir / "runs.csv"));
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `rcbf stress --shard I/K` shards every scenario; `rcbf stress merge` joins three shards into what the unsharded
// suite writes (stress.json, stress.md, each scenario's campaign.json and summary.json byte for byte, its runs.csv
// rows), and refuses a missing scenario (a folder lost, or a shard of fewer scenarios), a foreign shard, an
// unfinished one, a gap and an overlap: one line, exit 2, nothing written.
TEST(CliShards, StressShardsMergedEqualTheWholeSuite) {
  const fs::path sc = tempDir("scenarios"), whole = tempDir("stress_whole");
  fs::create_directories(sc);
  std::ofstream(sc / "paper.yaml") << "base: config/experiment.yaml\nterrain: {stones: 3}\n";
  std::ofstream(sc / "mixed.yaml") << "base: config/experiment.yaml\nuncertainty:\n  load: {min: 0, max: 20}\n"
                                      "  terrain: {stones: 3, step_min: 0.3, step_max: 0.6}\n";
  const std::string args = "stress --runs 4 --seed 2 --controllers nominal,robust --jobs 2 --no-plots --no-progress "
                           "--scenario-dir " + sc.string();
  ASSERT_EQ(runRcbf(args + " --out " + whole.string()).code, 0);
  std::vector<fs::path> part;
  for (int i = 0; i < 3; ++i) {
    part.push_back(tempDir("stress_s" + std::to_string(i)));
    const Output o = runRcbf(args + " --shard " + std::to_string(i) + "/3 --out " + part.back().string());
    ASSERT_EQ(o.code, 0) << o.text;
    EXPECT_NE(o.text.find("stress shard " + std::to_string(i) + "/3: " + (i == 0 ? "8" : "4") + " new runs"),
              std::string::npos) << o.text;
    const auto j = readJson(part.back() / "stress.json");
    EXPECT_EQ(j["shard"], nlohmann::json({{"index", i}, {"count", 3}}));
    EXPECT_EQ(j["scenarios"]["mixed"]["controllers"]["robust"]["runs"].get<int>(), i == 0 ? 2 : 1);  // runs 0, 3
  }
  const std::string dirs = part[0].string() + " " + part[1].string() + " " + part[2].string();
  const fs::path merged = tempDir("stress_merged");
  const Output m = runRcbf("stress merge " + dirs + " --no-plots --out " + merged.string());
  ASSERT_EQ(m.code, 0) << m.text;
  EXPECT_NE(m.text.find("stress merge: 3 shards, 2 scenarios, 16 records"), std::string::npos) << m.text;
  EXPECT_EQ(readText(merged / "stress.json"), readText(whole / "stress.json"));
  EXPECT_EQ(readText(merged / "stress.md"), readText(whole / "stress.md"));
  EXPECT_FALSE(readJson(merged / "stress.json").contains("shard"));
  for (const char* s : {"paper", "mixed"}) {
    EXPECT_EQ(sortedLines(merged / s / "runs.csv"), sortedLines(whole / s / "runs.csv")) << s;
    EXPECT_EQ(sortedLines(merged / s / "runs.csv").size(), 1u + 8u) << s;
    EXPECT_EQ(readText(merged / s / "summary.json"), readText(whole / s / "summary.json")) << s;
    EXPECT_EQ(readText(merged / s / "campaign.json"), readText(whole / s / "campaign.json")) << s;
  }
  // The counts of stress.json are those of the merged rows.
  const auto j = readJson(merged / "stress.json");
  for (const char* s : {"paper", "mixed"}) {
    std::ifstream in(merged / s / "runs.csv");
    std::string line;
    std::getline(in, line);
    int ok = 0, n = 0;
    while (std::getline(in, line))
      if (line.find(",robust,") != std::string::npos) ++n, ok += line.find(",robust,1,") != std::string::npos;
    EXPECT_EQ(j["scenarios"][s]["controllers"]["robust"]["runs"].get<int>(), n) << s;
    EXPECT_EQ(j["scenarios"][s]["controllers"]["robust"]["successes"].get<int>(), ok) << s;
  }

  // Refusals. A shard that lost a scenario's folder, a shard of fewer scenarios, a shard of another seed, an
  // unfinished shard (no stress.json), a gap and an overlap.
  const fs::path lost = tempDir("stress_lost"), fewer = tempDir("stress_fewer"), foreign = tempDir("stress_foreign"),
                 unfinished = tempDir("stress_unfinished"), out = tempDir("stress_refused");
  fs::copy(part[2], lost, fs::copy_options::recursive);
  fs::remove_all(lost / "mixed");
  ASSERT_EQ(runRcbf(args + " --scenarios paper --shard 2/3 --out " + fewer.string()).code, 0);
  ASSERT_EQ(runRcbf("stress --runs 4 --seed 3 --controllers nominal,robust --jobs 2 --no-plots --no-progress "
                    "--scenario-dir " + sc.string() + " --shard 2/3 --out " + foreign.string()).code, 0);
  fs::copy(part[2], unfinished, fs::copy_options::recursive);
  fs::remove(unfinished / "stress.json");
  struct Case {
    std::string dirs, needle;
  };
  const std::string two = part[0].string() + " " + part[1].string() + " ";
  const std::vector<Case> cases{
      {two + lost.string(), lost.string() + ": missing scenario 'mixed' (its stress.json has it"},
      {two + fewer.string(), fewer.string() + ": missing scenario 'mixed' (its stress.json has paper, "},
      {fewer.string() + " " + two, part[0].string() + ": foreign shard: scenario 'mixed' is not in the suite paper"},
      {two + foreign.string(), foreign.string() + ": foreign shard: seed 3, expected 2"},
      {two + unfinished.string(), unfinished.string() + ": no stress.json"},
      {part[0].string() + " " + part[2].string(),
       "gap: run 1 (nominal) is in none of the 2 folders: shard 1/3 is missing"},
      {dirs + " " + part[1].string(), "overlap: " + (part[1] / "paper").string() + " is shard 1/3"},
  };
  for (const auto& k : cases) {
    const Output o = runRcbf("stress merge " + k.dirs + " --no-plots --out " + out.string());
    EXPECT_EQ(o.code, 2) << k.dirs << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << o.text;
    EXPECT_NE(o.text.find(k.needle), std::string::npos) << o.text;
  }
  EXPECT_FALSE(fs::exists(out));
  const Output none = runRcbf("stress merge --out " + out.string());  // no shard folders
  EXPECT_EQ(none.code, 2) << none.text;
  EXPECT_EQ(countLines(none.text), 1) << none.text;
  EXPECT_NE(none.text.find("stress merge: expected one or more shard folders"), std::string::npos) << none.text;
}

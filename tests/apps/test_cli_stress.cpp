// `rcbf stress` end to end on a small suite (two scenarios, three runs each, three stones): stress.json and
// stress.md agree with the runs, the Wilson intervals are recomputed, --resume adds nothing, `rcbf walk
// --campaign-seed --run` repeats a recorded run of a declared set, and bad scenarios get one line and exit 2.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;

Output runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

std::vector<std::map<std::string, std::string>> readCsv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::map<std::string, std::string> r;
    std::size_t i = 0;
    for (std::string c; std::getline(ls, c, ',') && i < head.size(); ++i) r[head[i]] = c;
    rows.push_back(r);
  }
  return rows;
}

// Two small scenarios in a fresh folder: the paper's set and a set that declares everything.
fs::path scenarios(const std::string& name) {
  const fs::path d = rcbf::testing::tempDir("rcbf_test_stress_", name);
  fs::create_directories(d);
  std::ofstream(d / "paper.yaml") << "base: config/experiment.yaml\nterrain: {stones: 3}\n";
  std::ofstream(d / "mixed.yaml") << "base: config/experiment.yaml\nuncertainty:\n  load: {min: 0, max: 20}\n"
                                     "  load_position: {min: 0, max: 0.63}\n  links: {mass: 0.1, inertia: 0.1, com: 0.1}\n"
                                     "  terrain: {stones: 3, step_min: 0.3, step_max: 0.6, width: 0.05}\n";
  return d;
}

double wilsonLo(int k, int n) {
  const double z = 1.959963984540054, p = static_cast<double>(k) / n;
  return (p + z * z / (2 * n) - z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n))) / (1 + z * z / n);
}

}  // namespace

TEST(CliStress, SmallSuiteWritesConsistentResults) {
  const fs::path sc = scenarios("suite"), out = rcbf::testing::tempDir("rcbf_test_stress_", "out");
  const std::string args = "stress --runs 3 --seed 2 --jobs 2 --no-plots --no-progress --scenario-dir " +
                           sc.string() + " --out " + out.string();
  const Output o = runRcbf(args);
  ASSERT_EQ(o.code, 0) << o.text;
  std::ifstream in(out / "stress.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["order"], nlohmann::json({"paper", "mixed"}));  // paper first, then the others
  EXPECT_EQ(j["seed"].get<int>(), 2);
  for (const char* s : {"paper", "mixed"}) {
    const auto rows = readCsv(out / s / "runs.csv");
    ASSERT_EQ(rows.size(), 9u) << s;  // 3 runs x nominal, robust, adaptive
    for (const char* c : {"nominal", "robust", "adaptive"}) {
      int ok = 0, n = 0;
      for (const auto& r : rows)
        if (r.at("controller") == c) ++n, ok += r.at("success") == "1";
      const auto& e = j["scenarios"][s]["controllers"][c];
      EXPECT_EQ(e["runs"].get<int>(), n);
      EXPECT_EQ(e["successes"].get<int>(), ok) << s << " " << c;
      EXPECT_NEAR(e["wilson95"][0].get<double>(), std::max(0.0, wilsonLo(ok, n)), 1e-12);
      int failed = 0;
      for (const auto& [reason, k] : e["failures"].items()) failed += k.get<int>();
      EXPECT_EQ(failed, n - ok);
    }
  }
  // The paper scenario draws at the torso COM without link errors; the mixed one records its draws.
  for (const auto& r : readCsv(out / "paper" / "runs.csv")) {
    EXPECT_EQ(std::stod(r.at("load_position")), 0.24);
    EXPECT_EQ(std::stod(r.at("link_error_max")), 0.0);
  }
  const auto mixed = readCsv(out / "mixed" / "runs.csv");
  for (const auto& r : mixed) {
    EXPECT_GT(std::stod(r.at("link_error_max")), 0.0);
    EXPECT_LE(std::stod(r.at("link_error_max")), 0.1);
  }
  std::ifstream md(out / "stress.md");
  std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| paper | load 5-15 kg at the torso COM; steps 0.35-0.55 m |"), std::string::npos) << text;
  EXPECT_NE(text.find("| mixed | load 0-20 kg at U[0, 0.63] m; links: mass +-10 %"), std::string::npos) << text;
  // --resume on a finished suite computes nothing and writes the same summary.
  const Output again = runRcbf(args + " --resume");
  ASSERT_EQ(again.code, 0) << again.text;
  std::ifstream in2(out / "stress.json");
  auto j2 = nlohmann::json::parse(in2);
  EXPECT_EQ(j2["scenarios"], j["scenarios"]);
  // `rcbf walk --campaign-seed --run` repeats a run of the mixed set from what runs.csv records.
  for (const auto& r : mixed) {
    if (r.at("controller") != "robust") continue;
    const fs::path w = rcbf::testing::tempDir("rcbf_test_stress_", "walk" + r.at("run"));
    const Output wo = runRcbf("walk --controller robust --no-plots --config " + (sc / "mixed.yaml").string() +
                              " --campaign-seed 2 --run " + r.at("run") + " --out " + w.string());
    ASSERT_TRUE(wo.code == 0 || wo.code == 1) << wo.text;
    std::ifstream sj(w / "summary.json");
    const auto s = nlohmann::json::parse(sj);
    EXPECT_EQ(s["seed"].get<std::uint64_t>(), std::stoull(r.at("seed")));
    EXPECT_EQ(s["load_kg"].get<double>(), std::stod(r.at("load")));
    EXPECT_EQ(s["model_options"]["load_position"].get<double>(), std::stod(r.at("load_position")));
    EXPECT_EQ(s["model_options"]["link_hash"].get<std::string>(), r.at("link_hash"));
    EXPECT_EQ(s["sim_time"].get<double>(), std::stod(r.at("sim_time")));
    EXPECT_EQ(s["success"].get<bool>(), r.at("success") == "1");
    // The same from the run seed alone (runs.csv's seed column).
    const Output ws = runRcbf("walk --controller robust --no-plots --draw --config " + (sc / "mixed.yaml").string() +
                              " --seed " + r.at("seed") + " --out " + w.string());
    EXPECT_NE(ws.text.find("hash " + r.at("link_hash")), std::string::npos) << ws.text;
  }
}

TEST(CliStress, BadScenariosGetOneLineAndExitTwo) {
  const fs::path sc = scenarios("bad"), out = rcbf::testing::tempDir("rcbf_test_stress_", "badout");
  std::ofstream(sc / "x.yaml") << "base: config/experiment.yaml\nuncertainty:\n  load: {min: 5, max: 3}\n";
  std::ofstream(sc / "y.yaml") << "base: config/experiment.yaml\nuncertainty: {links: {mass: 0.1, inertia: -0.2}}\n";
  std::ofstream(sc / "z.yaml") << "base: config/experiment.yaml\nuncertainty: {load_position: {min: 0.5, max: 0.2}}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"paper,x", "x.yaml: uncertainty.load.max: expected a value >= min (5), got 3"},
      {"y", "y.yaml: uncertainty.links.inertia: expected a relative error in [0, 0.5]"},
      {"z", "z.yaml: uncertainty.load_position.max: expected a value >= min (0.5), got 0.2"},
      {"nope", "--scenarios: no scenario 'nope'"},
      {"paper,paper", "--scenarios: 'paper' given twice"},
  };
  for (const auto& [names, message] : cases) {
    const Output o = runRcbf("stress --runs 2 --no-plots --no-progress --scenario-dir " + sc.string() +
                             " --scenarios " + names + " --out " + out.string());
    EXPECT_EQ(o.code, 2) << names << ": " << o.text;
    EXPECT_NE(o.text.find(message), std::string::npos) << names << ": " << o.text;
    EXPECT_EQ(std::count(o.text.begin(), o.text.end(), '\n'), 1) << o.text;
  }
  EXPECT_FALSE(fs::exists(out / "paper"));  // a bad file stops the suite before any run
  const Output w = runRcbf("walk --load-position 0.9 --no-plots --out " + out.string());
  EXPECT_EQ(w.code, 2);
  EXPECT_NE(w.text.find("--load-position: expected a value in [0, 0.63] m"), std::string::npos) << w.text;
}

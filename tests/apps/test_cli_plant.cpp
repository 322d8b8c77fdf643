// `--plant rigid|mujoco` on `rcbf walk` and `rcbf campaign` end to end: the MuJoCo walk writes trajectory.csv with the
// slip / stance_contact / swing_contact columns (what only a plant without a pin shows) and summary.json says which
// plant ran; the rigid walk's columns are those of a pin; runs.csv's plant and max_slip columns; a bad --plant is a
// one-line error naming the flag, exit 2.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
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

fs::path tempDir(const std::string& name) { return rcbf::testing::tempDir("rcbf_test_cli_plant_", name); }

int countLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, ',')) f.push_back(x);
  return f;
}

// A CSV file as columns by name (every cell as text).
struct Csv {
  std::vector<std::string> header;
  std::map<std::string, std::vector<std::string>> columns;
  std::size_t rows = 0;
  std::vector<double> numbers(const std::string& name) const {
    std::vector<double> v;
    for (const auto& s : columns.at(name)) v.push_back(std::stod(s));
    return v;
  }
};

Csv readCsv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) return c;
  c.header = split(line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    EXPECT_EQ(f.size(), c.header.size()) << p << ": " << line;
    for (std::size_t i = 0; i < f.size() && i < c.header.size(); ++i) c.columns[c.header[i]].push_back(f[i]);
    ++c.rows;
  }
  return c;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// A walk exits 0 (success) or 1 (it broke a constraint: a result); anything else is an error.
Output walk(const std::string& plant, const fs::path& dir) {
  return runRcbf("walk --controller robust --load 15 --seed 3 --no-plots" + (plant.empty() ? "" : " --plant " + plant) +
                 " --out " + dir.string());
}

TEST(CliPlant, MujocoWalkWritesTheContactColumnsAndNamesItsPlant) {
  const fs::path dir = tempDir("walk_mujoco");
  const Output o = walk("mujoco", dir);
  ASSERT_TRUE(o.code == 0 || o.code == 1) << o.text;
  EXPECT_NE(o.text.find("on the mujoco plant"), std::string::npos) << o.text;
  const nlohmann::json j = readJson(dir / "summary.json");
  EXPECT_EQ(j.at("plant"), "mujoco");
  EXPECT_EQ(j.at("config").at("plant").at("kind"), "mujoco");
  EXPECT_EQ(j.at("success").get<bool>(), o.code == 0);
  ASSERT_TRUE(j.contains("max_slip"));
  const Csv c = readCsv(dir / "trajectory.csv");
  for (const char* col : {"slip", "stance_contact", "swing_contact"})
    EXPECT_NE(std::find(c.header.begin(), c.header.end(), col), c.header.end()) << col;
  ASSERT_GT(c.rows, 100u);
  // one row a control sample; the sample that saw the walk end (finished, or a failed landing) is not written
  EXPECT_GE(j.at("control_steps").get<std::size_t>(), c.rows);
  EXPECT_LE(j.at("control_steps").get<std::size_t>(), c.rows + 1);
  const auto slip = c.numbers("slip"), stance = c.numbers("stance_contact"), swing = c.numbers("swing_contact");
  const auto step = c.numbers("step");
  double max_slip = 0.0;
  for (std::size_t i = 0; i < c.rows; ++i) {
    EXPECT_TRUE(stance[i] == 0.0 || stance[i] == 1.0) << i;
    EXPECT_TRUE(swing[i] == 0.0 || swing[i] == 1.0) << i;
    max_slip = std::max(max_slip, std::abs(slip[i]));
  }
  // A compliant foot creeps: some slip, below the 5 mm criterion unless that is what failed; the summary's maximum
  // is over the monitored samples (those outside impacts), so it is at most the column's.
  EXPECT_GT(max_slip, 0.0);
  EXPECT_LE(j.at("max_slip").get<double>(), max_slip + 1e-15);
  EXPECT_GT(j.at("max_slip").get<double>(), 0.0);
  // The swing foot touches the ground at each landing: swing_contact is set in the intervals around the step
  // changes (MuJoCo's touch-down at the force threshold, with the foot already in contact).
  if (step.back() >= 1.0) {
    const std::size_t first = static_cast<std::size_t>(std::find(step.begin(), step.end(), 1.0) - step.begin());
    ASSERT_GT(first, 0u);
    EXPECT_EQ(swing[first - 1], 1.0) << "the interval with the first touch-down";
  }
  EXPECT_EQ(*std::max_element(stance.begin(), stance.end()), 1.0);
}

TEST(CliPlant, RigidWalkHasAPinnedFoot) {
  const fs::path dir = tempDir("walk_rigid");
  const Output o = walk("rigid", dir);
  ASSERT_EQ(o.code, 0) << o.text;  // the 15 kg seed-3 robust walk of the README succeeds on the rigid plant
  const nlohmann::json j = readJson(dir / "summary.json");
  EXPECT_EQ(j.at("plant"), "rigid");
  EXPECT_EQ(j.at("max_slip").get<double>(), 0.0);
  const Csv c = readCsv(dir / "trajectory.csv");
  ASSERT_GT(c.rows, 100u);
  for (const double s : c.numbers("slip")) ASSERT_EQ(s, 0.0);
  for (const double s : c.numbers("stance_contact")) ASSERT_EQ(s, 1.0);
  for (const double s : c.numbers("swing_contact")) ASSERT_EQ(s, 0.0);
  // The default plant is the rigid one: the same summary without --plant (but for the wall time and version).
  const fs::path dflt = tempDir("walk_default");
  ASSERT_EQ(walk("", dflt).code, 0);
  nlohmann::json a = j, b = readJson(dflt / "summary.json");
  for (auto* x : {&a, &b}) x->erase("wall_time");
  EXPECT_EQ(a, b);
}

TEST(CliPlant, BadPlantIsAOneLineErrorNamingTheFlag) {
  const fs::path dir = tempDir("bad");
  for (const std::string& args : {"walk --plant bogus --out " + dir.string(),
                                  "walk --plant MuJoCo --out " + dir.string(),
                                  "campaign --runs 2 --plant bogus --no-progress --out " + dir.string()}) {
    const Output o = runRcbf(args);
    EXPECT_EQ(o.code, 2) << args << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << args << "\n" << o.text;
    EXPECT_NE(o.text.find("--plant: expected rigid or mujoco"), std::string::npos) << args << "\n" << o.text;
  }
  EXPECT_FALSE(fs::exists(dir / "runs.csv"));
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
}

// The config's side: a loosened slip limit and an unknown plant kind are refused with the key named, exit 2.
TEST(CliPlant, LooseSlipLimitAndBadPlantKindInAConfigExitTwo) {
  const fs::path dir = tempDir("bad_config");
  fs::create_directories(dir);
  { std::ofstream(dir / "slip.yaml") << "failure: {slip_max: 0.006}\n"; }
  { std::ofstream(dir / "kind.yaml") << "plant: {kind: bullet}\n"; }
  struct Case {
    std::string args, needle;
  };
  for (const Case& c : std::vector<Case>{
           {"walk --config " + (dir / "slip.yaml").string() + " --out " + dir.string(), "failure.slip_max"},
           {"campaign --runs 2 --no-progress --config " + (dir / "slip.yaml").string() + " --out " + dir.string(),
            "failure.slip_max"},
           {"walk --config " + (dir / "kind.yaml").string() + " --out " + dir.string(), "plant.kind"}}) {
    const Output o = runRcbf(c.args);
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << c.args << "\n" << o.text;
    EXPECT_NE(o.text.find(c.needle), std::string::npos) << c.args << "\n" << o.text;
  }
}

TEST(CliPlant, MujocoCampaignRecordsThePlantOfEveryRun) {
  const fs::path dir = tempDir("campaign_mujoco");
  const Output o =
      runRcbf("campaign --plant mujoco --runs 2 --seed 1 --jobs 2 --no-plots --no-progress --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.text;
  const Csv c = readCsv(dir / "runs.csv");
  ASSERT_EQ(c.rows, 4u);  // 2 runs x nominal, robust
  for (const auto& p : c.columns.at("plant")) EXPECT_EQ(p, "mujoco");
  double slip = 0.0;
  for (const double s : c.numbers("max_slip")) {
    EXPECT_GE(s, 0.0);
    slip = std::max(slip, s);
  }
  EXPECT_GT(slip, 0.0);  // a compliant foot creeps
  const nlohmann::json j = readJson(dir / "summary.json");
  EXPECT_EQ(j.at("config").at("plant").at("kind"), "mujoco");
  // The same draws on the rigid plant: plant = rigid, no slip.
  const fs::path rdir = tempDir("campaign_rigid");
  ASSERT_EQ(runRcbf("campaign --runs 2 --seed 1 --jobs 2 --no-plots --no-progress --out " + rdir.string()).code, 0);
  const Csv r = readCsv(rdir / "runs.csv");
  ASSERT_EQ(r.rows, 4u);
  for (const auto& p : r.columns.at("plant")) EXPECT_EQ(p, "rigid");
  for (const double s : r.numbers("max_slip")) EXPECT_EQ(s, 0.0);
  // Same draws: the seed and load columns agree row by row once sorted the same way.
  auto key = [](const Csv& x) {
    std::vector<std::string> k;
    for (std::size_t i = 0; i < x.rows; ++i)
      k.push_back(x.columns.at("run")[i] + "," + x.columns.at("controller")[i] + "," + x.columns.at("seed")[i] + "," +
                  x.columns.at("load")[i]);
    std::sort(k.begin(), k.end());
    return k;
  };
  EXPECT_EQ(key(c), key(r));
}

}  // namespace

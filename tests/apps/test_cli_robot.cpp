// `rcbf robot init` on a small grid (3 gaits, a short optimiser budget, a tiny bounds fit): the files exist, the
// config names them with the terrain and loads scaled to the robot, and `rcbf walk` reads the config, its gaits and
// its bounds and walks the robust controller on it.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

rcbf::testing::CommandOutput runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

std::string readText(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

TEST(CliRobot, InitSmallGridOnTheCompactBiped) {
  const fs::path dir = rcbf::testing::tempDir("rcbf_test_cli_", "robot");
  fs::remove_all(dir);
  // compact: legs 0.66 m, 34.8 kg; terrain 0.29..0.455 m (0.35, 0.55 m x 0.825), loads 5.4..16.3 kg (x 34.8 / 32).
  const auto o = runRcbf("robot init --model models/compact.urdf --out " + dir.string() +
                         " --steps-from 0.28 --steps-to 0.46 --step-count 3 --max-seconds 20 --bounds-walks 1"
                         " --bounds-load-steps 1 --bounds-passes 0 --coverage-draws 0");
  ASSERT_EQ(o.code, 0) << o.text;
  EXPECT_NE(o.text.find("library: 3 of 3 gaits feasible, 0.28..0.46 m; terrain 0.29..0.455 m, load 5.4..16.3 kg"),
            std::string::npos)
      << o.text;
  for (const char* f : {"gaits/rabbit_0.28.yaml", "gaits/rabbit_0.37.yaml", "gaits/rabbit_0.46.yaml",
                        "gaits/feasibility.txt", "bounds.yaml", "experiment.yaml", "scenarios/paper.yaml"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  const std::string cfg = readText(dir / "experiment.yaml");
  for (const char* key : {"step_min: 0.28999999999999998", "step_max: 0.45500000000000002", "min: 5.4000000000000004",
                          "max: 16.300000000000001", "R1: 0.41000000000000003", "hip_height_min: 0.41000000000000003",
                          "models/compact.urdf"})
    EXPECT_NE(cfg.find(key), std::string::npos) << key << "\n" << cfg;
  EXPECT_NE(cfg.find((dir / "gaits/rabbit_0.46.yaml").string()), std::string::npos) << cfg;
  EXPECT_NE(cfg.find((dir / "bounds.yaml").string()), std::string::npos) << cfg;

  // The config reads (validated), with its gaits and bounds: one walk of the robust controller on terrain seed 1.
  const fs::path walk = dir / "walk";
  const auto w = runRcbf("walk --config " + (dir / "experiment.yaml").string() +
                         " --controller robust --seed 1 --load 10 --no-plots --out " + walk.string());
  EXPECT_NE(w.code, 2) << w.text;
  const nlohmann::json s = nlohmann::json::parse(readText(walk / "summary.json"));
  EXPECT_EQ(s.at("config").at("terrain").at("step_max").get<double>(), 0.455);
  fs::remove_all(dir);
}

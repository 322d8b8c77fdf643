// `rcbf model` with URDF: a URDF model reads as its YAML twin, --yaml and --urdf write files that read back to the
// same model, and the second biped's summary is JSON with its joint map.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;

Output runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

nlohmann::json summary(const std::string& model) {
  const Output o = runRcbf("model --json --model " + model);
  EXPECT_EQ(o.code, 0) << o.text;
  return nlohmann::json::parse(o.text.substr(o.text.find('{')));
}

}  // namespace

// models/rabbit.urdf -> YAML -> URDF -> YAML: every summary equals models/rabbit.yaml's (but the file name).
TEST(CliModel, UrdfAndYamlRoundTrip) {
  const fs::path dir = rcbf::testing::tempDir("rcbf_test_cli_", "urdf");
  fs::create_directories(dir);
  const std::string yaml = (dir / "rabbit.yaml").string(), urdf = (dir / "rabbit.urdf").string(),
                    yaml2 = (dir / "again.yaml").string();
  const std::string source = std::string(RCBF_SOURCE_DIR) + "/models/";
  ASSERT_EQ(runRcbf("model --model " + source + "rabbit.urdf --yaml " + yaml).code, 0);
  ASSERT_EQ(runRcbf("model --model " + yaml + " --urdf " + urdf).code, 0);
  ASSERT_EQ(runRcbf("model --model " + urdf + " --yaml " + yaml2).code, 0);
  nlohmann::json reference = summary(source + "rabbit.yaml");
  reference.erase("file");
  for (const std::string& f : {source + "rabbit.urdf", yaml, urdf, yaml2}) {
    nlohmann::json j = summary(f);
    j.erase("file");
    j.erase("urdf");
    EXPECT_EQ(j, reference) << f;
  }
  EXPECT_EQ(summary(urdf).at("urdf").at("joints").at(0).at("name"), "hip_1");
}

// The second biped, found in the data folder, with its joint map and the knee limits in model coordinates.
TEST(CliModel, CompactBipedJson) {
  const nlohmann::json j = summary("models/compact.urdf");
  EXPECT_EQ(j.at("model"), "compact");
  EXPECT_NEAR(j.at("robot_mass_kg").get<double>(), 34.8, 1e-12);
  EXPECT_EQ(j.at("links").at(1).at("length_m"), 0.3);
  EXPECT_EQ(j.at("links").at(2).at("length_m"), 0.36);
  const nlohmann::json& knee = j.at("urdf").at("joints").at(2);
  EXPECT_EQ(knee.at("name"), "knee_a");
  EXPECT_EQ(knee.at("coordinate"), "q41");
  EXPECT_EQ(knee.at("sign"), -1.0);
  EXPECT_EQ(knee.at("lower_rad"), -0.05);
  EXPECT_EQ(knee.at("upper_rad"), 2.5);
}

// The model file: the default RABBIT parameters, and one-line errors naming the file, key and expectation.
#include "../../common/data_root.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace {

using namespace rcbf::model;
using namespace rcbf::walking;

const char* kGood = R"(name: test
gravity: 9.81
links:
  torso: {mass: 12.0, length: 0.63, inertia: 1.33, com: 0.24}
  femur: {mass: 6.8, length: 0.40, inertia: 0.47, com: 0.11}
  tibia: {mass: 3.2, length: 0.40, inertia: 0.20, com: 0.24}
actuators: {gear_ratio: 50, rotor_inertia: 3.32e-4}
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// The message of the std::invalid_argument thrown by parseModel (empty if none).
std::string error(const std::string& yaml) {
  try {
    parseModel(yaml, "broken.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, DefaultIsThe32KgRabbit) {
  const Description d = loadModel(defaultModelPath());
  EXPECT_EQ(d.name, "rabbit");
  EXPECT_DOUBLE_EQ(d.totalMass(), 32.0);
  EXPECT_DOUBLE_EQ(d.torso.mass, 12.0);
  EXPECT_DOUBLE_EQ(d.torso.length, 0.63);
  EXPECT_DOUBLE_EQ(d.torso.inertia, 1.33);
  EXPECT_DOUBLE_EQ(d.torso.com, 0.24);
  EXPECT_DOUBLE_EQ(d.femur.mass, 6.8);
  EXPECT_DOUBLE_EQ(d.femur.com, 0.11);
  EXPECT_DOUBLE_EQ(d.tibia.inertia, 0.20);
  EXPECT_DOUBLE_EQ(d.tibia.com, 0.24);
  EXPECT_DOUBLE_EQ(d.gravity, 9.81);
  EXPECT_DOUBLE_EQ(d.actuators.gear_ratio, 50.0);
  EXPECT_NEAR(d.actuators.reflectedInertia(), 0.83, 1e-12);
  EXPECT_EQ(d.source, defaultModelPath());
}

TEST(ModelFile, GoodStringParses) { EXPECT_EQ(error(kGood), ""); }

TEST(ModelFile, MissingField) {
  EXPECT_EQ(error(replaced("inertia: 0.47, ", "")),
            "broken.yaml: links.femur.inertia: missing (expected a number >= 0 (kg m^2))");
  EXPECT_EQ(error(replaced("gravity: 9.81\n", "")), "broken.yaml: gravity: missing (expected a number > 0 (m/s^2))");
}

TEST(ModelFile, NegativeMass) {
  EXPECT_EQ(error(replaced("mass: 6.8", "mass: -6.8")),
            "broken.yaml: links.femur.mass: expected a number > 0 (kg), got -6.8");
}

TEST(ModelFile, ZeroLength) {
  EXPECT_EQ(error(replaced("length: 0.63", "length: 0")),
            "broken.yaml: links.torso.length: expected a number > 0 (m), got 0");
}

TEST(ModelFile, UnknownKey) {
  EXPECT_EQ(error(replaced("com: 0.11}", "com: 0.11, colour: red}")),
            "broken.yaml: links.femur.colour: unknown key (expected one of mass, length, inertia, com)");
  EXPECT_EQ(error(std::string(kGood) + "feet: 2\n"),
            "broken.yaml: feet: unknown key (expected one of name, gravity, links, actuators)");
}

TEST(ModelFile, InconsistentValues) {
  EXPECT_EQ(error(replaced("com: 0.24}\nactuators", "com: 0.5}\nactuators")),
            "broken.yaml: links.tibia.com: expected a number in [0, length] (m), got 0.5");
  EXPECT_EQ(error(replaced("mass: 3.2", "mass: heavy")), "broken.yaml: links.tibia.mass: expected a number > 0 (kg)");
  EXPECT_EQ(error(replaced("rotor_inertia: 3.32e-4", "rotor_inertia: -1")),
            "broken.yaml: actuators.rotor_inertia: expected a number >= 0 (kg m^2), got -1");
}

TEST(ModelFile, SyntaxErrorNamesTheLine) {
  const std::string msg = error("name: x\nlinks: [1, 2\n");
  EXPECT_EQ(msg.rfind("broken.yaml: YAML syntax error at line ", 0), 0u) << msg;
}

TEST(ModelFile, OneLineMessages) {
  for (const std::string& bad : {replaced("mass: 6.8", "mass: -6.8"), replaced("inertia: 0.47, ", ""),
                                 std::string("name: x\nlinks: [1, 2\n"), std::string("- just\n- a list\n")}) {
    const std::string msg = error(bad);
    EXPECT_FALSE(msg.empty());
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(ModelFile, FilesAreNamedInMessages) {
  const std::string path = std::string(RCBF_BINARY_DIR) + "/test_model_negative_mass.yaml";
  std::ofstream(path) << replaced("mass: 12.0", "mass: -1");
  try {
    loadModel(path);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), path + ": links.torso.mass: expected a number > 0 (kg), got -1");
  }
  EXPECT_THROW(loadModel("/nonexistent/model.yaml"), std::invalid_argument);
}

}  // namespace

// Experiment config key controller.post_impact_correction: default, both values, YAML/JSON round trip, and a
// one-line error naming the key for a non-boolean value (mirrors test_campaign_config.cpp).
#include "rcbf/walking/experiment_config.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

using namespace rcbf::walking;

namespace {
std::string errorOf(const std::string& yaml) {
  try {
    parseExperimentConfig(yaml, "test.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ConfigCorrection, DefaultsToTrue) {
  EXPECT_TRUE(parseExperimentConfig("", "empty").controller.post_impact_correction);
  EXPECT_TRUE(parseExperimentConfig("controller: {eps: 0.2}", "other").controller.post_impact_correction);
  EXPECT_TRUE(ControllerTuning{}.post_impact_correction);
}

TEST(ConfigCorrection, ParsesAndRoundTrips) {
  for (const bool value : {false, true}) {
    const std::string text = std::string("controller: {post_impact_correction: ") + (value ? "true" : "false") +
                             ", gamma: 60}\n";
    const ExperimentConfig c = parseExperimentConfig(text, "in.yaml");
    EXPECT_EQ(c.controller.post_impact_correction, value);
    EXPECT_EQ(c.controller.gamma, 60);  // the neighbouring keys still parse
    const std::string yaml = toYaml(c);
    EXPECT_NE(yaml.find(std::string("post_impact_correction: ") + (value ? "true" : "false")), std::string::npos)
        << yaml;
    const ExperimentConfig d = parseExperimentConfig(yaml, "out.yaml");
    EXPECT_EQ(d.controller.post_impact_correction, value);
    EXPECT_EQ(toYaml(d), yaml);
    EXPECT_NE(toJson(c).find(std::string("\"post_impact_correction\":") + (value ? "true" : "false")),
              std::string::npos)
        << toJson(c);
  }
}

TEST(ConfigCorrection, NonBooleanIsAnErrorNamingTheKey) {
  for (const char* bad : {"maybe", "2", "0.5", "[true]"}) {
    const std::string msg = errorOf(std::string("controller: {post_impact_correction: ") + bad + "}");
    EXPECT_NE(msg.find("test.yaml"), std::string::npos) << bad << ": " << msg;
    EXPECT_NE(msg.find("controller.post_impact_correction"), std::string::npos) << bad << ": " << msg;
    EXPECT_NE(msg.find("expected true or false"), std::string::npos) << bad << ": " << msg;
  }
  // A misspelt key is rejected, not silently ignored.
  EXPECT_NE(errorOf("controller: {post_impact_corection: false}").find("controller.post_impact_corection: unknown key"),
            std::string::npos);
}

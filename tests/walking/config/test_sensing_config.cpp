// The `sensing:` section (sensing_config.hpp): read, checked field by field, written back exactly, and each run's
// draw: within the declared levels, a function of the run seed alone, the top error only on a terrain with heights.
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/config/experiment_config.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace rcbf::walking;

namespace {

const char* kFull = R"(sensing:
  encoders: {counts: 16384, noise: 0.0001}
  torso: {noise_deg: 0.2, bias_deg: 0.5}
  velocity: {estimate: true, method: observer, filter: 0.005, bandwidth: 100, predict: true}
  delay: 1
  actuator: {lag: 0.003, gain: 0.05}
  perception: {x: 0.02, z: 0.01}
)";

TEST(SensingConfig, ReadsEveryKeyAndWritesItBack) {
  const ExperimentConfig c = parseExperimentConfig(kFull, "<full>");
  const SensingSettings& s = c.sensing;
  EXPECT_EQ(s.encoder_counts, 16384);
  EXPECT_EQ(s.encoder_noise, 0.0001);
  EXPECT_EQ(s.torso_noise_deg, 0.2);
  EXPECT_EQ(s.torso_bias_deg, 0.5);
  EXPECT_TRUE(s.estimate_velocity);
  EXPECT_EQ(s.estimator, SensingSettings::Estimator::Observer);
  EXPECT_EQ(s.observer_bandwidth, 100.0);
  EXPECT_TRUE(s.predict);
  EXPECT_EQ(s.delay, 1);
  EXPECT_EQ(s.actuator_lag, 0.003);
  EXPECT_EQ(s.actuator_gain, 0.05);
  EXPECT_EQ(s.stone_x, 0.02);
  EXPECT_EQ(s.stone_z, 0.01);
  EXPECT_TRUE(s.enabled() && s.measures() && s.perceives());
  const std::string once = toYaml(c);
  EXPECT_EQ(toYaml(parseExperimentConfig(once, "<again>")), once);
  EXPECT_NE(toJson(c).find("\"sensing\""), std::string::npos);
  // Off: not written (the records of configs without it stay as they were).
  const ExperimentConfig off = parseExperimentConfig("", "<empty>");
  EXPECT_FALSE(off.sensing.enabled());
  EXPECT_EQ(toYaml(off).find("sensing"), std::string::npos);
  EXPECT_EQ(toJson(off).find("sensing"), std::string::npos);
}

void refused(const std::string& yaml, const std::string& field) {
  try {
    parseExperimentConfig(yaml, "<bad>");
    ADD_FAILURE() << "accepted: " << yaml;
  } catch (const rcbf::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(SensingConfig, RefusesBadValuesNamingTheField) {
  refused("sensing: {torso: {noise_deg: -0.2}}", "sensing.torso.noise_deg: expected a value in [0, 5) deg RMS");
  refused("sensing: {encoders: {counts: -1}}", "sensing.encoders.counts");
  refused("sensing: {delay: 11}", "sensing.delay: expected an integer in [0, 10]");
  refused("sensing: {delay: -1}", "sensing.delay");
  refused("sensing: {actuator: {lag: 0.0005}}", "sensing.actuator.lag: expected 0 (none) or a time constant in [0.001");
  refused("simulation: {control_period: 0.002}\nsensing: {actuator: {lag: 0.0015}}", "in [0.002, 1] s");
  refused("sensing: {actuator: {gain: 1.5}}", "sensing.actuator.gain");
  refused("sensing: {velocity: {bandwidth: 5000}}", "sensing.velocity.bandwidth");
  refused("sensing: {velocity: {method: kalman}}", "sensing.velocity.method: expected difference or observer");
  refused("sensing: {perception: {z: -0.01}}", "sensing.perception.z");
  refused("sensing: {imu: {noise_deg: 0.2}}", "sensing.imu: unknown key");
  refused("sensing: {torso: {noise: 0.2}}", "sensing.torso.noise: unknown key");
  refused("sensing: {velocity: {bias: true}}", "sensing.velocity.bias: expected false unless velocity.estimate is true");
}

TEST(SensingConfig, DrawsWithinTheLevelsFromTheRunSeedAlone) {
  const SensingSettings s = parseExperimentConfig(kFull, "<full>").sensing;
  TerrainSettings flat, heights;
  heights.height_min = -0.05;
  heights.height_max = 0.05;
  const SensingDraw a = drawSensing(12345, s, flat), b = drawSensing(12345, s, flat), h = drawSensing(12345, s, heights);
  EXPECT_EQ(a.torso_bias, b.torso_bias);
  EXPECT_EQ(a.gain_error, b.gain_error);
  EXPECT_EQ(a.stone_error, b.stone_error);
  EXPECT_LE(std::abs(a.torso_bias), 0.5 * 3.14159265358979323846 / 180.0);
  EXPECT_LE(a.gainErrorMax(), 0.05);
  ASSERT_EQ(a.stone_error.size(), static_cast<std::size_t>(flat.stones) + 1);
  for (std::size_t k = 0; k < a.stone_error.size(); ++k) {
    EXPECT_LE(std::abs(a.stone_error[k][0]), 0.02);
    EXPECT_EQ(a.stone_error[k][1], 0.0);                 // flat: no top error
    EXPECT_EQ(h.stone_error[k][0], a.stone_error[k][0]);  // the same centre errors
    EXPECT_LE(std::abs(h.stone_error[k][1]), 0.01);
  }
  EXPECT_GT(h.stoneErrorMax(1), 0.0);
  EXPECT_GT(a.stoneErrorMax(0), 0.01);
  EXPECT_NE(drawSensing(12346, s, flat).torso_bias, a.torso_bias);
  EXPECT_FALSE(drawSensing(1, SensingSettings{}, flat).on);
}

}  // namespace

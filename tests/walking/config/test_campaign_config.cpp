// Experiment config: defaults, round trip through YAML, and one-line errors that name the key.
#include "../../common/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/robot/model_file.hpp"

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
// The same, then checked against the model file's limits (ExperimentConfig::validateFor).
std::string modelErrorOf(const std::string& yaml) {
  try {
    const ExperimentConfig c = parseExperimentConfig(yaml, "test.yaml");
    c.validateFor(loadModel(rcbf::resolveDataPath(c.model)));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ExperimentConfig, EmptyTextGivesThePaperDefaults) {
  const ExperimentConfig c = parseExperimentConfig("", "empty");
  EXPECT_EQ(c.terrain.stones, 10);
  EXPECT_EQ(c.terrain.width, 0.05);
  EXPECT_EQ(c.failure.normal_min, 0.1);
  EXPECT_EQ(c.failure.friction, 0.8);
  EXPECT_EQ(c.controller.torque_limit, 150.0);
  EXPECT_EQ(c.load_min, 5.0);
  EXPECT_EQ(c.load_max, 15.0);
}

// The built-in defaults are the committed experiment (config/experiment.yaml): a program that builds an
// ExperimentConfig{} runs the tuned experiment, not a stale one.
TEST(ExperimentConfig, DefaultsEqualTheCommittedConfigFile) {
  ExperimentConfig file = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  ExperimentConfig defaults = parseExperimentConfig("", "empty");
  file.source = defaults.source = "";
  EXPECT_EQ(toYaml(defaults), toYaml(file));
}

TEST(ExperimentConfig, YamlRoundTripKeepsEveryValue) {
  ExperimentConfig c = parseExperimentConfig(
      "controller: {eps: 0.2, p: 300, gamma: 70, gamma_b: 40, reciprocal: true}\n"
      "barriers: {R1: 0.7, clearance: 0.03, inset: 0.004}\n"
      "terrain: {stones: 6, step_min: 0.4, step_max: 0.5, width: 0.06}\n"
      "load: {min: 2, max: 12, position: 0.3}\n"
      "gaits: [a.yaml, b.yaml]\n"
      "failure: {time_limit: 5, friction: 0.7}\n",
      "in.yaml");
  const ExperimentConfig d = parseExperimentConfig(toYaml(c), "out.yaml");
  EXPECT_EQ(d.controller.eps, 0.2);
  EXPECT_EQ(d.controller.p, 300);
  EXPECT_EQ(d.controller.gamma, 70);
  EXPECT_EQ(d.controller.gamma_b, 40);
  EXPECT_TRUE(d.controller.reciprocal);
  EXPECT_EQ(d.barriers.R1, 0.7);
  EXPECT_EQ(d.barriers.clearance, 0.03);
  EXPECT_EQ(d.barriers.inset, 0.004);
  EXPECT_EQ(d.terrain.stones, 6);
  EXPECT_EQ(d.terrain.width, 0.06);
  ASSERT_TRUE(d.load_position.has_value());
  EXPECT_EQ(*d.load_position, 0.3);
  EXPECT_EQ(d.load_min, 2);
  ASSERT_EQ(d.gaits.files.size(), 2u);
  EXPECT_EQ(d.gaits.files[1], "b.yaml");
  EXPECT_EQ(d.failure.time_limit, 5);
  EXPECT_EQ(d.failure.friction, 0.7);
  EXPECT_EQ(toYaml(c), toYaml(d));
}

TEST(ExperimentConfig, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(errorOf("controller: {eps: 1.5}").find("test.yaml: controller.eps: expected a value in (0, 1)"),
            std::string::npos);
  EXPECT_NE(errorOf("controller: {epsilon: 0.1}").find("controller.epsilon: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("terrain: {width: abc}").find("terrain.width: expected a number, got 'abc'"), std::string::npos);
  EXPECT_NE(errorOf("colour: red").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("a: [1, 2").find("YAML syntax error"), std::string::npos);
  EXPECT_NE(errorOf("gaits: []").find("gaits"), std::string::npos);
}

// fuzz_config (corpus/config/crash-cr-in-bounds): a carriage return inside a path read, was written back unquoted
// by yaml-cpp's emitter and read back as another path. Paths refuse control characters, naming the key.
TEST(ExperimentConfig, PathsWithControlCharactersAreRefusedNamingTheKey) {
  EXPECT_NE(errorOf("bounds: conco\r\r\r").find("test.yaml: bounds: expected a path without control characters "
                                                  "(found byte 0x0d)"),
            std::string::npos);
  EXPECT_NE(errorOf("model: \"a\\tb.yaml\"").find("model: expected a path without control characters (found "
                                                   "byte 0x09)"),
            std::string::npos);
  EXPECT_NE(errorOf("gaits: [\"g\\x01.yaml\"]").find("gaits: expected a path without control"), std::string::npos);
  EXPECT_NE(errorOf("adaptive: {grid: \"g\\x7f\"}").find("adaptive.grid: expected a path without control"),
            std::string::npos);
  EXPECT_NO_THROW(parseExperimentConfig("bounds: \"bounds/my file (v2).yaml\"", "test.yaml"));
}

TEST(ExperimentConfig, FailureCriteriaCannotBeLoosened) {
  EXPECT_NE(errorOf("failure: {friction: 0.9}").find("never loosened"), std::string::npos);
  EXPECT_NE(errorOf("failure: {normal_min: 0.05}").find("never loosened"), std::string::npos);
  EXPECT_NO_THROW(parseExperimentConfig("failure: {friction: 0.7, normal_min: 0.2}", "tight"));
  EXPECT_NE(errorOf("controller: {torque_limit: 200}").find("controller.torque_limit"), std::string::npos);
}

TEST(ExperimentConfig, MissingFileIsAClearError) {
  EXPECT_THROW(loadExperimentConfig("/nonexistent/experiment.yaml"), std::invalid_argument);
}

// controller.post_impact_correction: default, both values, YAML/JSON round trip, one-line error for a
// non-boolean value.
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

// The adaptive controller's section: read, round-tripped, and each bad value named.
TEST(ConfigAdaptive, ParsesRoundTripsAndNamesBadValues) {
  const ExperimentConfig c = parseExperimentConfig(
      "adaptive: {grid: g, masses: [0, 10], positions: [0.1], estimate_after: 0.2, mid_step_switch: false, "
      "estimated_model: true, oracle: true}\n",
      "in.yaml");
  const ExperimentConfig d = parseExperimentConfig(toYaml(c), "out.yaml");
  EXPECT_EQ(d.adaptive.grid, "g");
  EXPECT_EQ(d.adaptive.masses, (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(d.adaptive.positions, (std::vector<double>{0.1}));
  EXPECT_EQ(d.adaptive.estimate_after, 0.2);
  EXPECT_FALSE(d.adaptive.mid_step_switch);
  EXPECT_TRUE(d.adaptive.estimated_model);
  EXPECT_TRUE(d.adaptive.oracle);
  EXPECT_EQ(toYaml(c), toYaml(d));
  EXPECT_NE(errorOf("adaptive: {masses: [0, 5, 3]}").find("test.yaml: adaptive.masses: expected increasing values"),
            std::string::npos);
  // Within the torso of the config's model file (0.63 m for RABBIT), checked against the model.
  EXPECT_EQ(errorOf("adaptive: {positions: [0, 0.9]}"), "");
  EXPECT_NE(modelErrorOf("adaptive: {positions: [0, 0.9]}")
                .find("test.yaml: adaptive.positions: expected a value in [0, 0.63] m (along the torso of "
                      "models/rabbit.yaml from the hip), got 0.9"),
            std::string::npos);
  EXPECT_NE(modelErrorOf("load: {position: 0.7}").find("load.position: expected a value in [0, 0.63] m"),
            std::string::npos);
  EXPECT_NE(errorOf("adaptive: {estimate_after: 0}").find("adaptive.estimate_after: expected a value in (0, 1] s"),
            std::string::npos);
  EXPECT_NE(errorOf("adaptive: {masses: abc}").find("adaptive.masses: expected a list of numbers"), std::string::npos);
  EXPECT_NE(errorOf("adaptive: {speed: 1}").find("adaptive.speed: unknown key"), std::string::npos);
  // The design load of the first step: the set's lightest mass at its lowest position.
  const ExperimentConfig e = parseExperimentConfig("load: {min: 3, max: 12, position: 0.4}\n", "in.yaml");
  EXPECT_EQ(designLoad(e, 0.24), (std::pair<double, double>{3.0, 0.4}));
  EXPECT_EQ(designLoad(ExperimentConfig{}, 0.24), (std::pair<double, double>{5.0, 0.24}));
}

// A design load given in the config replaces the set's (for one configuration made for a union set).
TEST(ConfigAdaptive, DesignLoadOverridesTheSetsAndNamesBadValues) {
  const ExperimentConfig c =
      parseExperimentConfig("load: {min: 5, max: 15}\nadaptive: {design_load: {mass: 0, position: 0.1}}\n", "in.yaml");
  EXPECT_EQ(designLoad(c, 0.24), (std::pair<double, double>{0.0, 0.1}));
  const ExperimentConfig d = parseExperimentConfig(toYaml(c), "out.yaml");
  ASSERT_TRUE(d.adaptive.design_load.has_value());
  EXPECT_EQ(*d.adaptive.design_load, (std::pair<double, double>{0.0, 0.1}));
  EXPECT_NE(errorOf("adaptive: {design_load: {mass: -1, position: 0}}").find("adaptive.design_load.mass"),
            std::string::npos);
  EXPECT_NE(modelErrorOf("adaptive: {design_load: {mass: 1, position: 0.9}}").find("adaptive.design_load.position"),
            std::string::npos);
  EXPECT_NE(errorOf("adaptive: {design_load: 3}").find("adaptive.design_load: expected {mass: KG, position: M}"),
            std::string::npos);
}

// The compliant-contact switches controller.project_velocity and barriers.exit_line (docs/mujoco.md "The
// controller's state", footstep_barriers.hpp), default true, and the QP form controller.viol_variables, default
// false: both values parse and round-trip through YAML and JSON, a non-boolean is one line naming the key.
TEST(ConfigContactSwitches, DefaultParseRoundTripAndErrors) {
  struct Key {
    const char* section;
    const char* key;
    bool (*get)(const ExperimentConfig&);
  };
  const Key keys[] = {
      {"controller", "project_velocity", [](const ExperimentConfig& c) { return c.controller.project_velocity; }},
      {"barriers", "exit_line", [](const ExperimentConfig& c) { return c.barriers.exit_line; }},
      {"controller", "viol_variables", [](const ExperimentConfig& c) { return c.controller.viol_variables; }}};
  for (const Key& k : keys) {
    const std::string name = std::string(k.section) + "." + k.key;
    // Defaults: the two contact switches on, the QP in its substituted form (viol_variables false).
    EXPECT_EQ(k.get(parseExperimentConfig("", "empty")), std::string(k.key) != "viol_variables") << name;
    for (const bool value : {false, true}) {
      const std::string text = std::string(k.section) + ": {" + k.key + ": " + (value ? "true" : "false") + "}\n";
      const ExperimentConfig c = parseExperimentConfig(text, "in.yaml");
      EXPECT_EQ(k.get(c), value) << name;
      const std::string yaml = toYaml(c);
      const ExperimentConfig d = parseExperimentConfig(yaml, "out.yaml");
      EXPECT_EQ(k.get(d), value) << name << "\n" << yaml;
      EXPECT_NE(toJson(c).find(std::string("\"") + k.key + "\":" + (value ? "true" : "false")), std::string::npos)
          << name;
    }
    const std::string msg = errorOf(std::string(k.section) + ": {" + k.key + ": maybe}");
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected true or false"), std::string::npos) << msg;
  }
}

// Stones at different heights: the keys read in both spellings and in uncertainty.terrain, written back exactly,
// and absent from a flat config's text.
TEST(ExperimentConfig, TerrainHeightKeysRoundTrip) {
  const ExperimentConfig a = parseExperimentConfig("terrain: {height: {min: -0.1, max: 0.08}, drift_max: 0.3}\n", "a");
  EXPECT_EQ(a.terrain.height_min, -0.1);
  EXPECT_EQ(a.terrain.height_max, 0.08);
  EXPECT_EQ(a.terrain.drift_max, 0.3);
  const ExperimentConfig b =
      parseExperimentConfig("uncertainty:\n  terrain: {height_min: -0.1, height_max: 0.08, drift_max: 0.3}\n", "b");
  EXPECT_EQ(toYaml(a), toYaml(b));
  const ExperimentConfig again = parseExperimentConfig(toYaml(a), "again");
  EXPECT_EQ(toYaml(again), toYaml(a));
  EXPECT_EQ(again.terrain.height_min, -0.1);
  EXPECT_EQ(again.terrain.floor, -2.0);
  const ExperimentConfig s = parseExperimentConfig("terrain: {kind: stairs, rise: 0.12, up: 4, stones: 8}\n", "s");
  EXPECT_EQ(s.terrain.kind, TerrainKind::Stairs);
  const ExperimentConfig s2 = parseExperimentConfig(toYaml(s), "s2");
  EXPECT_EQ(s2.terrain.kind, TerrainKind::Stairs);
  EXPECT_EQ(s2.terrain.stair_rise, 0.12);
  EXPECT_EQ(s2.terrain.stair_up, 4);
  EXPECT_EQ(toYaml(s2), toYaml(s));
  EXPECT_NE(toJson(s).find("\"kind\":\"stairs\""), std::string::npos);
  const std::string flat = toYaml(parseExperimentConfig("", "flat"));
  for (const char* key : {"height: {", "drift_max", "floor:", "rise:", "stairs"})
    EXPECT_EQ(flat.find(key), std::string::npos) << key;
  try {
    parseExperimentConfig("terrain: {height: {min: 0.1, max: -0.1}}\n", "bad.yaml");
    FAIL() << "expected rcbf::InputError";
  } catch (const rcbf::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.yaml: terrain.height.max: expected a value >= height.min (0.1), got -0.1");
  }
}

// uncertainty.contact: ranges or fixed numbers, written back only when declared, and one-line errors naming the field
// with the expected value (a time constant below two MuJoCo timesteps, a damping ratio or friction <= 0, min > max).
TEST(ConfigContactSet, ParsesRoundTripsAndNamesBadValues) {
  const ExperimentConfig c = parseExperimentConfig(
      "plant: {kind: mujoco}\nuncertainty:\n  contact:\n    time_constant: {min: 0.002, max: 0.02}\n"
      "    damping_ratio: {min: 0.5, max: 2}\n    friction: 0.7\n",
      "test.yaml");
  ASSERT_TRUE(c.contact.timeconst && c.contact.dampratio && c.contact.friction);
  EXPECT_FALSE(c.contact.foot_radius);
  EXPECT_EQ(c.contact.timeconst->min, 0.002);
  EXPECT_EQ(c.contact.timeconst->max, 0.02);
  EXPECT_EQ(c.contact.dampratio->min, 0.5);
  EXPECT_EQ(c.contact.dampratio->max, 2.0);
  EXPECT_EQ(c.contact.friction->min, 0.7);  // a number fixes it
  EXPECT_EQ(c.contact.friction->max, 0.7);
  ExperimentConfig back = parseExperimentConfig(toYaml(c), "back.yaml");
  back.source = c.source;
  EXPECT_EQ(toJson(back), toJson(c));
  EXPECT_NE(toJson(c).find("\"contact\":{\"damping_ratio\":{\"max\":2.0,\"min\":0.5}"), std::string::npos);
  // Not declared: nothing new in the records (the campaign identity of every existing config stays as it was).
  EXPECT_FALSE(ExperimentConfig{}.contact.any());
  EXPECT_EQ(toJson(ExperimentConfig{}).find("\"contact\""), std::string::npos);
  EXPECT_EQ(toYaml(ExperimentConfig{}).find("uncertainty"), std::string::npos);

  EXPECT_EQ(errorOf("uncertainty: {contact: {time_constant: {min: 0.0009, max: 0.02}}}\n"),
            "test.yaml: uncertainty.contact.time_constant.min: expected a time constant >= 2 MuJoCo timesteps "
            "(0.001 s; plant.timestep 0.0005 s), got 0.0009");
  // The limit follows the plant's timestep.
  EXPECT_EQ(errorOf("plant: {timestep: 0.00025}\nuncertainty: {contact: {time_constant: {min: 0.0006, max: 0.02}}}\n"),
            "");
  EXPECT_EQ(errorOf("uncertainty: {contact: {time_constant: {min: 0.01, max: 0.005}}}\n"),
            "test.yaml: uncertainty.contact.time_constant.max: expected a value >= min (0.01), got 0.005");
  EXPECT_EQ(errorOf("uncertainty: {contact: {time_constant: {min: 0.01, max: 2}}}\n"),
            "test.yaml: uncertainty.contact.time_constant.max: expected a time constant <= 1 s, got 2");
  EXPECT_EQ(errorOf("uncertainty: {contact: {damping_ratio: {min: -0.5, max: 2}}}\n"),
            "test.yaml: uncertainty.contact.damping_ratio.min: expected a damping ratio > 0, got -0.5");
  EXPECT_EQ(errorOf("uncertainty: {contact: {damping_ratio: 0}}\n"),
            "test.yaml: uncertainty.contact.damping_ratio.min: expected a damping ratio > 0, got 0");
  EXPECT_EQ(errorOf("uncertainty: {contact: {friction: {min: 0, max: 1}}}\n"),
            "test.yaml: uncertainty.contact.friction.min: expected a friction coefficient > 0, got 0");
  EXPECT_EQ(errorOf("uncertainty: {contact: {friction: {min: 1.2, max: 0.6}}}\n"),
            "test.yaml: uncertainty.contact.friction.max: expected a value >= min (1.2), got 0.6");
  EXPECT_EQ(errorOf("uncertainty: {contact: {foot_radius: {min: 0.01, max: 0.08}}}\n"),
            "test.yaml: uncertainty.contact.foot_radius.max: expected a foot radius <= 0.05 m, got 0.08");
  EXPECT_EQ(errorOf("uncertainty: {contact: {stiffness: 3}}\n"),
            "test.yaml: uncertainty.contact.stiffness: unknown key (expected one of: damping_ratio, foot_radius, "
            "friction, time_constant)");
  EXPECT_EQ(errorOf("uncertainty: {contact: {friction: high}}\n"),
            "test.yaml: uncertainty.contact.friction: expected a number, got 'high'");
  EXPECT_EQ(errorOf("uncertainty: {contact: {friction: {min: 0.6}}}\n"),
            "test.yaml: uncertainty.contact.friction: expected a number or a mapping with min and max");
}

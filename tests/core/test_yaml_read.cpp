// The data-file readers' shared helpers (core/yaml_read.hpp): the one error format, and yaml::number agreeing with
// yaml-cpp's own Node::as<double>() (the conversion the readers used before) on numbers and non-numbers alike.
#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::yaml {
namespace {

TEST(YamlRead, FailIsOneInputErrorLine) {
  try {
    fail("cfg.yaml", "controller.eps", "expected a value in (0, 1), got 2");
    FAIL() << "no throw";
  } catch (const rcbf::InputError& e) {
    EXPECT_STREQ(e.what(), "cfg.yaml: controller.eps: expected a value in (0, 1), got 2");
  }
  EXPECT_THROW(fail("a", "b", "c"), std::invalid_argument);  // old catch sites still catch it
  EXPECT_EQ(join("", "eps"), "eps");
  EXPECT_EQ(join("controller", "eps"), "controller.eps");
  EXPECT_EQ(join("a.b", "c"), "a.b.c");
}

TEST(YamlRead, NumberAgreesWithAsDouble) {
  const YAML::Node doc = YAML::Load(
      "{a: 1.5, b: -3, c: 1e-300, d: .inf, e: abc, f: [1, 2], g: {x: 1}, h: ~, i: '', j: 0x10, k: '2.5', l: true}");
  for (const char* key : {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j", "k", "l", "missing"}) {
    const YAML::Node n = doc[key];
    const std::optional<double> ours = number(n);
    bool converts = true;
    double theirs = 0.0;
    try {
      theirs = n.as<double>();
    } catch (const YAML::Exception&) {
      converts = false;
    }
    EXPECT_EQ(ours.has_value(), converts) << key;
    if (ours && converts) {
      EXPECT_EQ(*ours, theirs) << key;
    }
  }
  EXPECT_EQ(*number(doc["a"]), 1.5);
  EXPECT_EQ(*number(doc["k"]), 2.5);
  EXPECT_TRUE(std::isinf(*number(doc["d"])));
  EXPECT_FALSE(number(doc["e"]).has_value());
  EXPECT_FALSE(number(doc["f"]).has_value());
  EXPECT_FALSE(number(doc["missing"]).has_value());
}

TEST(YamlRead, GuardedTurnsOnlyYamlExceptionsIntoInputErrors) {
  EXPECT_EQ(guarded("f.yaml", [] { return 7; }), 7);
  const YAML::Node doc = YAML::Load("{a: [1, 2]}");
  try {
    guarded("f.yaml", [&] { return doc["a"].as<double>(); });
    FAIL() << "no throw";
  } catch (const rcbf::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.yaml: (yaml): yaml-cpp: error at line 1, column 5: bad conversion", 0),
              0u)
        << e.what();
  }
  // Anything else passes through unchanged (a bug stays a bug).
  EXPECT_THROW(guarded("f.yaml", []() -> int { throw std::logic_error("x"); }), std::logic_error);
}

TEST(YamlRead, DescribeNamesWhatWasGiven) {
  const YAML::Node doc = YAML::Load("{s: abc, l: [1, 2, 3], m: {x: 1}}");
  EXPECT_EQ(describe(doc["s"]), "'abc'");
  EXPECT_EQ(describe(doc["l"]), "a list of 3");
  EXPECT_EQ(describe(doc["m"]), "a mapping");
  EXPECT_EQ(describe(doc["none"]), "nothing");
}

}  // namespace
}  // namespace rcbf::yaml

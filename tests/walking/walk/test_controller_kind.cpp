// The one table of controller names (controller_kind.hpp): names round-trip, a bad name is a user-input error
// naming the field and every name, and each kind's QP form is the one walk.hpp documents.
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/walk/controller_kind.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace rcbf::walking {
namespace {

TEST(ControllerKind, NamesRoundTripAndAreDistinct) {
  std::set<std::string> names;
  for (ControllerKind k : controllerKinds()) {
    EXPECT_EQ(controllerKindFromString(toString(k)), k);
    EXPECT_TRUE(names.insert(toString(k)).second) << toString(k);
  }
  // The output files' strings (runs.csv, summary.json) do not change.
  EXPECT_EQ(names, (std::set<std::string>{"nominal", "robust", "clf", "robust-clf", "adaptive"}));
  EXPECT_EQ(controllerKindNames(), "nominal, robust, clf, robust-clf or adaptive");
}

TEST(ControllerKind, BadNameIsAnInputError) {
  EXPECT_FALSE(parseControllerKind("Robust").has_value());
  try {
    controllerKindFromString("magic");
    FAIL() << "no throw";
  } catch (const rcbf::InputError& e) {
    EXPECT_STREQ(e.what(), "controller: expected nominal, robust, clf, robust-clf or adaptive, got 'magic'");
  }
}

TEST(ControllerKind, QpFormOfEachKind) {
  using control::Mode;
  EXPECT_EQ(controlMode(ControllerKind::Nominal), Mode::Nominal);
  EXPECT_EQ(controlMode(ControllerKind::Clf), Mode::Nominal);
  EXPECT_EQ(controlMode(ControllerKind::RobustClf), Mode::RobustClf);
  EXPECT_EQ(controlMode(ControllerKind::Robust), Mode::Robust);
  EXPECT_EQ(controlMode(ControllerKind::Adaptive), Mode::Robust);
  for (ControllerKind k : controllerKinds()) EXPECT_EQ(isRobust(k), controlMode(k) != Mode::Nominal) << toString(k);
  const std::set<ControllerKind> with = {ControllerKind::Nominal, ControllerKind::Robust, ControllerKind::Adaptive};
  for (ControllerKind k : controllerKinds()) EXPECT_EQ(usesFootstepBarriers(k), with.count(k) == 1) << toString(k);
}

}  // namespace
}  // namespace rcbf::walking

// The monitor's contact and impact criteria (walk_monitor.hpp; docs/rabbit.md section 7) on constructed
// measurements: each ContactInterval criterion (lift-off, N >= 0.1 m g, |F/N| <= 0.8, |slip| <= 5 mm) fails just past
// its limit and passes at it, in the documented order; an interval inside an impact skips them; the end of an impact
// that takes time is judged like the rigid impact (impulse in the cone, old foot lifted) and the landing foot must
// come to rest inside its stone; failure.slip_max cannot be loosened.
#include "../../common/data_root.hpp"
#include "rcbf/walking/walk/walk_monitor.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace {

using namespace rcbf::walking;

const ExperimentConfig& config() {
  static const ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  return c;
}

const Rabbit& nominal() {
  static const Description d = loadModel(rcbf::resolveDataPath(config().model));
  static const Rabbit r(d, Options{0.0, config().load_position, config().rotor_inertia});
  return r;
}

const Terrain& terrain() {
  static const Terrain t = makeTerrain(config().terrain, 3);
  return t;
}

// A state of the 0.45 m gait just after an impact: hip high, torso upright, nothing on the ground.
Vec10 upright() {
  const GaitFile g = loadGait(rcbf::resolveDataPath("gaits/library/rabbit_0.45.yaml"));
  return surfaceState(g.gait, g.gait.phase.theta_plus, g.properties.dtheta_plus);
}

double mg() { return nominal().totalMass() * nominal().description().gravity; }

// A good interval: N = 0.5 m g, |F/N| = 0.3, in contact, 1 mm slip.
ContactInterval good() {
  ContactInterval c;
  c.force = Vec2(0.15 * mg(), 0.5 * mg());
  c.normal_min = 0.5 * mg();
  c.ratio_max = 0.3;
  c.slip = 0.001;
  return c;
}

struct Outcome {
  bool ok = true;
  std::optional<Failure> failure;
  RunExtremes extremes;
};

Outcome sampleWith(const ContactInterval& c, const ExperimentConfig& cfg = config()) {
  WalkMonitor m(nominal(), terrain(), cfg, nominal().totalMass());
  Outcome o;
  o.ok = m.sample(0.25, upright(), Vec4(10.0, -20.0, 30.0, -40.0), c);
  o.failure = m.failure();
  o.extremes = m.extremes();
  EXPECT_EQ(o.ok, !o.failure.has_value());
  return o;
}

TEST(WalkMonitor, AGoodIntervalPassesAndIsRecorded) {
  const Outcome o = sampleWith(good());
  ASSERT_TRUE(o.ok) << o.failure->detail;
  EXPECT_NEAR(o.extremes.min_normal_ratio, 0.5, 1e-15);
  EXPECT_EQ(o.extremes.max_friction_ratio, 0.3);
  EXPECT_EQ(o.extremes.max_slip, 0.001);
  EXPECT_EQ(o.extremes.max_abs_u, 40.0);
  EXPECT_EQ(o.extremes.samples, 1);
  EXPECT_GT(o.extremes.min_hip_height, 0.5);
}

TEST(WalkMonitor, ALiftedStanceFootIsLiftOff) {
  ContactInterval c = good();
  c.lifted = true;
  c.normal_min = 0.0;
  const Outcome o = sampleWith(c);
  ASSERT_FALSE(o.ok);
  EXPECT_EQ(o.failure->reason, FailureReason::LiftOff);
  EXPECT_STREQ(toString(o.failure->reason), "lift_off");
  EXPECT_EQ(o.failure->t, 0.25);
  EXPECT_EQ(o.failure->step, 0);
  EXPECT_EQ(o.failure->value, 0.0);
  EXPECT_EQ(o.failure->limit, 0.1);
  EXPECT_LT(o.failure->margin, 0.0);
  // Lifted comes first even with every other criterion broken too.
  c.ratio_max = 5.0;
  c.slip = 0.1;
  EXPECT_EQ(sampleWith(c).failure->reason, FailureReason::LiftOff);
}

TEST(WalkMonitor, NormalForceBelowATenthOfTheWeight) {
  ContactInterval c = good();
  c.normal_min = 0.0999 * mg();
  Outcome o = sampleWith(c);
  ASSERT_FALSE(o.ok);
  EXPECT_EQ(o.failure->reason, FailureReason::NormalForce);
  EXPECT_STREQ(toString(o.failure->reason), "normal_force");
  EXPECT_NEAR(o.failure->value, 0.0999, 1e-12);
  EXPECT_EQ(o.failure->limit, 0.1);
  EXPECT_NEAR(o.failure->margin, -1e-4, 1e-12);
  c.normal_min = 0.1001 * mg();
  o = sampleWith(c);
  EXPECT_TRUE(o.ok);
  EXPECT_NEAR(o.extremes.min_normal_ratio, 0.1001, 1e-12);
  // The threshold's m is the nominal 32 kg robot's (not the loaded plant's).
  EXPECT_NEAR(nominal().totalMass(), 32.0, 1e-9);
  // Before friction: a low N with a ratio past the limit is a normal-force failure.
  c.normal_min = 0.05 * mg();
  c.ratio_max = 0.9;
  EXPECT_EQ(sampleWith(c).failure->reason, FailureReason::NormalForce);
}

TEST(WalkMonitor, FrictionRatioAboveTheLimit) {
  ContactInterval c = good();
  c.ratio_max = 0.8001;
  Outcome o = sampleWith(c);
  ASSERT_FALSE(o.ok);
  EXPECT_EQ(o.failure->reason, FailureReason::Friction);
  EXPECT_STREQ(toString(o.failure->reason), "friction");
  EXPECT_EQ(o.failure->value, 0.8001);
  EXPECT_EQ(o.failure->limit, 0.8);
  EXPECT_NEAR(o.failure->margin, -1e-4, 1e-12);
  c.ratio_max = 0.8;
  EXPECT_TRUE(sampleWith(c).ok);
  // Before slip.
  c.ratio_max = 0.85;
  c.slip = 0.01;
  EXPECT_EQ(sampleWith(c).failure->reason, FailureReason::Friction);
}

TEST(WalkMonitor, SlipOverFiveMillimetresEitherWay) {
  for (const double sign : {1.0, -1.0}) {
    ContactInterval c = good();
    c.slip = sign * 0.00501;
    Outcome o = sampleWith(c);
    ASSERT_FALSE(o.ok);
    EXPECT_EQ(o.failure->reason, FailureReason::Slip);
    EXPECT_STREQ(toString(o.failure->reason), "slip");
    EXPECT_EQ(o.failure->value, 0.00501);
    EXPECT_EQ(o.failure->limit, 0.005);
    EXPECT_NEAR(o.failure->margin, -1e-5, 1e-15);
    EXPECT_EQ(o.extremes.max_slip, 0.00501);
    c.slip = sign * 0.005;
    o = sampleWith(c);
    EXPECT_TRUE(o.ok);
    EXPECT_EQ(o.extremes.max_slip, 0.005);
  }
  // A tightened limit is used as given.
  ExperimentConfig tight = config();
  tight.failure.slip_max = 0.002;
  ContactInterval c = good();
  c.slip = 0.0025;
  const Outcome o = sampleWith(c, tight);
  ASSERT_FALSE(o.ok);
  EXPECT_EQ(o.failure->reason, FailureReason::Slip);
  EXPECT_EQ(o.failure->limit, 0.002);
}

// Inside an impact that takes time none of the four applies (the impact is judged at its end); the kinematic
// criteria still do.
TEST(WalkMonitor, AnIntervalInsideAnImpactSkipsTheContactCriteria) {
  ContactInterval c;
  c.lifted = true;
  c.normal_min = 0.0;
  c.ratio_max = 50.0;
  c.slip = 0.2;
  c.in_impact = true;
  const Outcome o = sampleWith(c);
  EXPECT_TRUE(o.ok) << (o.failure ? o.failure->detail : "");
  EXPECT_EQ(o.extremes.min_normal_ratio, 1e300);
  EXPECT_EQ(o.extremes.max_friction_ratio, 0.0);
  EXPECT_EQ(o.extremes.max_slip, 0.0);
  EXPECT_EQ(o.extremes.samples, 1);
  // A fallen state inside an impact is still a fall: the hip below 0.5 m.
  WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
  Vec10 x = upright();
  const double tilt = 0.9 - x[kQ1];  // torso angle past 0.8 rad, the legs' absolute angles kept
  x[kQ1] += tilt;
  x[kQ31] -= tilt;
  x[kQ32] -= tilt;
  EXPECT_FALSE(m.sample(0.1, x, Vec4::Zero(), c));
  ASSERT_TRUE(m.failure().has_value());
  EXPECT_EQ(m.failure()->reason, FailureReason::TorsoAngle);
}

// A touch-down on stone 1 (a plant whose impact takes time: always valid at the touch-down).
Touchdown landing(double foot_x) {
  Touchdown td;
  td.t = 0.6;
  td.x_plus = upright();
  td.foot_x = foot_x;
  td.step_length = foot_x - terrain().stones.front().center;
  return td;
}

ImpactEnd endOf(double foot_x) {
  ImpactEnd e;
  e.t = 0.625;
  e.impulse = Vec2(0.5, 2.0);  // |F/N| = 0.25
  e.old_lifted = true;
  e.foot_x = foot_x;
  return e;
}

TEST(WalkMonitor, AValidImpactEndMovesTheStanceFootToWhereItCameToRest) {
  const Stone& s = terrain().stones[1];
  WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
  ASSERT_TRUE(m.impact(landing(s.center)));
  EXPECT_EQ(m.stepsDone(), 1);
  EXPECT_EQ(m.stanceX(), s.center);
  const double rest = s.center + 0.3 * s.width;  // skidded forward, still inside
  ASSERT_TRUE(m.impactEnd(endOf(rest)));
  EXPECT_EQ(m.stanceX(), rest);
  ASSERT_EQ(m.landings().size(), 1u);
  EXPECT_TRUE(m.landings().back().inside);
  EXPECT_NEAR(m.landings().back().margin, 0.2 * s.width, 1e-12);  // the smaller of landing and rest margins
  EXPECT_FALSE(m.failure().has_value());
}

TEST(WalkMonitor, ImpactEndImpulseOutsideTheConeIsAnInvalidImpact) {
  const Stone& s = terrain().stones[1];
  for (const Vec2& impulse : {Vec2(0.81, 1.0), Vec2(-0.81, 1.0), Vec2(0.1, 0.0), Vec2(0.1, -1.0)}) {
    WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
    ASSERT_TRUE(m.impact(landing(s.center)));
    ImpactEnd e = endOf(s.center);
    e.impulse = impulse;
    EXPECT_FALSE(m.impactEnd(e)) << impulse.transpose();
    ASSERT_TRUE(m.failure().has_value());
    EXPECT_EQ(m.failure()->reason, FailureReason::InvalidImpact);
    EXPECT_STREQ(toString(m.failure()->reason), "invalid_impact");
    EXPECT_EQ(m.failure()->step, 0);  // the step that landed
    EXPECT_EQ(m.failure()->t, 0.625);
    EXPECT_EQ(m.failure()->limit, 0.8);
    if (impulse[1] > 0.0) {
      EXPECT_NEAR(m.failure()->value, 0.81, 1e-15);
    }
  }
  // At the limit it passes.
  WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
  ASSERT_TRUE(m.impact(landing(s.center)));
  ImpactEnd e = endOf(s.center);
  e.impulse = Vec2(-0.8, 1.0);
  EXPECT_TRUE(m.impactEnd(e));
}

TEST(WalkMonitor, ImpactEndWithTheOldFootOnTheGroundIsAnInvalidImpact) {
  const Stone& s = terrain().stones[1];
  WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
  ASSERT_TRUE(m.impact(landing(s.center)));
  ImpactEnd e = endOf(s.center);
  e.old_lifted = false;
  EXPECT_FALSE(m.impactEnd(e));
  ASSERT_TRUE(m.failure().has_value());
  EXPECT_EQ(m.failure()->reason, FailureReason::InvalidImpact);
  EXPECT_NE(m.failure()->detail.find("old stance foot"), std::string::npos);
}

TEST(WalkMonitor, ALandingFootThatSkidsOffItsStoneIsOutsideStone) {
  const Stone& s = terrain().stones[1];
  for (const double rest : {s.hi() + 0.001, s.lo() - 0.001}) {
    WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
    ASSERT_TRUE(m.impact(landing(s.center)));  // landed inside
    EXPECT_FALSE(m.impactEnd(endOf(rest)));
    ASSERT_TRUE(m.failure().has_value());
    EXPECT_EQ(m.failure()->reason, FailureReason::OutsideStone);
    EXPECT_STREQ(toString(m.failure()->reason), "outside_stone");
    EXPECT_EQ(m.failure()->value, rest);
    EXPECT_EQ(m.failure()->limit, rest > s.center ? s.hi() : s.lo());
    EXPECT_NEAR(m.failure()->margin, -0.001, 1e-12);
    EXPECT_FALSE(m.landings().back().inside);
  }
  // Landing outside is caught at the touch-down already; an invalid touch-down (rigid) is an invalid impact.
  WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
  EXPECT_FALSE(m.impact(landing(s.hi() + 0.002)));
  EXPECT_EQ(m.failure()->reason, FailureReason::OutsideStone);
  WalkMonitor m2(nominal(), terrain(), config(), nominal().totalMass());
  Touchdown td = landing(s.center);
  td.valid = false;
  td.value = 0.9;
  td.limit = 0.8;
  td.margin = -0.1;
  td.reason = "impulse outside the cone";
  EXPECT_FALSE(m2.impact(td));
  EXPECT_EQ(m2.failure()->reason, FailureReason::InvalidImpact);
  EXPECT_EQ(m2.failure()->value, 0.9);
  EXPECT_EQ(m2.failure()->detail, "impulse outside the cone");
}

// The first failure is kept: after one, samples and impacts are refused and change nothing.
TEST(WalkMonitor, TheFirstFailureIsKept) {
  WalkMonitor m(nominal(), terrain(), config(), nominal().totalMass());
  ContactInterval c = good();
  c.slip = 0.006;
  EXPECT_FALSE(m.sample(0.1, upright(), Vec4::Zero(), c));
  c = good();
  c.lifted = true;
  EXPECT_FALSE(m.sample(0.2, upright(), Vec4::Zero(), c));
  EXPECT_FALSE(m.impactEnd(endOf(0.0)));
  EXPECT_EQ(m.failure()->reason, FailureReason::Slip);
  EXPECT_EQ(m.failure()->t, 0.1);
  EXPECT_EQ(m.extremes().samples, 1);
}

std::string errorOf(const std::string& yaml) {
  try {
    parseExperimentConfig(yaml, "test.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// failure.slip_max may be tightened, never loosened (nor be <= 0).
TEST(WalkMonitor, SlipLimitCannotBeLoosened) {
  for (const char* bad : {"0.0051", "0.01", "0", "-0.001"}) {
    const std::string e = errorOf(std::string("failure: {slip_max: ") + bad + "}");
    EXPECT_NE(e.find("test.yaml: failure.slip_max: expected a value in (0, 0.005] m"), std::string::npos)
        << bad << ": " << e;
  }
  EXPECT_EQ(parseExperimentConfig("failure: {slip_max: 0.003}", "t.yaml").failure.slip_max, 0.003);
  EXPECT_EQ(parseExperimentConfig("failure: {slip_max: 0.005}", "t.yaml").failure.slip_max, 0.005);
  EXPECT_EQ(ExperimentConfig{}.failure.slip_max, 0.005);
}

// Stones at different heights: a landing on the top moves the stance foot up to it (stanceZ, recorded), one below
// the top near the face is a stub, the rigid plant's stub flag is a stub; a flat terrain never checks either.
Terrain raised(double top1) {
  Terrain t = terrain();
  t.heights = true;
  t.floor = -2.0;
  t.stones[1].top = top1;
  return t;
}

TEST(WalkMonitor, ALandingOnARaisedTopIsRecordedAtItsHeight) {
  const Terrain t = raised(0.08);
  WalkMonitor m(nominal(), t, config(), nominal().totalMass());
  Touchdown td = landing(t.stones[1].center);
  td.foot_z = 0.08;
  EXPECT_TRUE(m.impact(td));
  EXPECT_EQ(m.stanceZ(), 0.08);
  EXPECT_EQ(m.landings().back().stone_top, 0.08);
  EXPECT_EQ(m.landings().back().foot_z, 0.08);
  EXPECT_FALSE(m.failure().has_value());
}

TEST(WalkMonitor, ALandingBelowTheTopAtTheFaceIsAStub) {
  const Terrain t = raised(0.08);
  WalkMonitor m(nominal(), t, config(), nominal().totalMass());
  Touchdown td = landing(t.stones[1].lo());
  td.foot_z = 0.03;  // 5 cm below the top, at the face
  EXPECT_FALSE(m.impact(td));
  ASSERT_TRUE(m.failure().has_value());
  EXPECT_EQ(m.failure()->reason, FailureReason::Stubbed);
  EXPECT_STREQ(toString(m.failure()->reason), "stubbed");
  EXPECT_NEAR(m.failure()->margin, -0.05, 1e-15);
  EXPECT_FALSE(m.landings().back().inside);
  // The rigid plant's flag alone is a stub too.
  WalkMonitor r(nominal(), t, config(), nominal().totalMass());
  Touchdown st = landing(t.stones[1].lo() - 1e-9);
  st.foot_z = 0.07;
  st.stubbed = true;
  EXPECT_FALSE(r.impact(st));
  EXPECT_EQ(r.failure()->reason, FailureReason::Stubbed);
  // On flat terrain the same landing height is not looked at.
  WalkMonitor f(nominal(), terrain(), config(), nominal().totalMass());
  Touchdown ft = landing(terrain().stones[1].center);
  ft.foot_z = -0.05;
  EXPECT_TRUE(f.impact(ft));
  EXPECT_EQ(f.stanceZ(), 0.0);
  EXPECT_STREQ(toString(FailureReason::Missed), "missed");
}

// On MuJoCo the soft contact presses the sphere's lowest point (the model foot point) millimetres into the top it
// lands on: a landing that deep inside the top is a landing; a stub is the sphere's centre below the top (the foot
// point more than kStubDepth + the foot's radius below it).
TEST(WalkMonitor, OnMujocoAFootPressedIntoTheTopIsALandingAndOneARadiusBelowItAStub) {
  const Terrain t = raised(0.08);
  ExperimentConfig c = config();
  c.plant.kind = PlantKind::Mujoco;
  const double r = c.plant.mujoco.foot_radius;
  ASSERT_GT(r, 0.01);
  WalkMonitor m(nominal(), t, c, nominal().totalMass());
  Touchdown td = landing(t.stones[1].center);
  td.foot_z = 0.08 - 0.002;  // 2 mm into the top
  EXPECT_TRUE(m.impact(td));
  EXPECT_FALSE(m.failure().has_value());
  WalkMonitor s(nominal(), t, c, nominal().totalMass());
  Touchdown face = landing(t.stones[1].lo() - 0.5 * r);
  face.foot_z = 0.08 - r - WalkMonitor::kStubDepth - 1e-4;
  EXPECT_FALSE(s.impact(face));
  ASSERT_TRUE(s.failure().has_value());
  EXPECT_EQ(s.failure()->reason, FailureReason::Stubbed);
  // The rigid plant's depth is kStubDepth: the same 2 mm is a stub there.
  WalkMonitor g(nominal(), t, config(), nominal().totalMass());
  EXPECT_FALSE(g.impact(td));
  EXPECT_EQ(g.failure()->reason, FailureReason::Stubbed);
}

}  // namespace

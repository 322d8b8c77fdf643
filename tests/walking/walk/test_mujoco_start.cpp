// The MuJoCo walk's start (MujocoWalkPlant::reset) at the walk's start state: the touch-down library's 0.45 m gait at
// its post-impact state (both model foot points on the ground, the old stance foot lifting off), 10 kg load. On the
// project's contact (solref [0.005, 1]) the start is as it always was: the stance sphere pressed in to carry m g, the
// foot point at rest, the other sphere left as it is (it carries nothing: it lifts off faster than the contact's
// spring pushes it). On the stiff, under-damped contact (solref [0.002, 0.5]) that other sphere would be pushed with
// kN; the start raises it until it carries nothing, the stance sphere rolls (its lowest point at rest) and still
// carries m g; on a soft, under-damped contact (solref [0.02, 0.5]) only the rolling applies. And a walk on the
// stiff, under-damped contact gets past its start and walks on through its bouncing first landing. And liftSwingFoot,
// which does the raising, moves the swing foot straight up.
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/plant/mujoco_walk_plant.hpp"
#include "rcbf/walking/walk/walk.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace rcbf;
using namespace rcbf::walking;

// The robot with a 10 kg torso load (the middle of the paper's set).
const Rabbit& rabbit() {
  static const Rabbit r = [] {
    Options o;
    o.load_mass = 10.0;
    return Rabbit::load(walking::defaultModelPath(), o);
  }();
  return r;
}

// The walk's start state: the first gait's post-impact state (gaits/touchdown, 0.45 m), as Walk::run makes it.
Vec10 gaitStart() {
  const GaitFile g = loadGait(rcbf::resolveDataPath("gaits/touchdown/rabbit_0.45.yaml"));
  return surfaceState(g.gait, g.gait.phase.theta_plus, g.properties.dtheta_plus);
}

struct Start {
  double stance_N, swing_N, lift, depth;
  Vec2 rolling;  // the stance sphere's lowest point's velocity
  Vec2 foot_point_velocity;
};

Start start(double timeconst, double dampratio, const Vec10& x_plus) {
  PlantSetup setup;
  setup.truth = &rabbit();
  setup.config.kind = PlantKind::Mujoco;
  setup.config.mujoco.timeconst = timeconst;
  setup.config.mujoco.dampratio = dampratio;
  MujocoWalkPlant p(setup);
  p.reset(0.0, x_plus, 0.0);
  const PlantMeasurement& m = p.mujoco().measure();
  return {m.feet[0].force_last[1], m.feet[1].force_last[1], p.resetSwingLift(), p.resetDepth(),
          p.mujoco().lowestPointVelocity(1), m.stance_foot_velocity};
}

}  // namespace

TEST(MujocoWalkStart, LiftSwingFootMovesTheSwingFootStraightUp) {
  RabbitWorkspace ws(rabbit());
  const Vec10 x = gaitStart();
  const Vec2 p0 = swingFoot(rabbit(), ws, x).p;
  std::printf("post-impact: swing foot at (%.4f, %.2g) m, tibias %.3f (stance), %.3f rad\n", p0[0], p0[1],
              x[kQ1] + x[kQ31] + x[kQ41], x[kQ1] + x[kQ32] + x[kQ42]);
  EXPECT_NEAR(p0[1], 0.0, 1e-9);  // both foot points on the ground (the gait's impact)
  EXPECT_LT(p0[0], -0.4);         // the old stance foot one step behind
  for (double dz : {1e-4, 1e-3, 5e-3}) {
    const Vec5 q = liftSwingFoot(rabbit(), ws, x.head<5>(), dz);
    Vec10 xl = x;
    xl.head<5>() = q;
    const Vec2 p = swingFoot(rabbit(), ws, xl).p;
    EXPECT_NEAR(p[0], p0[0], 1e-13) << dz;
    EXPECT_NEAR(p[1], p0[1] + dz, 1e-13) << dz;
    EXPECT_EQ(q[kQ31], x[kQ31]);  // the stance leg and the torso untouched
    EXPECT_EQ(q[kQ41], x[kQ41]);
    EXPECT_EQ(q[kQ1], x[kQ1]);
  }
  EXPECT_THROW(liftSwingFoot(rabbit(), ws, x.head<5>(), 2.0), std::runtime_error);  // beyond the leg's reach
}

TEST(MujocoWalkStart, TheStartCarriesTheWeightOnTheStanceFootAndNothingOnTheOther) {
  const Vec10 x_plus = gaitStart();
  const double mg = rabbit().totalMass() * rabbit().description().gravity;

  // The project's contact: the start as before (the other sphere, ~1 mm in, is not pushed: it leaves too fast).
  const Start d = start(0.005, 1.0, x_plus);
  std::printf("solref [0.005, 1]: stance N %.2f N (m g %.2f), other foot %.3g N, lift %.3g m, depth %.3g m\n",
              d.stance_N, mg, d.swing_N, d.lift, d.depth);
  EXPECT_EQ(d.swing_N, 0.0);
  EXPECT_EQ(d.lift, 0.0);
  EXPECT_NEAR(d.stance_N, mg, 1e-6 * mg);
  EXPECT_LE(d.foot_point_velocity.norm(), 1e-12);  // the model foot point at rest, as always

  // The stiff, under-damped contact: without the raising the other sphere carries tens of kN (measured on a walk:
  // 43 kN); with it, nothing, and the stance sphere rolls and carries m g.
  const Start s = start(0.002, 0.5, x_plus);
  std::printf("solref [0.002, 0.5]: stance N %.2f N, other foot %.3g N, lift %.3g m, depth %.3g m, lowest point "
              "(%.2g, %.2g) m/s, foot point (%.2g, %.2g) m/s\n",
              s.stance_N, s.swing_N, s.lift, s.depth, s.rolling[0], s.rolling[1], s.foot_point_velocity[0],
              s.foot_point_velocity[1]);
  EXPECT_EQ(s.swing_N, 0.0);
  MujocoSettings stiff;
  stiff.timeconst = 0.002;
  stiff.dampratio = 0.5;
  MujocoPlant unraised(rabbit(), stiff);  // the stance sphere as deep, the other foot not raised
  unraised.reset(x_plus, 1, unraised.groundedFoot(x_plus, 0.0, -s.depth));
  std::printf("  the other foot not raised: %.0f N\n", unraised.measure().feet[1].force_last[1]);
  EXPECT_GT(unraised.measure().feet[1].force_last[1], 10.0 * mg);
  EXPECT_GT(s.lift, 1e-5);
  EXPECT_LT(s.lift, 3e-3);  // about the sphere's r (1 - cos theta) mismatch, never more than a few mm
  EXPECT_NEAR(s.stance_N, mg, 0.01 * mg);
  EXPECT_LE(s.rolling.norm(), 1e-12);

  // A soft, under-damped contact: the other sphere is not pushed (not raised), but the stance sphere rolls and still
  // carries m g (a contact that rings would ring on the lowest point's motion).
  const Start u = start(0.02, 0.5, x_plus);
  std::printf("solref [0.02, 0.5]: stance N %.2f N, other foot %.3g N, lift %.3g m, depth %.3g m, lowest point "
              "(%.2g, %.2g) m/s\n", u.stance_N, u.swing_N, u.lift, u.depth, u.rolling[0], u.rolling[1]);
  EXPECT_EQ(u.swing_N, 0.0);
  EXPECT_EQ(u.lift, 0.0);
  EXPECT_NEAR(u.stance_N, mg, 0.01 * mg);
  EXPECT_LE(u.rolling.norm(), 1e-12);
  // ... and a critically damped one keeps the model foot point at rest (the old start): its lowest point moves.
  EXPECT_GT(start(0.02, 1.0, x_plus).rolling.norm(), 1e-3);
}

// A walk on the stiff, under-damped contact (config/contact/loaded/corner-0.002-0.5.yaml: the touch-down library,
// N >= 0.6 m g, solref [0.002, 0.5]; robust, 10 kg, terrain seed 1, 4 stones): it gets past the start, its first
// landing bounces (the landing foot, now the stance foot, is off the ground in a sample after the touch-down) and
// the bounce is inside the impact (no lift_off), and it walks on to its third landing.
TEST(MujocoWalkStart, AStiffBouncyContactsLandingBouncesInsideTheImpact) {
  ExperimentConfig cfg = loadExperimentConfig(rcbf::resolveDataPath("config/contact/loaded/corner-0.002-0.5.yaml"));
  cfg.terrain.stones = 4;
  Walker w(cfg);
  WalkOptions o;
  o.controller = ControllerKind::Robust;
  o.load = 10.0;
  o.seed = 1;
  o.record = true;
  const WalkResult r = w.walk(o);
  ASSERT_GE(r.landings.size(), 3u) << (r.failure ? r.failure->detail : "");
  const double td = r.landings.front().t;
  double first_off = NAN, last_off = NAN;
  for (const WalkSample& p : r.trajectory)
    if (p.t > td && p.t < td + 0.1 && !p.stance_contact) {
      if (std::isnan(first_off)) first_off = p.t;
      last_off = p.t;
    }
  std::printf("first landing at %.4f s: the landing foot off the ground from %.4f to %.4f s\n", td, first_off,
              last_off);
  ASSERT_FALSE(std::isnan(first_off));           // it bounces
  EXPECT_GT(last_off - td, 5 * 0.002);           // beyond the old 5-time-constant window
  EXPECT_LT(last_off - td, 0.1);                 // and at rest within the 0.1 s cap
}

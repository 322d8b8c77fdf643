// The rigid plant behind the Plant interface (rigid_plant.hpp), driven with a recorded walk's inputs over its first
// step: the walk's states come back bit for bit; each interval's contact is groundReactionForce at the sample (the
// paper's lambda(x, u), docs/rabbit.md section 3); the plant stops at the located impact with x_plus the impact map's;
// the landing foot is the old stance foot plus the step length; a plant whose legs differ switches to its mirror at a
// valid impact and computes the next contact on it.
#include "../../common/data_root.hpp"
#include "rcbf/walking/plant/rigid_plant.hpp"
#include "rcbf/walking/walk/walk.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace {

using namespace rcbf::walking;

const ExperimentConfig& config() {
  static const ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  return c;
}

const Description& description() {
  static const Description d = loadModel(rcbf::resolveDataPath(config().model));
  return d;
}

// The walk's plant setup (walk.cpp): the same truth, guard, impact friction and tolerances.
PlantSetup setupFor(const Rabbit& truth, const Rabbit* mirror) {
  PlantSetup s;
  s.truth = &truth;
  s.mirror = mirror;
  s.impact_friction = config().failure.friction;
  s.rtol = 1e-8;
  s.atol = 1e-9;
  s.max_events = config().terrain.stones + 1;
  s.config = config().plant;
  s.config.kind = PlantKind::Rigid;
  return s;
}

WalkResult recordedWalk(const LinkErrors& errors) {
  Walker w(config());
  WalkOptions o;
  o.controller = ControllerKind::Robust;
  o.load = 15.0;
  o.seed = 3;
  o.link_errors = errors;
  o.record = true;
  return w.walk(o);
}

// What the replay of a walk's first step saw.
struct FirstStep {
  std::optional<Touchdown> touchdown;
  std::size_t next = 0;  // index of the first sample after the touch-down
};

// Replays the first step of `r` on `plant` (reset as the walk resets it), checking every interval against the walk's
// record and groundReactionForce at the sample.
FirstStep replayFirstStep(Plant& plant, const Rabbit& truth, const WalkResult& r) {
  FirstStep out;
  const double T = config().control_period;
  RabbitWorkspace ws(truth);
  const auto& traj = r.trajectory;
  plant.reset(0.0, traj.front().x, r.terrain.stones.front().center);
  EXPECT_EQ(plant.time(), 0.0);
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const WalkSample& s = traj[i];
    EXPECT_EQ(s.step, 0);
    // The walk loop and this replay drive the same plant with the same inputs: identical states.
    EXPECT_EQ(plant.time(), s.t) << "sample " << i;
    EXPECT_EQ(plant.state(), s.x) << "sample " << i;
    const double t_stop = static_cast<double>(i + 1) * T;
    const PlantStep st = plant.advance(s.u, t_stop);
    EXPECT_EQ(st.status, PlantStep::Status::Ok);
    // lambda(x(t_k), u_k) of the sample, bit for bit, and what the walk recorded.
    const Vec2 lambda = groundReactionForce(truth, ws, s.x, s.u);
    EXPECT_EQ(st.contact.force, lambda) << "sample " << i;
    EXPECT_EQ(st.contact.normal_min, lambda[1]);
    EXPECT_EQ(st.contact.ratio_max, std::abs(lambda[0] / lambda[1]));
    EXPECT_EQ(s.lambda, lambda);
    EXPECT_FALSE(st.contact.lifted);
    EXPECT_FALSE(st.contact.swing_contact);
    EXPECT_FALSE(st.contact.in_impact);
    EXPECT_EQ(st.contact.slip, 0.0);
    EXPECT_FALSE(st.impact_end.has_value());
    if (st.touchdown) {
      EXPECT_LT(st.t, t_stop);
      EXPECT_GT(st.t, s.t);
      out.touchdown = st.touchdown;
      out.next = i + 1;
      return out;
    }
    EXPECT_EQ(st.t, t_stop);
  }
  ADD_FAILURE() << "no touch-down in the recorded first step";
  return out;
}

TEST(RigidPlant, FirstStepOfAWalkContactForcesAndImpact) {
  const WalkResult r = recordedWalk({});
  ASSERT_TRUE(r.success) << (r.failure ? r.failure->detail : "");
  ASSERT_EQ(r.plant, PlantKind::Rigid);
  const Rabbit truth(description(), Options{15.0, config().load_position, config().rotor_inertia});
  RigidPlant plant(setupFor(truth, nullptr));
  EXPECT_STREQ(plant.name(), "rigid");
  EXPECT_EQ(&plant.kinematics(), &truth);
  const FirstStep fs = replayFirstStep(plant, truth, r);
  ASSERT_TRUE(fs.touchdown.has_value());
  const Touchdown& td = *fs.touchdown;
  // The located impact: the swing foot on the ground at x_minus, the impact map's x_plus bit for bit.
  RabbitWorkspace ws(truth);
  EXPECT_NEAR(swingFoot(truth, ws, td.x_minus).p[1], 0.0, 1e-9);
  const ImpactResult im = impactMap(truth, ws, td.x_minus, ImpactSettings{config().failure.friction});
  EXPECT_EQ(td.x_plus, im.x_plus);
  EXPECT_EQ(td.step_length, im.step_length);
  EXPECT_TRUE(td.valid);
  EXPECT_TRUE(td.reason.empty());
  EXPECT_EQ(td.foot_x, r.terrain.stones.front().center + td.step_length);
  // The plant now stands on the landing foot; the walk saw the same landing and went on from x_plus at td.t.
  EXPECT_EQ(plant.state(), im.x_plus);
  EXPECT_EQ(plant.time(), td.t);
  ASSERT_FALSE(r.landings.empty());
  EXPECT_EQ(r.landings.front().t, td.t);
  EXPECT_EQ(r.landings.front().foot_x, td.foot_x);
  EXPECT_EQ(r.landings.front().step_length, td.step_length);
  ASSERT_LT(fs.next, r.trajectory.size());
  EXPECT_EQ(r.trajectory[fs.next].t, td.t);
  EXPECT_EQ(r.trajectory[fs.next].x, im.x_plus);
  EXPECT_EQ(r.trajectory[fs.next].stance_x, td.foot_x);
  // A plausible step onto stone 1 (0.35-0.55 m away), impulse inside the cone, the old stance foot lifting off.
  EXPECT_TRUE(r.terrain.stones[1].contains(td.foot_x));
  EXPECT_GT(im.impulse[1], 0.0);
  EXPECT_LE(std::abs(im.impulse[0] / im.impulse[1]), config().failure.friction);
  EXPECT_GT(im.liftoff_velocity, 0.0);
}

// The same robot with mass, inertia and COM errors that differ between the legs: the first valid impact makes the
// other leg the stance leg, i.e. the plant becomes the mirrored model; the next interval's contact is the mirror's
// lambda. The impact itself is the pre-impact model's.
TEST(RigidPlant, MirrorPlantSwitchesModelAfterAValidImpact) {
  LinkErrors e;
  e.links[1] = {0.08, -0.05, 0.03};   // femur_1
  e.links[2] = {-0.06, 0.04, -0.02};  // femur_2
  e.links[3] = {0.05, 0.02, -0.04};   // tibia_1
  e.links[4] = {-0.03, -0.06, 0.05};  // tibia_2
  e.links[0] = {0.02, 0.03, 0.01};    // torso
  const WalkResult r = recordedWalk(e);
  ASSERT_GE(r.landings.size(), 1u) << (r.failure ? r.failure->detail : "");
  Options o{15.0, config().load_position, config().rotor_inertia, e};
  const Rabbit truth(description(), o);
  o.link_errors = e.mirrored();
  const Rabbit mirror(description(), o);
  RigidPlant plant(setupFor(truth, &mirror));
  const FirstStep fs = replayFirstStep(plant, truth, r);
  ASSERT_TRUE(fs.touchdown.has_value());
  const Touchdown& td = *fs.touchdown;
  ASSERT_TRUE(td.valid) << td.reason;
  RabbitWorkspace ws(truth), wsm(mirror);
  EXPECT_EQ(td.x_plus, impactMap(truth, ws, td.x_minus, ImpactSettings{config().failure.friction}).x_plus);
  EXPECT_EQ(&plant.kinematics(), &mirror);
  EXPECT_EQ(&plant.system().rabbit(), &mirror);
  // The next interval: the walk's input there, the mirror's lambda (not the truth's: the legs differ).
  ASSERT_LT(fs.next, r.trajectory.size());
  const WalkSample& s = r.trajectory[fs.next];
  ASSERT_EQ(plant.state(), s.x);
  const PlantStep st = plant.advance(s.u, td.t + config().control_period);
  const Vec2 lm = groundReactionForce(mirror, wsm, s.x, s.u), lt = groundReactionForce(truth, ws, s.x, s.u);
  EXPECT_EQ(st.contact.force, lm);
  EXPECT_GT((lm - lt).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(s.lambda, lm);
  if (fs.next + 1 < r.trajectory.size() && r.trajectory[fs.next + 1].step == 1) {
    EXPECT_EQ(plant.state(), r.trajectory[fs.next + 1].x);
  }
  // A switched plant cannot be reset (it would start on the wrong leg's model).
  EXPECT_THROW(plant.reset(0.0, s.x, 0.0), std::logic_error);
}

// An invalid impact stops the plant: a state on the guard whose impulse leaves a zero-width cone.
TEST(RigidPlant, AnInvalidImpactStopsThePlantWithItsMargin) {
  const WalkResult r = recordedWalk({});
  const Rabbit truth(description(), Options{15.0, config().load_position, config().rotor_inertia});
  PlantSetup s = setupFor(truth, nullptr);
  s.impact_friction = 1e-6;  // no tangential impulse allowed
  RigidPlant plant(s);
  // The walk's first step until just before its impact, then the same input into the impact.
  const double T = config().control_period;
  plant.reset(0.0, r.trajectory.front().x, 0.0);
  std::optional<Touchdown> td;
  PlantStep st;
  for (std::size_t i = 0; i < r.trajectory.size() && !td; ++i) {
    st = plant.advance(r.trajectory[i].u, static_cast<double>(i + 1) * T);
    td = st.touchdown;
  }
  ASSERT_TRUE(td.has_value());
  EXPECT_EQ(st.status, PlantStep::Status::Stopped);
  EXPECT_FALSE(td->valid);
  EXPECT_FALSE(td->reason.empty());
  EXPECT_EQ(td->limit, 1e-6);
  EXPECT_GT(td->value, 1e-6);
  EXPECT_EQ(td->margin, td->limit - td->value);
  EXPECT_EQ(td->x_plus, td->x_minus);  // not applied
  EXPECT_EQ(plant.state(), td->x_minus);
}

}  // namespace

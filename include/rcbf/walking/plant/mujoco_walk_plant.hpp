#pragma once
// The MuJoCo plant behind the Plant interface (plant.hpp; docs/mujoco.md "The walk"). MujocoPlant does the physics
// and the touch-down rule; this class keeps the walk's bookkeeping:
//   state:      MuJoCo's joint states in the controller's coordinates (leg 1 = the current stance leg)
//   contact:    over the period's substeps, the stance foot of each substep (the period's stance leg before the
//               touch-down substep, the landing leg from it on): normal_min = the smallest N, ratio_max = the
//               largest |F| / N, force = the mean [F, N] (the impulse / period), lifted = some substep without
//               contact, slip = the stance foot's slip since it became stance (end of period)
//   impact:     a touch-down starts an impact of impact_duration = 5 contact time constants (plant.solref[0]; the
//               soft contact's step response settles to e^-5 in that time; a landing foot that bounces, i.e. loses
//               contact in a period after the touch-down's, restarts it: the impact then lasts impact_duration from
//               the end of the last period with a bounce, at most 0.1 s from the touch-down in all): its intervals
//               are flagged in_impact and the impact is judged at its end (ImpactEnd: the landing foot's impulse over it, the old stance
//               foot's contact, the landing foot's skid and where it came to rest); the stance phase's slip is
//               counted from there
//   touch-down: MujocoPlant's rule (the armed swing foot's normal force above plant.touchdown_force); the stance
//               switches at the end of that period (zero-order hold), x_plus is the measured state then, the landing
//               foot's world x is MuJoCo's (the model foot point), never assumed. Always valid: what the rigid
//               plant checks at its impact, the contact criteria check at every sample here.
// reset() puts the stance sphere below x = stance_x, pressed into the ground z = 0 (on a terrain with heights: the top
// of the stone there) to the depth where it carries the robot's weight (MujocoPlant::groundedFoot), and raises the
// swing foot (by the swing leg's joints) out of the ground until it carries nothing where the contact would push it
// (the impact map's old stance foot lifts off; a stiff, under-damped contact would fire it off), and then, as on any
// under-damped contact (plant.solref[1] < 1), lets the stance sphere roll (its lowest point at rest, not the model
// foot point) and settles its depth again. Touchdown::foot_z
// is MuJoCo's landing foot point; a landing foot below its stone's top near its face is judged by the monitor.
#include "rcbf/walking/plant/mujoco_plant.hpp"
#include "rcbf/walking/plant/plant.hpp"

namespace rcbf::walking {

class MujocoWalkPlant final : public Plant {
 public:
  // Keeps a reference to *setup.truth (must outlive the plant); the MJCF is written from it (its load and link
  // errors; MuJoCo's legs are fixed, so a plant whose legs differ needs no mirror).
  explicit MujocoWalkPlant(const PlantSetup& setup);

  const char* name() const override { return "mujoco"; }
  void reset(double t, const Vec10& x, double stance_x) override;
  double time() const override { return plant_.measure().time; }
  const Vec10& state() const override { return plant_.measure().x; }
  Vec2 stanceFootVelocity() const override { return plant_.measure().stance_foot_velocity; }
  PlantStep advance(const Vec4& u, double t_stop) override;
  const Rabbit& kinematics() const override { return plant_.rabbit(); }

  const MujocoPlant& mujoco() const { return plant_; }
  // The stance sphere's depth below the ground at the last reset() (m).
  double resetDepth() const { return depth_; }
  // How far reset() raised the swing foot out of the ground so that it carries nothing (m; 0 where the contact gave
  // it no force as it was).
  double resetSwingLift() const { return swing_lift_; }

 private:
  MujocoPlant plant_;
  double stance_x_ = 0.0;
  double depth_ = 0.0;
  double swing_lift_ = 0.0;
  const Terrain* terrain_ = nullptr;  // with heights only
  double impact_duration_ = 0.0;  // s
  double dampratio_ = 1.0;       // solref[1]: below 1 the start lets the stance sphere roll
  double impact_until_ = -1.0;    // s, the end of the current impact (< time(): none)
  double impact_start_ = -1.0;    // s, its touch-down
  Vec2 impulse_ = Vec2::Zero();   // the landing foot's impulse so far in the current impact
  double slip_ref_ = 0.0;         // the stance foot's MujocoPlant slip where the stance phase began
};

}  // namespace rcbf::walking

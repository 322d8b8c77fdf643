#pragma once
// The plant a walk runs on: the robot the controller acts on, seen only through what the walk loop, the monitor
// and the campaign need at a control sample (walk.cpp). Two implementations:
//   RigidPlant (rigid_plant.hpp)   the project's pinned-stance model with the rigid impact map (the paper's setting,
//                                  the default): the same equations the controllers are derived from
//   MujocoWalkPlant (mujoco_walk_plant.hpp)  MuJoCo 2.2.2's compliant contact (docs/mujoco.md)
// Coordinates are the controller's (rabbit.hpp): x = [q; dq] with leg 1 the stance leg; world x along the walk.
// A plant is driven by one held input at a time: advance(u, t_stop) holds u from time() to t_stop (zero-order
// hold) or until a touch-down, and reports the stance foot's ground reaction over that interval.
#include "rcbf/walking/plant/plant_config.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <memory>
#include <optional>
#include <string>

namespace rcbf::walking {

// The stance foot's ground reaction over one held interval [t, t'] (N; F along +x, N along +z, on the robot), and
// what only a plant without a pin can show.
struct ContactInterval {
  Vec2 force = Vec2::Zero();  // [F, N] for logs: rigid: at t (x(t), u); mujoco: the mean over the interval
  double normal_min = 0.0;    // the smallest N over the interval (criterion N >= normal_min m g)
  double ratio_max = 0.0;     // the largest |F| / N over the interval (criterion |F/N| <= friction)
  bool lifted = false;        // the stance foot had no contact during part of the interval (rigid: never)
  double slip = 0.0;          // m, stance-foot slip along x since it became the stance foot (rigid: 0)
  bool swing_contact = false; // the swing foot touched the ground during the interval (rigid: never before impact)
  // The interval lies in an impact that takes time (mujoco: from a touch-down for impact_duration): the stance-phase
  // criteria (lift-off, N, |F/N|, slip) do not apply to it; the impact is judged as a whole at its end (ImpactEnd),
  // as the rigid plant judges its instantaneous impact. Rigid: never.
  bool in_impact = false;
};

// The end of an impact that takes time (mujoco), judged as the rigid impact map is: the landing foot's impulse over
// the impact inside the friction cone, and the old stance foot off the ground.
struct ImpactEnd {
  double t = 0.0;              // s
  Vec2 impulse = Vec2::Zero(); // [F, N] (N s), the landing foot's ground reaction integrated over the impact
  bool old_lifted = true;      // the old stance foot had no contact at the impact's end
  double skid = 0.0;           // m, the landing foot's slip during the impact (for logs; the criteria: impulse)
  double foot_x = 0.0;         // world x of the landing foot where the impact left it
};

// A touch-down: the swing foot landed and is the new stance foot (leg 1 of x_plus).
struct Touchdown {
  double t = 0.0;                 // s: rigid: the located impact; mujoco: the substep the landing was detected in
  Vec10 x_minus = Vec10::Zero();  // the state in the old stance's coordinates (rigid: just before the impact)
  Vec10 x_plus = Vec10::Zero();   // the state in the new stance's coordinates the next step starts from
  double foot_x = 0.0;            // world x of the landing foot
  double foot_z = 0.0;            // world z of the landing foot (the stone top it landed on; 0 on flat terrain)
  double step_length = 0.0;       // m, landing foot x - old stance foot x
  // The swing foot struck a stone's vertical face below its top (terrain with heights; rigid: the guard's event was
  // that crossing, the plant stops). The monitor fails the run as FailureReason::Stubbed.
  bool stubbed = false;
  // Whether the landing is a valid impact (rigid: the impact map's impulse in the friction cone and the old stance
  // foot lifting off; mujoco: always, its contact forces are checked at every sample instead). When not: what
  // failed (value, its limit, the signed margin) and the plant stops.
  bool valid = true;
  double value = 0.0, limit = 0.0, margin = 0.0;
  std::string reason;
};

// The outcome of one advance().
struct PlantStep {
  enum class Status {
    Ok,       // t_stop reached, or a valid touch-down before it
    Stopped,  // an invalid touch-down (touchdown->valid == false): the plant cannot continue
    Failure,  // the simulation failed (message); the plant cannot continue
  };
  Status status = Status::Ok;
  double t = 0.0;                     // s, the time reached
  ContactInterval contact;            // over [the previous time(), t]
  std::optional<Touchdown> touchdown;
  std::optional<ImpactEnd> impact_end;  // mujoco: an impact ended in this interval
  std::string message;                // Failure: why
};

// What a plant's integrator did since its last reset() (for budgets, rcbf bench control --parts): flow and guard
// evaluations and accepted steps of the rigid plant's integrator (the mujoco plant counts nothing: zeros).
struct PlantWork {
  long flow_evaluations = 0, guard_evaluations = 0, steps = 0;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual const char* name() const = 0;  // "rigid", "mujoco"
  // Starts at time t in state x with the stance foot at world x = stance_x (on the ground, at rest: on a terrain with
  // heights, on the top of the stone there).
  virtual void reset(double t, const Vec10& x, double stance_x) = 0;
  virtual double time() const = 0;
  // The measured state in the controller's coordinates (leg 1 the stance leg).
  virtual const Vec10& state() const = 0;
  // The stance foot's measured world velocity (m/s) at time(): zero on a pinned foot (rigid); a compliant contact's
  // foot moves (mujoco: the landing skid, the contact's vibration), which state()'s joint velocities do not show.
  virtual Vec2 stanceFootVelocity() const = 0;
  // Holds u (N m) from time() to t_stop (> time()), or (rigid) to a touch-down before it: the controller samples
  // again at the returned time. A plant whose touch-down takes time (mujoco) always reaches t_stop and switches
  // the stance leg at its end.
  virtual PlantStep advance(const Vec4& u, double t_stop) = 0;
  // The plant's kinematics (link lengths; for the monitor's hip height, knees, swing foot and barriers).
  virtual const Rabbit& kinematics() const = 0;
  virtual PlantWork work() const { return {}; }
};

// What a walk's plant is made of: the true robot (and, when its legs differ, its mirror: the same robot with legs
// swapped, for the rigid plant's relabelling), the guard, the friction limit of the rigid impact's validity, the
// integration of the rigid flow, and the `plant:` config section (kind, MuJoCo options).
struct PlantSetup {
  const Rabbit* truth = nullptr;
  // The stones (must outlive the plant). nullptr or a flat terrain (Terrain::heights false): flat ground z = 0
  // everywhere, as the flat experiment. With heights: the rigid guard is the swing foot reaching the top of the stone
  // under it, and the MuJoCo model has a box per stone above a floor (docs/mujoco.md).
  const Terrain* terrain = nullptr;
  const Rabbit* mirror = nullptr;
  GuardSettings guard;
  double impact_friction = 0.8;  // |F_imp / N_imp| <= this for a valid rigid impact (failure.friction)
  double rtol = 1e-8, atol = 1e-9;
  int max_events = 1000;
  PlantConfig config;
};

}  // namespace rcbf::walking

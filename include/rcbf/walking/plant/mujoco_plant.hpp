#pragma once
// RABBIT on MuJoCo 2.2.2's compliant contact (docs/mujoco.md): a plant that takes the controller's torques and gives
// back a measurement in the controller's coordinates (rabbit.hpp). The controller's world is the pinned-stance
// model; this plant has no pin: the stance foot is a sphere pressed into the ground by a soft contact with
// Coulomb friction, it can slip, roll and lift off, and impacts take time.
//
// Coordinates. MuJoCo's legs are fixed (leg 1, leg 2: joints hip_i, knee_i, sites foot_i); the controller's are
// roles (leg 1 of x is the stance leg). With stance leg s and the other leg o:
//   q = [q31, q32, q41, q42, q1] = [hip_s, hip_o, knee_s, knee_o, pitch]   (likewise dq),
//   u = [u31, u32, u41, u42] goes to the motors [hip_s, hip_o, knee_s, knee_o];
// the hip (the torso body's origin) is at world (qpos_x, qpos_z + femur + tibia length). The angles are MuJoCo's
// hinge angles unchanged: every hinge turns about +y exactly as rabbit.hpp's angles do.
// "Floating order" below is walking::makeBiped's [x_hip, z_hip, q1, hip_1, hip_2, knee_1, knee_2] of MuJoCo's legs.
#include "rcbf/walking/plant/plant_config.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <array>
#include <string>

struct mjModel_;
struct mjData_;

namespace rcbf::walking {

// One foot over one control period. Per-substep values are the contact force MuJoCo applied during that substep
// (mj_contactForce after mj_step: computed at the substep's start, held over it by the integrator; with rk4 the
// last stage's), on the foot, in the world frame: F along +x, N along +z, summed over the foot's contacts.
struct FootMeasurement {
  Vec2 position = Vec2::Zero();   // model foot point (site foot_i, the tibia's end), world (x, z), end of period
  Vec2 velocity = Vec2::Zero();   // its velocity, end of period
  Vec2 force_mean = Vec2::Zero(); // [F, N] averaged over the period's substeps (the impulse / period), N
  Vec2 force_last = Vec2::Zero(); // [F, N] of the last substep
  double normal_min = 0.0;        // min N over the substeps (0 when a substep had no contact)
  double normal_max = 0.0;        // max N over the substeps
  double ratio_max = 0.0;         // max |F| / N over the substeps with N > 0 (0 when none)
  int contact_substeps = 0;       // substeps with N > 0 (a foot is "in contact" when its normal force is > 0)
  bool in_contact = false;        // N > 0 in the last substep
  // Slip (m, along x) of the foot's contact point since its touch-down: the displacement of the sphere's lowest
  // material point, x_centre - r theta_tibia (rolling does not count, sliding does), relative to its value at the
  // substep the foot's current contact began (for the stance foot: at the touch-down that made it stance, or at
  // reset()). End of period.
  double slip = 0.0;
};

struct PlantMeasurement {
  double time = 0.0;     // s, MuJoCo's clock
  int stance = 1;        // MuJoCo leg (1 or 2) that is leg 1 of x, after any touch-down of the period
  Vec10 x = Vec10::Zero();         // [q; dq] in the controller's coordinates (exact: MuJoCo's joint states)
  Vec2 stance_foot = Vec2::Zero(); // the stance foot's model foot point, world (from MuJoCo, not assumed)
  Vec2 stance_foot_velocity = Vec2::Zero();  // its velocity (zero for the pinned model)
  Vec2 hip = Vec2::Zero();         // world
  std::array<FootMeasurement, 2> feet;  // by MuJoCo leg: feet[0] is leg 1, feet[1] leg 2
  int substeps = 0;      // MuJoCo steps of the last advance (0 after reset)
  // Touch-down in the last advance: the swing foot's normal force exceeded settings.touchdown_force in a substep
  // while the guard was armed (see MujocoPlant). The stance leg switched at the end of the period.
  bool touchdown = false;
  int touchdown_substep = -1;       // index of that substep in the period
  bool torque_clamped = false;      // some |u_i| > 150 N m was clamped by the motors' ctrlrange
  // The stance foot of each substep of the last advance: the period's stance leg before the touch-down substep,
  // the landing leg from it on (after reset: the stance foot's values at that state).
  Vec2 stance_force_mean = Vec2::Zero();  // [F, N] averaged over the substeps
  double stance_normal_min = 0.0;         // min N (0 when it had no contact in some substep)
  double stance_ratio_max = 0.0;          // max |F| / N over the substeps with N > 0
  bool stance_lost = false;               // some substep without contact (N = 0)

  const FootMeasurement& stanceFoot() const { return feet[stance - 1]; }
  const FootMeasurement& swingFoot() const { return feet[2 - stance]; }
};

// The MuJoCo plant: owns mjModel (from mujocoMjcf) and mjData; keeps a reference to the Rabbit it was made from
// (which must outlive it). Not thread-safe; one per thread.
//
// Touch-down rule: at each substep the guard is armed when the swing foot (model foot point) is at least
// guard.min_step ahead of the stance foot and descending, and stays armed while it stays that far ahead (so a
// foot that has already been stopped by the ground is still armed); a touch-down is the first substep of the
// period where the guard is armed and the swing foot's normal force exceeds settings.touchdown_force. The torques
// stay on the same motors until the end of the period (zero-order hold); then the stance leg switches, the guard
// disarms, and the new stance foot keeps the slip reference of the substep its contact began.
class MujocoPlant {
 public:
  // Builds the MJCF of rabbit.description() / options() with `settings` and loads it (std::runtime_error with
  // MuJoCo's message if it does not load; std::invalid_argument on bad settings). The plant starts as reset() to
  // the zero state on leg 1 with the stance foot at the origin.
  // With a terrain that has heights (kept by pointer: must outlive the plant), the model has its stones as boxes
  // (mujocoMjcf).
  explicit MujocoPlant(const Rabbit& rabbit, const MujocoSettings& settings = {}, const GuardSettings& guard = {},
                       const Terrain* terrain = nullptr);
  ~MujocoPlant();
  MujocoPlant(const MujocoPlant&) = delete;
  MujocoPlant& operator=(const MujocoPlant&) = delete;

  // From the controller's coordinates: joints from q, dq; the hip at stance_foot + the pinned model's hip
  // position, its velocity that of the pinned model (the stance foot at rest). Clears MuJoCo's data (warm start
  // included), sets the time, disarms the guard, takes both feet's slip references here, runs mj_forward; the
  // measurement then holds that state's contact forces (substeps = 0). stance_leg is 1 or 2 (std::invalid_argument
  // otherwise). The foot sphere touches z = 0 only when the stance tibia is vertical (groundedFoot()).
  void reset(const Vec10& x, int stance_leg, const Vec2& stance_foot, double time = 0.0);
  // Raw MuJoCo state in floating order (qpos with the hip's world position, qvel), and the stance leg; otherwise as
  // reset().
  void setState(const Vec7& q_floating, const Vec7& v_floating, int stance_leg, double time = 0.0);
  // Holds u (N m, controller order) on the motors for control_period (zero-order hold) over substeps(period)
  // MuJoCo steps, and measures. Throws std::invalid_argument if the period is not a whole number of timesteps.
  const PlantMeasurement& advance(const Vec4& u, double control_period);
  // The measurement of the last reset() / setState() / advance().
  const PlantMeasurement& measure() const { return meas_; }

  // The current MuJoCo state in floating order.
  Vec7 qFloating() const;
  Vec7 vFloating() const;
  // Number of MuJoCo steps in `control_period`; std::invalid_argument when it is not a whole number (1e-9 rel).
  int substeps(double control_period) const;
  // The stance foot position for reset() that puts the stance sphere's lowest point at height `ground` with the
  // model foot point at horizontal position `x_foot`: z = ground + r (1 - cos theta_tibia), theta_tibia = q1 + q31 + q41.
  Vec2 groundedFoot(const Vec10& x, double x_foot, double ground = 0.0) const;
  // World velocity (x, z) of the material point of leg's foot sphere that is lowest now (the contact point of a foot
  // on flat ground): the sphere centre's velocity minus r omega_tibia along x. Zero for a foot rolling without
  // slipping; a reset() foot point at rest gives it r theta' (cos theta, sin theta)-like components (leg 1 or 2).
  Vec2 lowestPointVelocity(int leg) const;

  const Rabbit& rabbit() const { return rabbit_; }
  const MujocoSettings& settings() const { return settings_; }
  const std::string& mjcf() const { return mjcf_; }
  mjModel_* model() const { return m_; }
  mjData_* data() const { return d_; }

 private:
  struct Ids {
    int qpos_x, qpos_z, qpos_pitch, dof_x, dof_z, dof_pitch;
    int qpos_hip[2], qpos_knee[2], dof_hip[2], dof_knee[2];
    int act_hip[2], act_knee[2];
    int site_foot[2], geom_foot[2], geom_ground;
  };
  void finish();                   // end-of-period kinematics into meas_
  double rollCoordinate(int leg, const double* qpos) const;  // x_centre - r theta_tibia (geom_xpos current)
  double tibiaAngle(int leg, const double* qpos) const;
  void footForces(Vec2 (&f)[2]) const;  // [F, N] on each foot from d_'s contacts
  void checkWarnings() const;           // throws when MuJoCo flagged a bad qpos / qvel / qacc

  const Rabbit& rabbit_;
  MujocoSettings settings_;
  GuardSettings guard_;
  std::string mjcf_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  Ids id_{};
  double z0_ = 0.0;           // torso body height at qpos_z = 0
  RabbitWorkspace ws_;  // reset()'s extended coordinates
  PlantMeasurement meas_;
  int stance_ = 1;
  bool armed_ = false;
  bool contact_[2] = {false, false};  // N > 0 at the last substep
  double slip_ref_[2] = {0.0, 0.0};
};

}  // namespace rcbf::walking

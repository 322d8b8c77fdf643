#pragma once
// Failure detection of one stepping-stone run (docs/rabbit.md section 7), on the *true* plant, with the worst values
// seen. The first failure is kept: which criterion, when, at which step, the value, the limit and by how much.
// The monitor sees the plant only through the Plant interface's measurements (plant.hpp): the state, the stance
// foot's contact over each held interval, the touch-downs; so the same criteria hold on every plant.
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/plant/plant.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/robot/rabbit.hpp"
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

enum class FailureReason {
  None,
  OutsideStone,   // a foot landed outside its stone
  NormalForce,    // N < normal_min * m g at a control sample (true plant)
  Friction,       // |F/N| > friction at a control sample (true plant)
  HipHeight,      // hip below hip_height_min (a fall)
  TorsoAngle,     // |q1| > torso_angle_max (a fall)
  GroundContact,  // a knee, the hip or the torso top at or below the ground (a fall)
  InvalidImpact,  // impulse outside the friction cone or the old stance foot does not lift off (rigid plant)
  TimeLimit,      // the steps were not finished within time_limit
  Simulation,     // the integrator failed
  LiftOff,        // the stance foot lost contact with the ground inside a step (a plant without a pin)
  Slip,           // the stance foot slipped more than slip_max since it became the stance foot (ditto)
  // Stones at different heights only (Terrain::heights):
  Stubbed,        // the swing foot struck a stone's vertical face below its top (a touch-down or a sample inside it)
  Missed,         // the swing foot fell into the gap ahead of the stance stone, below both stones' tops by kMissDepth
};
// "none", "outside_stone", "normal_force", "friction", "hip_height", "torso_angle", "ground_contact",
// "invalid_impact", "time_limit", "simulation", "lift_off", "slip", "stubbed", "missed".
const char* toString(FailureReason reason);

struct Failure {
  FailureReason reason = FailureReason::None;
  double t = 0.0;      // s
  int step = 0;        // steps completed before the failure (0-based index of the step in progress)
  double value = 0.0;  // the offending quantity (N/(m g), |F/N|, m, rad, landing x, ...)
  double limit = 0.0;  // the limit it broke
  double margin = 0.0; // signed distance to the limit, < 0 (e.g. limit - value for an upper limit)
  std::string detail;  // in words
};

// One landing against its stone (world x, m).
struct Landing {
  int step = 0;          // 1-based: the landing on stone `step`
  double t = 0.0;        // s
  double foot_x = 0.0;   // world x of the landing foot
  double stone_lo = 0.0, stone_hi = 0.0;
  double stone_top = 0.0;  // world z of the stone's top (0 on flat terrain)
  double foot_z = 0.0;     // world z of the landing foot (the plant's; 0 on flat terrain)
  double step_length = 0.0;  // m, from the previous stance foot
  double margin = 0.0;   // min(foot_x - lo, hi - foot_x): >= 0 inside
  bool inside = false;
  bool impact_valid = false;
};

// The worst values of a run (true plant) and the footstep barriers on the stone windows.
struct RunExtremes {
  double min_normal_ratio = 1e300;   // min N / (m g)
  double max_friction_ratio = 0.0;   // max |F/N|
  double max_abs_u = 0.0;            // N m
  double min_h1 = 1e300, min_h2 = 1e300, min_h3 = 1e300;  // eq. (20) barriers on the barrier windows
  double min_g1 = 1e300, min_g2 = 1e300, min_g3 = 1e300;  // position barriers
  double min_hip_height = 1e300;     // m
  double max_abs_torso = 0.0;        // rad
  double max_slip = 0.0;             // m, max |stance-foot slip| (0 on the rigid plant)
  long samples = 0;
};

// Barrier values at one state of step `target` (h = gamma_b g + g', eq. 20), for logs and plots.
struct FootstepValues {
  double g1 = 0, g2 = 0, g3 = 0, h1 = 0, h2 = 0, h3 = 0;
};

// The true plant's contact forces and kinematics at control samples and touch-downs, checked against the criteria.
// Not thread-safe (owns a workspace): one per run.
class WalkMonitor {
 public:
  // A swing foot this far below the lower of the stance and target stones' tops, over the gap ahead of the stance
  // stone, has missed the target (FailureReason::Missed); a swing foot this far below a stone's top inside its
  // faces (widened by the MuJoCo foot's radius) has struck it (Stubbed); on MuJoCo the depth is kStubDepth plus the
  // foot's radius (the sphere's centre below the top: it meets a face; a soft contact presses the sphere's lowest
  // point, the model foot point, a few millimetres into the top it lands on). Terrain with heights only.
  static constexpr double kMissDepth = 0.05;   // m
  static constexpr double kStubDepth = 1e-3;   // m
  // kinematics: the plant's (Plant::kinematics(); link lengths for the hip height, knees, swing foot, barriers).
  // nominal_mass: m of the thresholds N >= normal_min m g (the 32 kg robot, docs/rabbit.md section 7).
  WalkMonitor(const Rabbit& kinematics, const Terrain& terrain, const ExperimentConfig& config, double nominal_mass);

  // A control sample: state x at t, the input u held from t, and the stance foot's contact over the held interval
  // that followed (Plant::advance). Checked in this order: lift-off, N >= normal_min m g, |F/N| <= friction,
  // |slip| <= slip_max (not inside an impact, contact.in_impact), hip height, torso angle, ground contact.
  // Returns false once a failure is recorded.
  bool sample(double t, const Vec10& x, const Vec4& u, const ContactInterval& contact);
  // A touch-down (Plant::advance): checks the landing against its stone (on a terrain with heights first a stub: the
  // plant's Touchdown::stubbed, or the foot below the stone's top by kStubDepth within its widened faces), then the
  // impact's validity, and advances the stance foot to the landing foot (its z to the stone's top). Returns false
  // once a failure is recorded.
  bool impact(const Touchdown& touchdown);
  // The end of an impact that takes time (mujoco): the landing foot's impulse |F/N| <= friction and the old stance
  // foot off the ground (as the rigid impact map's validity), and the landing foot, where the impact left it, still
  // inside its stone. Returns false once a failure is recorded.
  bool impactEnd(const ImpactEnd& end);
  // Records a failure detected elsewhere (time limit, integrator) unless one is already recorded.
  void fail(const Failure& failure);

  // The footstep barriers of the current step at x (window: the next stone, inset by the barrier shape).
  FootstepValues footstep(const Vec10& x);
  // The barrier window of the current step (next stone's edges from the stance foot, inset).
  FootstepWindow currentWindow() const;

  int stepsDone() const { return static_cast<int>(landings_.size()); }
  bool finished() const { return stepsDone() >= terrain_.steps(); }
  double stanceX() const { return stance_x_; }  // world x of the stance foot, m
  double stanceZ() const { return stance_z_; }  // world z of the stance foot: its stone's top, m (0 on flat terrain)
  const std::optional<Failure>& failure() const { return failure_; }
  const std::vector<Landing>& landings() const { return landings_; }
  const RunExtremes& extremes() const { return extremes_; }
  // The stance foot's contact over the last sample's interval.
  const ContactInterval& lastContact() const { return last_contact_; }

 private:
  bool checkContact(double t, int step, const ContactInterval& contact);
  bool checkStones(double t, int step, const Vec10& x);  // Stubbed, Missed (terrain with heights)
  const Rabbit& kinematics_;
  RabbitWorkspace ws_;
  const Terrain& terrain_;
  ExperimentConfig config_;
  double mg_;
  double stance_x_ = 0.0;
  double stance_z_ = 0.0;
  double face_margin_ = 0.0;  // m, the faces widened by the MuJoCo foot's radius (0 rigid)
  double stub_depth_ = kStubDepth;  // m, kStubDepth (+ the MuJoCo foot's radius)
  std::vector<Landing> landings_;
  std::optional<Failure> failure_;
  RunExtremes extremes_;
  ContactInterval last_contact_;
};

}  // namespace rcbf::walking

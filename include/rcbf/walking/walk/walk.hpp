#pragma once
// One run of the paper's experiment (section V): RABBIT with an unknown torso load (the true plant) walks over
// the stepping stones of a seed under one of the controllers of controller_kind.hpp, all built on the nominal
// 32 kg model only. Torque limits |u| <= 150 N m are hard model-free rows in all of them (Remark 2). Each step tracks
// the gait its controller kind's policy chooses (gait_policy.hpp) for the distance to the next stone's centre,
// started at the post-impact state (config.controller.post_impact_correction, virtual_constraints.hpp startGaitAt).
// Failure criteria: walk_monitor.hpp. The true plant is the config's (plant.kind: plant_kind.hpp).
// The setup (walk_setup.hpp) is shared; a Walker is one thread's: it makes each walk's own data.
#include "rcbf/control/controller.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/walk/controller_kind.hpp"
#include "rcbf/walking/walk/gait_policy.hpp"
#include "rcbf/walking/walk/sensing.hpp"
#include "rcbf/walking/walk/walk_monitor.hpp"
#include "rcbf/walking/walk/walk_setup.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/gait/gait_library.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

struct WalkOptions {
  ControllerKind controller = ControllerKind::Robust;
  double load = 15.0;          // kg, point load on the torso of the true plant
  // The rest of the true plant's draw (uncertainty_set.hpp): the load position (none: the config's
  // load.position, else the torso COM) and per-link parameter errors (default none).
  std::optional<double> load_position;
  walking::LinkErrors link_errors;
  // The MuJoCo plant's contact of the draw (uncertainty_set.hpp), replacing the config's `plant:` time constant,
  // damping ratio, friction and foot radius for this walk; none = the config's. The rigid plant ignores it.
  std::optional<ContactParameters> contact;
  std::uint64_t seed = 3;      // terrain seed (makeTerrain)
  bool record = false;         // keep the trajectory (one sample per control step)
  // Oracle ablation: the controller's model carries this load (kg, at the true load's position) instead of
  // none. Empty = the paper's setting (the controller knows the nominal model only).
  std::optional<double> model_load;
  // Called after every control step with the controller that just ran (e.g. to record its QP:
  // controller.lastProblem()). Empty = none.
  std::function<void(const control::Controller&)> on_control_step;
  // Time each part of the sample loop (WalkResult::profile; a few clock reads a sample). Off: none.
  bool profile = false;
};

// Where a walk's wall time went (WalkOptions::profile), s summed over the samples: what the controller read (the
// plant's state, its projection, the sensors), the gait policy, the control model's terms at the sample, the QP
// controller (compute(), its phases in `controller`), the plant's held interval (integration, event location,
// impact map), the monitor, the recording, and the rest of the step (touch-down handling, the next step's gait and
// barrier); the plant's work counters.
struct WalkProfile {
  double read = 0.0, policy = 0.0, model = 0.0, compute = 0.0, plant = 0.0, monitor = 0.0, record = 0.0,
         step = 0.0;
  control::ControlTiming controller;
  PlantWork plant_work;
  long samples = 0;
  std::vector<double> control_per_sample;  // s, policy + model + compute() of each sample (for medians)
  double total() const { return read + policy + model + compute + plant + monitor + record + step; }
};

// One control sample of the run, world frame where said (m, rad, N m, N).
struct WalkSample {
  double t = 0.0;
  int step = 0;           // landings so far
  int gait = 0;           // index of the closest library gait (gaits() order)
  double stance_x = 0.0;  // world x of the stance foot
  Vec10 x = Vec10::Zero();
  Vec4 u = Vec4::Zero();       // the torque that reached the joints
  // What the controller read and commanded (sensing:, sensing.hpp; = x and u when it is off).
  Vec10 x_read = Vec10::Zero();
  Vec4 u_command = Vec4::Zero();
  Vec2 lambda = Vec2::Zero();  // stance-foot contact force [F, N] (plant.hpp ContactInterval::force)
  double slip = 0.0;           // m, stance-foot slip since it became the stance foot (0 on the rigid plant)
  bool stance_contact = true;  // the stance foot touched the ground throughout the held interval
  bool swing_contact = false;  // the swing foot touched the ground during it
  Vec2 swing = Vec2::Zero();   // swing foot relative to the stance foot (l_f, h_f)
  FootstepValues footstep;     // g1, g2, g3, h1, h2, h3 on the current barrier window (true kinematics)
  double V = 0.0;              // CLF value
  int fallback = 0;            // 0 main QP solved, 1 slack QP, 2 saturation
  // The plant's key points at x (rabbit.hpp points(), the plant's kinematics) in the world frame, with the stance
  // foot at (stance_x + slip, 0): for pictures (trajectory.csv, the viewer, docs/viewer.md).
  Points world;
};

struct WalkResult {
  WalkOptions options;
  PlantKind plant = PlantKind::Rigid;  // the plant the walk ran on (the config's plant.kind)
  double load_position = 0.0;  // m from the hip, the load position of the true plant
  ContactParameters contact;   // the MuJoCo contact of the walk: options.contact, else the config's `plant:` values
  Terrain terrain;
  bool success = false;
  std::optional<Failure> failure;
  std::vector<Landing> landings;
  RunExtremes extremes;
  long control_steps = 0;
  long qp_fallbacks = 0;
  double sim_time = 0.0;   // s simulated
  double wall_time = 0.0;  // s
  std::vector<WalkSample> trajectory;  // when options.record
  std::vector<int> gait_per_step;      // index of the closest library gait for each step
  std::vector<Gait> step_gaits;        // the gait tracked in each step (blend, post-impact correction)
  // LoadEstimate policy (adaptive): the load estimate each gait choice used (gait_policy.hpp).
  std::vector<LoadChoice> load_choices;
  // The sensing model's draw of the walk (config sensing:, drawn from options.seed; `on` false when off) and what
  // the controller's reading of the state missed (zero when it reads the plant's state).
  SensingDraw sensing;
  SensingStats sensing_stats;
  WalkProfile profile;  // options.profile only
};

// Runs walks, one after the other (one Walker per thread), each with its own controller, plant and monitor.
class Walker {
 public:
  // Walks of a shared setup: only its controller kinds.
  explicit Walker(std::shared_ptr<const WalkSetup> setup);
  // Walks of a config: the setup is loaded here (model and gaits) and again, with the files a kind needs (bounds,
  // gait grid), at the first walk of a kind it lacks. Throws rcbf::InputError on bad files.
  explicit Walker(const ExperimentConfig& config);
  ~Walker();
  Walker(Walker&&) noexcept;
  Walker& operator=(Walker&&) noexcept;

  WalkResult walk(const WalkOptions& options);

  // Replaces the uncertainty bounds of the robust controllers (instead of the config's bounds file).
  void setBounds(const BoundsFile& bounds);

  const WalkSetup& setup() const { return *setup_; }
  const ExperimentConfig& config() const { return setup_->config; }
  const std::vector<GaitFile>& gaits() const { return setup_->library.gaits(); }
  const GaitLibrary& library() const { return setup_->library; }
  const Rabbit& nominal() const { return setup_->nominal; }  // the controller's model (no load)
  // Index (into gaits(), sorted by step length) of the gait whose step length is closest to `distance` (m).
  int selectGait(double distance) const { return setup_->library.closest(distance); }

 private:
  std::shared_ptr<const WalkSetup> setup_;
  bool own_ = false;  // made from a config: reloaded with more kinds as walks need them
};

}  // namespace rcbf::walking

#pragma once
// One run of the paper's experiment (section V): RABBIT with an unknown torso load (the true plant) walks over
// the stepping stones of a seed under one of five controllers, all built on the nominal 32 kg model only
// (controller_kind.hpp):
//   nominal     (A) CBF-CLF-QP with contact constraints (eq. 18), footstep barriers h1, h2, h3
//   robust      (B) robust CBF-CLF-QP with robust constraints (eq. 59), footstep barriers h1, h2, h3
//   clf         CLF-QP with contact constraints (eq. 13), no footstep barriers (ablation)
//   robust-clf  robust CLF-QP (eq. 42) with nominal contact constraints, no footstep barriers (ablation)
//   adaptive    (B), plus an online load estimate (load_estimator.hpp) that picks the gaits from the gait grid
// Torque limits |u| <= 150 N m are hard model-free rows in all five (Remark 2). Each step tracks the library gait
// (or blend; adaptive: the grid's blend for its estimate) for the distance to the next stone's centre, started at
// the post-impact state
// (config.controller.post_impact_correction, virtual_constraints.hpp startGaitAt). Failure criteria:
// walk_monitor.hpp. The true plant is a Plant (plant.hpp: rigid or mujoco, config.plant.kind or WalkOptions::plant).
// Not thread-safe: one Walker per thread (it owns the models, controllers and simulator).
#include "rcbf/control/controller.hpp"
#include "rcbf/control/uncertainty.hpp"
#include "rcbf/walking/experiment/controller_kind.hpp"
#include "rcbf/walking/experiment/experiment_config.hpp"
#include "rcbf/walking/experiment/walk_monitor.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/gait/gait_library.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

struct BoundsFile;

// The controller settings of a kind (controller_kind.hpp) from the config's tuning (same for all kinds except the
// QP form, controlMode(kind)): RES-CLF eps, slack weights, one barrier setting (exponential or reciprocal CBF,
// gamma) per barrier row, VIOL form.
// The torque bounds are added by RabbitControlModel::applyTorqueBounds.
control::ControllerSettings controllerSettings(const ExperimentConfig& config, ControllerKind kind, int n_barriers);
// The nominal control model's contact rows (eq. 60-61 with the config's design margins) and torque limit.
RabbitControlSettings rabbitControlSettings(const ExperimentConfig& config);

struct WalkOptions {
  ControllerKind controller = ControllerKind::Robust;
  double load = 15.0;          // kg, point load on the torso of the true plant
  // The rest of the true plant's draw (uncertainty_set.hpp): the load position (none: the config's
  // load.position, else the torso COM) and per-link parameter errors (default none).
  std::optional<double> load_position;
  walking::LinkErrors link_errors;
  std::uint64_t seed = 3;      // terrain seed (makeTerrain)
  bool record = false;         // keep the trajectory (one sample per control step)
  // Oracle ablation: the controller's model carries this load (kg, at the true load's position) instead of
  // none. Empty = the paper's setting (the controller knows the nominal model only).
  std::optional<double> model_load;
  // The plant (plant.hpp) instead of the config's plant.kind; empty = the config's (rigid by default).
  std::optional<PlantKind> plant;
  // Called after every control step with the controller that just ran (e.g. to record its QP:
  // controller.lastProblem()). Empty = none.
  std::function<void(const control::Controller&)> on_control_step;
};

// One control sample of the run, world frame where said (m, rad, N m, N).
struct WalkSample {
  double t = 0.0;
  int step = 0;           // landings so far
  int gait = 0;           // index of the closest library gait (gaits() order)
  double stance_x = 0.0;  // world x of the stance foot
  Vec10 x = Vec10::Zero();
  Vec4 u = Vec4::Zero();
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
  std::string plant = "rigid";  // the plant the walk ran on (Plant::name())
  double load_position = 0.0;  // m from the hip, the load position of the true plant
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
  // adaptive: the load estimate each gait choice used (the first: the design load, before any sample), with the
  // time it was taken.
  struct LoadChoice {
    double t = 0.0;
    double mass = 0.0, position = 0.0;  // kg, m from the hip
    int samples = 0;
  };
  std::vector<LoadChoice> load_choices;
};

// Runs walks; the robust controllers read their uncertainty bounds from config.bounds (bounds_rabbit.hpp).
class Walker {
 public:
  // Loads the model, the gait(s) and (for the robust kinds, lazily) the bounds named in `config`. Throws
  // std::invalid_argument on bad files.
  explicit Walker(const ExperimentConfig& config);
  ~Walker();
  Walker(Walker&&) noexcept;
  Walker& operator=(Walker&&) noexcept;

  WalkResult walk(const WalkOptions& options);

  // Replaces the uncertainty bounds of the robust controllers (instead of the config's bounds file).
  void setBounds(const BoundsFile& bounds);

  const ExperimentConfig& config() const;
  const std::vector<GaitFile>& gaits() const;
  const GaitLibrary& library() const;
  const Rabbit& nominal() const;  // the controller's model (no load)
  // Index (into gaits(), sorted by step length) of the gait whose step length is closest to `distance` (m).
  // Each step tracks the blend of the two library gaits around the distance from the stance foot to the next
  // stone's centre (linear in the Bezier coefficients and the phase range; outside the library's range, or
  // with one gait, the closest gait itself).
  int selectGait(double distance) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rcbf::walking

#pragma once
// Setting up the stepping-stone experiment (paper section V) for another planar five-link biped than RABBIT
// (docs/model.md "Your own robot"): from a model file (YAML or URDF), the gait library for step lengths scaled to
// the robot's legs, optionally the adaptive controller's load grid of libraries, the experiment config with the
// paper's experiment scaled to the robot (terrain by leg length, loads by mass) and the uncertainty bounds over
// the declared set, fitted as `rcbf bounds` does (estimateRabbitBounds). What is scaled and why: docs/model.md.
#include "rcbf/walking/bounds/bounds_estimate.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/gait/gait_library_build.hpp"
#include "rcbf/walking/robot/biped.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace rcbf::walking {

// RABBIT's numbers the experiment is scaled from (docs/rabbit.md section 1 and section 7).
inline constexpr double kRabbitLegLength = 0.8;   // m, femur + tibia
inline constexpr double kRabbitMass = 32.0;       // kg

struct RobotInitSettings {
  std::string model;                    // model file (.yaml or .urdf), required
  std::string out;                      // folder to write, required (created)
  std::optional<double> load_max;       // kg, the declared load's upper end; default 15 kg x mass / 32 kg
  std::optional<double> load_min;       // kg, its lower end; default min(5 kg x mass / 32 kg, load_max / 3)
  // kg at the torso COM: the load the gait library is designed for (the controllers keep the unloaded model, as the
  // adaptive grid's gaits are designed for loads); none: the unloaded robot.
  std::optional<double> design_load;
  bool adaptive = false;                // also build the adaptive controller's load grid (DIR/grid)
  std::optional<double> steps_from;     // m, shortest library step; default 0.30 m x leg / 0.8 m
  std::optional<double> steps_to;       // m, longest library step; default 0.60 m x leg / 0.8 m
  std::optional<int> step_count;        // gaits in the library; default: 0.05 m x leg / 0.8 m apart
  double max_seconds = 240.0;           // optimiser budget per gait (s)
  BoundsSettings bounds;                // the fit (load_max is the config's)
  // Throws rcbf::InputError naming the field (as its CLI flag).
  void validate() const;
};

// The scaled numbers of one robot (pure: no files).
struct RobotPlan {
  double leg_length = 0.0;    // m, femur + tibia
  double length_scale = 1.0;  // leg / 0.8 m
  double mass = 0.0;          // kg, the model's total mass
  double mass_scale = 1.0;    // mass / 32 kg
  StepGrid steps;             // the library
  GaitOptimizerSettings design;  // clearances and descent rate scaled by length_scale
  double terrain_min = 0.35, terrain_max = 0.55;  // m, the terrain's step range
  double load_min = 5.0, load_max = 15.0;         // kg
  GaitGridSpec grid;          // the adaptive grid: masses scaled by mass_scale, positions 0..torso length
  double barrier_R1 = 0.5;    // m, circle O1's radius, scaled by length_scale
  double hip_height_min = 0.5;  // m, the fall detector, scaled by length_scale (at most RABBIT's 0.5 m)
};

// The plan for `d` (the model's description) and the settings: RABBIT's numbers scaled, each rounded (lengths to
// 5 mm, masses to 0.1 kg), the library steps 0.05 m x scale apart unless a count is given. Throws rcbf::InputError
// for a library step longer than the legs can span (maxStepSpan) or a range that is empty.
RobotPlan planRobot(const Description& d, const RobotInitSettings& settings);

struct RobotInitResult {
  RobotPlan plan;
  std::vector<BuiltGait> gaits;  // the library, in the order built (infeasible ones moved to DIR/gaits/infeasible/)
  std::vector<BuiltGait> grid;   // the adaptive grid (empty without `adaptive`)
  std::string feasibility;       // feasibilityTable of the library (also DIR/gaits/feasibility.txt)
  double feasible_min = 0.0, feasible_max = 0.0;  // m, shortest and longest feasible library step (0 if none)
  bool covers_terrain = false;   // the feasible gaits span [terrain_min, terrain_max]
  std::string config_path;       // DIR/experiment.yaml ("" when not written: the library does not cover)
  std::string bounds_path;       // DIR/bounds.yaml
  BoundsFile bounds;
  double seconds = 0.0;          // wall time of the whole setup
};

// Builds everything into settings.out: DIR/gaits/ (the library and feasibility.txt), DIR/grid/ with `adaptive`,
// DIR/bounds.yaml, DIR/experiment.yaml (validated by re-reading it) and DIR/scenarios/paper.yaml (a stress
// scenario over it). Paths inside the config are relative to the data folder when inside it, else absolute.
// When the feasible gaits do not span the terrain's range it stops after the library (covers_terrain false,
// no config). Progress lines go to `log` if not null.
RobotInitResult initRobot(const RobotInitSettings& settings, std::ostream* log = nullptr);

}  // namespace rcbf::walking

#pragma once
// The configuration of the stepping-stone experiment (paper section V): controller tuning, barrier shape,
// terrain, load range, failure criteria and run limits. Read from YAML (config/experiment.yaml; every key is
// documented in docs/experiment.md); every key is optional and defaults to the values below, which are those of
// config/experiment.yaml.
#include "rcbf/walking/config/sensing_config.hpp"
#include "rcbf/walking/plant/plant_config.hpp"
#include "rcbf/walking/robot/biped.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rcbf::walking {

// Tuning shared by the five controller kinds (nominal, robust, clf, robust-clf, adaptive; controller_kind.hpp):
// they differ in robustness, in whether the footstep barriers are used and in how each step's gait is chosen.
struct ControllerTuning {
  double eps = 0.1;          // RES-CLF eps in (0, 1), eq. (9)
  double p = 1e2;            // CLF slack weight, eqs. (13, 18)
  double p1 = 1e2, p2 = 1e2; // robust CLF slack weights, eqs. (42, 59)
  double gamma = 800.0;      // CBF gain, 1/s: exponential CBF  h' >= -gamma h
  double gamma_b = 800.0;    // relative-degree-two construction h = gamma_b g + g', 1/s, eq. (20)
  bool reciprocal = false;   // true: reciprocal CBF of eq. (17) instead of the exponential form
  double torque_limit = 150.0;  // N m, |u_i| <= torque_limit, a hard model-free row (Remark 2)
  double contact_normal_min = 0.15; // N >= contact_normal_min * m g in the QP (m = nominal 32 kg), eq. (60)
  double contact_friction = 0.7;    // |F| <= contact_friction * N in the QP, eq. (61)
  // kg, the QP's normal row N >= contact_normal_min m g + contact_pull_mass a_c(x), a_c the stance foot's
  // velocity-product acceleration (stanceFootPull, robot/contact.hpp): the normal force a soft contact needs to keep
  // a turning stance leg's foot down (docs/mujoco.md "A turning stance leg on the soft contact"); 0: the paper's row.
  double contact_pull_mass = 0.0;
  // Each step tracks a transition gait that starts at the actual post-impact state (startGaitAt in
  // virtual_constraints.hpp): the outputs and their rates are zero after every impact.
  bool post_impact_correction = true;
  // The controller's state from a plant whose stance foot moves (mujoco): the joint velocities projected onto the
  // pinned model's constraint in the kinetic-energy metric (pinnedProjection in robot/rabbit.hpp: what a plastic
  // impulse at the stance foot would leave) instead of taken as they are. No effect on the rigid plant (its foot is
  // pinned). docs/mujoco.md "The controller's state".
  bool project_velocity = true;
  // The QP's form (control::ControllerSettings::viol). false: the barrier and constraint rows substituted into the
  // virtual input mu (eqs. 18-19, 14), n = 5 (nominal) or 6 (robust) variables; true: mu_b, mu_c as decision variables
  // with the VIOL equalities (eqs. 43, 48, 59), n = 12. The two have one solution (the QP is strictly convex); the
  // substituted one costs a third of the solve (docs/performance.md) and differs in round-off only.
  bool viol_variables = false;
};

// Failure criteria of a run (docs/rabbit.md section 7). They may be tightened, never loosened: validate() rejects
// normal_min < 0.1, friction > 0.8.
struct FailureCriteria {
  double normal_min = 0.1;      // N >= normal_min * m g at every control sample (true plant, m = 32 kg)
  double friction = 0.8;        // |F / N| <= friction at every control sample (true plant)
  double hip_height_min = 0.5;  // m, hip height above the stance foot
  double torso_angle_max = 0.8; // rad, |q1|
  double time_limit = 15.0;     // s, to finish all steps (a stall detector)
  double slip_max = 0.005;      // m, |stance-foot slip| since it became the stance foot (plants without a pin)
};

// The gait(s) tracked. With more than one file (a gait library, sorted by step length) each step tracks the blend
// of the two library gaits around the distance from the stance foot to the next stone's centre
// (docs/experiment.md).
struct GaitChoice {
  std::vector<std::string> files{"gaits/library/rabbit_0.30.yaml", "gaits/library/rabbit_0.35.yaml",
                                 "gaits/library/rabbit_0.40.yaml", "gaits/library/rabbit_0.45.yaml",
                                 "gaits/library/rabbit_0.50.yaml", "gaits/library/rabbit_0.55.yaml",
                                 "gaits/library/rabbit_0.60.yaml"};  // resolved by rcbf::resolveDataPath
};

// Gaits for stones at different heights (docs/gait.md "Stepping stones at different heights"): a library over step
// length x step height (gait_library.hpp StepHeightLibrary), its gaits with step heights in [min, max] (a hole-free
// band of the folder's grid). On a terrain with heights each step tracks its blend for the previewed stone's
// distance and height; empty folder: the step-length library alone (the ablation "height axis off").
struct HeightGaits {
  std::string folder;  // e.g. gaits/heights; resolved by rcbf::resolveDataPath
  double min = -0.20, max = 0.20;  // m
  // Each step's gait the transition from the previous step's (length, height) gait to the next one's (Bezier
  // coefficient k weighted k/M towards the next), instead of the next one's alone.
  bool transition = false;
  // The adaptive controller's gaits on a terrain with heights: one library like `folder`'s per design load at the
  // config's load position, in grid/<StepHeightGrid::cellName(mass)> (masses in kg, increasing); the estimate's
  // blend (with the transition when `transition`). Empty: the adaptive controller uses its flat grid.
  std::string grid;
  std::vector<double> masses;
};

// The adaptive controller (docs/experiment.md): the robust CBF-CLF-QP of the paper, plus an online
// least-squares estimate of the torso load (load_estimator.hpp) that picks each step's gait from a grid of gait
// libraries designed for loads (gait_library.hpp GaitGrid). Before the first estimate it tracks the gaits of the
// design load (designLoad below: the declared set's lightest load).
struct AdaptiveSettings {
  std::string grid = "gaits/grid";            // folder of the gait grid (relative paths: to the data root)
  std::vector<double> masses{0.0, 5.0, 10.0, 15.0, 20.0};  // kg, the grid's design load masses
  std::vector<double> positions{0.0, 0.21, 0.42, 0.63};    // m from the hip, the grid's design load positions
  double estimate_after = 0.25;  // s into the first step: the first estimate is used from then on (mid-step)
  bool mid_step_switch = true;   // switch the first step's gait at estimate_after (else only at impacts)
  bool estimated_model = false;  // the controller's model carries the estimated load (else the nominal model)
  bool oracle = false;           // ablation: the gaits of the true load instead of the estimate's
  // The first step's design load (kg, m from the hip); empty = derived from the declared set (designLoad()).
  std::optional<std::pair<double, double>> design_load;
};

// The declared uncertainty set beyond the load mass interval (load_min, load_max) and the terrain ranges
// (TerrainSettings): the load position along the torso and per-link relative parameter errors. Each run draws
// from it (campaign.hpp drawRun); the draw is applied to the true plant only, the controllers keep the nominal
// model. Config keys: docs/experiment.md, section `uncertainty`.
struct LinkErrorSet {
  double mass = 0.0;     // each link's mass error ~ U[-mass, mass] (relative), links drawn independently
  double inertia = 0.0;  // each link's inertia error ~ U[-inertia, inertia]
  double com = 0.0;      // each link's COM-distance error ~ U[-com, com]
  bool any() const { return mass != 0.0 || inertia != 0.0 || com != 0.0; }
};

// The contact of the MuJoCo plant as part of the declared set (`uncertainty.contact`): each declared parameter is
// drawn per run ~ U[min, max] (uncertainty_set.hpp) and replaces the `plant:` value for that run; an undeclared one
// keeps the `plant:` value. The rigid plant has no contact parameters and ignores it.
struct ContactRange {
  double min = 0.0, max = 0.0;
};
struct ContactSet {
  std::optional<ContactRange> timeconst;    // s, solref[0]; min >= 2 plant.timestep, max <= 1
  std::optional<ContactRange> dampratio;    // solref[1]; in (0, 10]
  std::optional<ContactRange> friction;     // Coulomb mu; in (0, 3]
  std::optional<ContactRange> foot_radius;  // m; in (0, 0.05]
  bool any() const { return timeconst || dampratio || friction || foot_radius; }
};

struct ExperimentConfig {
  std::string source = "<defaults>";  // file the config was read from
  ControllerTuning controller;
  FootstepBarrierShape barriers{0.5, 0.005, 75.0 * 3.14159265358979323846 / 180.0, 0.005};
  TerrainSettings terrain;
  double load_min = 5.0;            // kg, campaign load ~ U[load_min, load_max]
  double load_max = 15.0;           // kg
  std::optional<double> load_position;  // m from the hip along the torso; default: torso COM
  // With a value: the load position ~ U[load_position (default: torso COM), load_position_max] per run.
  std::optional<double> load_position_max;
  LinkErrorSet link_errors;         // per-link parameter errors of the true plant (default none)
  ContactSet contact;               // the MuJoCo plant's contact drawn per run (default none: `plant:`'s values)
  bool rotor_inertia = false;       // model option (docs/rabbit.md section 1)
  std::string model = "models/rabbit.yaml";
  std::string bounds = "config/bounds_15kg.yaml";  // uncertainty bounds loaded by the robust controllers
  GaitChoice gaits;
  HeightGaits height_gaits;         // `height_gaits:` (none by default)
  AdaptiveSettings adaptive;
  FailureCriteria failure;
  double control_period = 1e-3;     // s, zero-order hold (1 kHz)
  PlantConfig plant;                // `plant:` (mujoco_settings.hpp): kind rigid (default) or mujoco, its options
  SensingSettings sensing;          // `sensing:` (sensing_config.hpp): off by default

  // Throws rcbf::InputError naming `source`, the key and the expected range.
  void validate() const;
  // The limits the model file sets (the load positions within its torso's length); rcbf::InputError as validate().
  void validateFor(const Description& model) const;
};

// Reads a config file (missing keys keep their defaults; an unknown key is an error). A config may name a base
// config (`base: FILE`, relative to its own folder, else to the source tree): its keys are read first and this
// file's keys override them key by key (mappings merged recursively, lists and scalars replaced;
// `uncertainty.load` replaces a base's `load`, `uncertainty.terrain` a base's `terrain`).
ExperimentConfig loadExperimentConfig(const std::string& path);
// The same from YAML text; `source` names it in messages.
ExperimentConfig parseExperimentConfig(const std::string& yaml_text, const std::string& source);
// The config as YAML text (all keys, round-trips through parseExperimentConfig) and as a JSON string.
std::string toYaml(const ExperimentConfig& config);
std::string toJson(const ExperimentConfig& config);

// The design load of the declared set (kg, m from the hip): the lightest load mass of the set at the lowest load
// position of the set (the torso COM when none is given): the robot that falls forward slowest, so that a heavier
// or higher true load speeds the first step up instead of stalling it. The adaptive controller tracks its gaits until the first estimate.
std::pair<double, double> designLoad(const ExperimentConfig& config, double torso_com);

}  // namespace rcbf::walking

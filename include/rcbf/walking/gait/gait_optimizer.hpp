#pragma once
// Gait design by optimisation over the hybrid zero dynamics (docs/rabbit.md section 4; Westervelt et al. 2007 ch. 6):
// decision variables p = [q1-, q41-, q42-, alpha_{M-1} (4), alpha_2..alpha_{M-2} (4 (M-3)), theta+'], i.e. the
// pre-impact configuration (swing foot on the ground exactly step_length ahead, so the step length holds by
// construction), the free Bezier coefficients and the post-impact phase velocity; alpha_0, alpha_1 and theta+
// follow from hybrid invariance (virtual_constraints.hpp).
//   minimise   integral |u|^2 dt / L  over one step on the zero dynamics (zero_dynamics.hpp)
//   subject to periodicity  delta^2 w(theta-) = w+  (equality), restricted-map eigenvalue <= max_eigenvalue,
//              theta' >= min_phase_velocity, |u_i| <= torque_limit, N >= min_normal_fraction m g,
//              |F| <= friction N, swing foot h(s) >= clearance_floor 4 s (1 - s) and h(1/2) >= clearance_mid,
//              swing foot descending at impact, impulse in the friction cone, old stance foot lifting off,
//              optionally speed = target (equality), speed_min <= speed <= speed_max and the swing foot inside
//              the footstep barrier's circle O1 (reach_R1);
// with a step height dh != 0 (a staircase of constant rise dh, docs/gait.md "Stepping stones at different heights"):
// the swing foot lands at (L, dh), the clearance floor is measured from the line dh (2 s - 1) between the start
// height -dh and the end height dh, and the foot passes each stone corner that sticks up into its path at least
// corner_clearance above it: stepping up the current stone's back corner (-w/2, 0) and the target's near corner
// (L - w/2, dh), stepping down the previous stone's front corner (-L + w/2, -dh) and the current stone's front
// corner (w/2, 0), w the stone width; at dh = 0 these rows are absent and every row is today's, bit for bit;
// all constraint rows on `samples` points of s. NLopt SLSQP with forward-difference gradients.
#include "rcbf/walking/gait/zero_dynamics.hpp"
#include "rcbf/walking/robot/contact.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rcbf::walking {

struct GaitOptimizerSettings {
  double step_length = 0.45;            // m
  double step_height = 0.0;             // m, swing foot height at impact above the stance foot (a staircase's rise)
  double stone_width = 0.05;            // m, width of the stones (centred at 0 and L) for the corner rows
  double corner_clearance = 0.02;       // m, swing foot above a stone corner it passes (dh != 0 only)
  std::optional<double> speed;          // m/s, equality constraint when set
  // m/s, speed_min <= speed <= speed_max (inequality rows) when set: a band shared by a library's gaits keeps the
  // phase velocity of one gait's landing in reach of the next one's (docs/gait.md).
  std::optional<double> speed_min, speed_max;
  int degree = 5;                       // Bezier degree M (>= 4)
  double torque_limit = 150.0;          // N m
  double min_normal_fraction = 0.2;     // N >= fraction m g (paper 0.1, with margin)
  double friction = 0.6;                // |F/N| <= friction (paper 0.8, with margin), also for the impulse
  double clearance_mid = 0.05;          // m, swing foot height at s = 1/2
  double clearance_floor = 0.02;        // m, h(s) >= clearance_floor 4 s (1 - s) at the samples
  double descent_rate = 0.05;           // m/rad, swing foot dh/dtheta <= -descent_rate at impact
  // m/rad, swing foot dl/dtheta <= touchdown_forward at impact: its forward velocity over the ground at touch-down
  // is at most touchdown_forward times the phase rate (a foot that lands slowly, or retracts, skids less on a soft
  // contact); none: no row.
  std::optional<double> touchdown_forward;
  // m/rad, swing foot dh/dtheta >= -descent_max at impact: its downward velocity at touch-down is at most descent_max
  // times the phase rate (a stiff contact returns a fraction of the landing speed as a bounce); > descent_rate.
  // None: no row.
  std::optional<double> descent_max;
  // m, the swing foot inside the footstep barrier's circle O1 for the target stone at every sample (footstep_barriers
  // .hpp): || r - (-reach_R1, dh) || <= reach_R1 + L + stone_width / 2 - reach_inset, r the swing foot relative to
  // the stance foot; a gait that swings the foot past the target's far edge and back onto it is refused by the
  // barrier the controller adds. None: no row.
  std::optional<double> reach_R1;
  double reach_inset = 0.005;  // m, the barrier window's inset (config barriers.inset)
  double min_liftoff = 0.0;             // m/s per rad/s of theta-', old stance foot vertical velocity after impact
  double max_eigenvalue = 0.9;          // restricted Poincare map eigenvalue (stability margin)
  double min_phase_velocity = 0.2;      // rad/s
  int samples = 26;                     // constraint samples in s
  int steps = 100;                      // RK4 steps of the zero dynamics during optimisation
  int final_steps = 400;                // RK4 steps of the final evaluation written to the file
  int final_samples = 201;              // samples of the final evaluation (extrema recorded in the file)
  int max_evaluations = 30000;
  double max_seconds = 240.0;
  double tolerance = 1e-6;              // constraint tolerance (scaled rows) and relative objective tolerance
  std::optional<Eigen::VectorXd> initial;  // decision vector to start from (else a built-in guess)
  // rad, |q1| <= torso_max at the samples (the torso's absolute pitch, unactuated); none: no row.
  std::optional<double> torso_max;
  // kg, N >= contact_pull_mass a_c at the samples, a_c = stanceFootPull (robot/contact.hpp): the
  // normal force that keeps a stance foot on a soft contact whose constraint leaves out the velocity-product term
  // (MuJoCo's: docs/mujoco.md "A turning stance leg on the soft contact"); none: no row.
  std::optional<double> contact_pull_mass;
  // Throws rcbf::InputError naming the field.
  void validate() const;
};

// A named constraint value: <= 0 holds (equalities: == 0), scaled as in the optimiser.
struct ConstraintValue {
  std::string name;
  double value = 0.0;
  bool equality = false;
};

struct GaitOptimizerResult {
  Gait gait;
  Orbit orbit;                               // final evaluation (final_steps)
  Eigen::VectorXd parameters;                // decision vector
  std::vector<ConstraintValue> constraints;  // worst row of each group at the solution
  double objective = 0.0;                    // N^2 m s
  double max_violation = 0.0;                // max over rows of max(value, 0) (|value| for equalities)
  bool feasible = false;                     // max_violation <= 10 tolerance and the orbit exists
  int evaluations = 0;
  double seconds = 0.0;
  std::string status;                        // NLopt's result code
};

// The pre-impact configuration q- with the stance foot at the origin and the swing foot at (step_length,
// step_height), for torso angle q1 and knee angles q41 (stance) and q42 (swing): the hip at the upper intersection
// of the circles of the two leg lengths around the feet. Throws std::invalid_argument if the legs cannot reach.
Vec5 preImpactConfiguration(const Rabbit& rabbit, double step_length, double q1, double q41, double q42,
                            double step_height = 0.0);

// The longest step the optimiser accepts (m): kMaxStepSpanFraction of the legs' full span 2 (femur + tibia), the
// distance between the feet with both knees straight and the hip on the ground (RABBIT: 1.0 of 1.6 m; why this
// fraction: docs/gait.md "Gait library").
inline constexpr double kMaxStepSpanFraction = 0.625;
double maxStepSpan(const Rabbit& rabbit);

// Number of decision variables for a degree.
int gaitParameterCount(int degree);
// The gait of decision vector p (hybrid invariance imposed); throws std::invalid_argument if p is not
// a valid step (legs cannot reach, no forward step).
Gait gaitFromParameters(const Rabbit& rabbit, RabbitWorkspace& ws, const GaitOptimizerSettings& settings,
                        const Eigen::VectorXd& p);
// The built-in initial guess for settings (step length, degree).
Eigen::VectorXd initialGaitParameters(const Rabbit& rabbit, RabbitWorkspace& ws, const GaitOptimizerSettings& s);
// The decision vector that reproduces `gait` (degree must match) with post-impact phase velocity dtheta_plus.
Eigen::VectorXd gaitParameters(const Gait& gait, double dtheta_plus);

// All constraint rows at p (scaled; <= 0 holds), their names, and the objective.
struct GaitEvaluation {
  double objective = 0.0;
  std::vector<ConstraintValue> rows;
};
GaitEvaluation evaluateGaitParameters(const Rabbit& rabbit, RabbitWorkspace& ws,
                                      const GaitOptimizerSettings& settings, const Eigen::VectorXd& p, int steps);

// The gait file of a result: gait, properties of the final orbit, and provenance (command, rcbf version and git
// revision, UTC date, objective, max violation, evaluations, time, NLopt status, settings, the worst row of
// each constraint group, model options).
GaitFile gaitFile(const GaitOptimizerResult& result, const GaitOptimizerSettings& settings, const Rabbit& rabbit,
                  const std::string& model_file, const std::string& command);

// Runs the optimisation; one progress line per 200 evaluations to `progress` (may be null). Throws
// rcbf::InputError for bad settings, also a step (|(step_length, step_height)|) longer than maxStepSpan.
GaitOptimizerResult optimizeGait(const Rabbit& rabbit, const GaitOptimizerSettings& settings,
                                 std::ostream* progress = nullptr);

}  // namespace rcbf::walking

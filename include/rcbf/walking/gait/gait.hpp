#pragma once
// A periodic walking gait of RABBIT: Bezier virtual constraints in the phase variable (docs/rabbit.md section 4) and
// the record of how it was made, stored as a YAML gait file (format: docs/gait.md).
#include "rcbf/walking/gait/phase.hpp"

#include <Eigen/Dense>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rcbf::walking {

inline constexpr int kMinGaitDegree = 3;  // hybrid invariance fixes two coefficients at each end
inline constexpr const char* kGaitFormat = "rcbf-gait-1";
// Output names, the rows of Gait::alpha (the actuated joints of q).
inline constexpr const char* kOutputNames[kNu] = {"q31", "q32", "q41", "q42"};

// The virtual constraints y = H0 q - h_d(s): h_d are Bezier polynomials (bezier.hpp) with coefficients
// alpha (4 x (M+1), row i = output kOutputNames[i], rad) in the normalised phase s of `phase`.
struct Gait {
  Eigen::Matrix<double, kNu, Eigen::Dynamic> alpha;
  PhaseVariable phase;
  int degree() const { return static_cast<int>(alpha.cols()) - 1; }
};

// Properties of the gait's periodic orbit on the nominal model, as recorded in the file and re-evaluated by
// `rcbf gait check` (names and units: docs/gait.md).
struct GaitProperties {
  double dtheta_plus = 0.0;        // rad/s, phase velocity just after impact on the periodic orbit
  double step_length = 0.0;        // m
  double step_height = 0.0;        // m, swing foot height at impact above the stance foot (the design's staircase
                                   // rise; the file's properties.step_height, absent = 0)
  double step_duration = 0.0;      // s
  double speed = 0.0;              // m/s
  double max_abs_torque = 0.0;     // N m
  double min_normal_force = 0.0;   // N / (m g), m the nominal total mass
  double max_friction_ratio = 0.0; // max |F/N| over the step
  double min_clearance_mid = 0.0;  // m, swing foot height at s = 0.5
  double cost_of_transport = 0.0;  // integral of sum |u_i dq_i| over the step / (m g L)
  double torque_cost = 0.0;        // integral of |u|^2 dt over the step / L  (N^2 m s), the optimiser's objective
  double zero_dynamics_eigenvalue = 0.0;  // restricted Poincare map d w-/d w- (w = theta'^2), stable if < 1
  double impact_friction_ratio = 0.0;     // |F_imp / N_imp| of the impact impulse
  double liftoff_velocity = 0.0;          // m/s, old stance foot's vertical velocity after impact
};

// A gait file: the gait, its properties, and provenance (free key/value pairs: command line, version, date,
// model options, optimiser settings and constraint values, in insertion order).
struct GaitFile {
  Gait gait;
  GaitProperties properties;
  std::string model_file;       // model file the gait was made for (as given on the command line)
  double load_mass = 0.0;       // model options the gait was made with (kg)
  std::optional<double> load_position;  // m along the torso from the hip; empty: the torso COM
  bool rotor_inertia = false;
  std::vector<std::pair<std::string, std::string>> provenance;
};

// Checks a gait: degree in kMinGaitDegree..kMaxBezierDegree, 4 rows, finite coefficients, positive leg
// lengths and theta_minus > theta_plus (strictly increasing phase). Throws rcbf::InputError naming the
// field and the expectation; `source` prefixes the message (a file name).
void validateGait(const Gait& gait, const std::string& source = "gait");

// Reads a gait file. Throws rcbf::InputError "FILE: KEY: expected ..., got ..." for a missing file, a YAML
// error, a missing key, a wrong format tag, a coefficient count that does not match `degree`, a degree out
// of range or a non-increasing phase.
GaitFile loadGait(const std::string& path);
GaitFile parseGait(const std::string& yaml_text, const std::string& source);

// Writes the gait file (YAML; doubles with 17 significant digits so that a re-read gait is bit-identical).
std::string gaitToYaml(const GaitFile& file);
void saveGait(const GaitFile& file, const std::string& path);

// The default gait: gaits/rabbit_0.45.yaml of the data folder (rcbf::dataPath).
std::string defaultGaitPath();

}  // namespace rcbf::walking

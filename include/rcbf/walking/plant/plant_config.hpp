#pragma once
// The plant a walk runs on (`plant:` section of the experiment config, docs/mujoco.md): `kind` (rigid, the
// project's own pinned-foot model with the impact map, the paper's setting; or mujoco, MuJoCo 2.2.2's compliant
// contact) and the MuJoCo options. Every key is optional and defaults to the values below; an unknown key is an
// error. Why each default is physically reasonable: docs/mujoco.md.

#include <array>
#include <string>

namespace YAML {
class Node;
class Emitter;
}  // namespace YAML

namespace rcbf::walking {

enum class PlantKind { Rigid, Mujoco };  // the table of names and factories: plant_kind.hpp
enum class MujocoSolver { kNewton, kCG, kPGS };
enum class MujocoIntegrator { kEuler, kRK4, kImplicit };  // what MuJoCo 2.2.2 offers (mjtIntegrator)
enum class MujocoCone { kElliptic, kPyramidal };

struct MujocoSettings {
  double timestep = 0.0005;                           // s, MuJoCo step; must divide the control period
  MujocoSolver solver = MujocoSolver::kNewton;        // constraint solver
  int solver_iterations = 100;                        // MuJoCo's `iterations` (its default)
  double solver_tolerance = 1e-10;                    // MuJoCo's `tolerance` (its default 1e-8, tighter here)
  MujocoIntegrator integrator = MujocoIntegrator::kEuler;  // MuJoCo's semi-implicit Euler (its default)
  MujocoCone cone = MujocoCone::kElliptic;            // friction cone |F| <= mu N exactly (pyramid: approximated)
  double friction = 0.9;                              // Coulomb mu of foot on ground (rubber on dry stone 0.8-1.0)
  double timeconst = 0.005;                           // s, solref[0]: contact time constant, >= 2 timestep
  double dampratio = 1.0;                             // solref[1]: contact damping ratio (1 = critical)
  std::array<double, 5> solimp{0.9, 0.95, 0.001, 0.5, 2.0};  // dmin, dmax, width (m), midpoint, power
  // MuJoCo's `impratio`: friction's constraint impedance over the normal one (elliptic cones). MuJoCo's friction is
  // a soft constraint that lets a foot creep below the friction limit; a real rubber foot sticks (docs/mujoco.md).
  double impratio = 1.0;
  double foot_radius = 0.02;                          // m, the foot sphere
  double touchdown_force = 15.0;                      // N, swing-foot normal force that makes a touch-down
};

// The contact parameters of the MuJoCo plant that a run may draw (the experiment config's `uncertainty.contact`,
// docs/experiment.md): solref's time constant and damping ratio, the friction coefficient and the foot sphere's
// radius. contactOf reads them from the settings, applyContact writes them in (the rest of the settings unchanged).
struct ContactParameters {
  double timeconst = 0.005;   // s
  double dampratio = 1.0;
  double friction = 0.9;
  double foot_radius = 0.02;  // m
};
ContactParameters contactOf(const MujocoSettings& s);
void applyContact(MujocoSettings& s, const ContactParameters& c);

struct PlantConfig {
  PlantKind kind = PlantKind::Rigid;
  MujocoSettings mujoco;
};

// Names as written in the config (the plant kinds': plant_kind.hpp): "newton", "cg", "pgs"; "euler", "rk4", "implicit";
// "elliptic", "pyramidal".
const char* toString(MujocoSolver s);
const char* toString(MujocoIntegrator i);
const char* toString(MujocoCone c);

// Throws rcbf::InputError "SOURCE: plant.KEY: expected ..., got ..." for the first bad value.
void validate(const MujocoSettings& s, const std::string& source);
// The `plant:` node (a mapping; missing keys keep their defaults), validated.
PlantConfig parsePlantConfig(const YAML::Node& node, const std::string& source);
// The whole section (every key) as a YAML map value into `e` (after `e << YAML::Key << "plant" << YAML::Value`),
// as YAML text (a document holding the map) and as a JSON object string.
void emitYaml(YAML::Emitter& e, const PlantConfig& c);
std::string toYaml(const PlantConfig& c);
std::string toJson(const PlantConfig& c);

}  // namespace rcbf::walking

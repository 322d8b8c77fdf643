#pragma once
// The parameters of a planar five-link biped (torso, two femurs, two tibias, point feet), as held in a model
// file (models/rabbit.yaml, see docs/model.md), the model options, and the planar tree built from them.
#include "rcbf/model/planar.hpp"

#include <array>
#include <optional>
#include <string>

namespace rcbf::walking {

// One link type: mass (kg), length (m, joint to joint or joint to foot), inertia about its own COM (kg m^2),
// and the COM's distance from the proximal joint along the link (m; hip for torso and femur, knee for tibia).
struct LinkParams {
  double mass = 0.0;
  double length = 0.0;
  double inertia = 0.0;
  double com = 0.0;
};

// Actuators at both hips and both knees: gear ratio (-) and rotor inertia (kg m^2, motor side).
struct Actuators {
  double gear_ratio = 0.0;
  double rotor_inertia = 0.0;
  // Reflected rotor inertia gear_ratio^2 * rotor_inertia (kg m^2) seen at the joint.
  double reflectedInertia() const { return gear_ratio * gear_ratio * rotor_inertia; }
};

// The contents of a model file. `source` names the file (or the string's origin) for messages.
struct Description {
  std::string source;
  std::string name;       // e.g. "rabbit"
  LinkParams torso, femur, tibia;
  double gravity = 9.81;  // m/s^2, magnitude, acting along -z
  Actuators actuators;
  double totalMass() const { return torso.mass + 2.0 * (femur.mass + tibia.mass); }
};

// Relative errors of one link's parameters (true = nominal * (1 + error)): mass, inertia about its own COM, and
// the COM's distance from the proximal joint. Each in (-1, 1); the link's length is not perturbed.
struct LinkError {
  double mass = 0.0;
  double inertia = 0.0;
  double com = 0.0;
};

// Per-link errors of the five links, in the order of makeBiped: torso, femur_1, femur_2, tibia_1, tibia_2
// (leg 1 is the stance leg of walking::Rabbit). All zero = the description as it is.
struct LinkErrors {
  static constexpr int kLinks = 5;
  static constexpr const char* kNames[kLinks] = {"torso", "femur_1", "femur_2", "tibia_1", "tibia_2"};
  std::array<LinkError, kLinks> links{};
  bool any() const;
  double maxAbs() const;       // the largest |relative error| of the 15
  LinkErrors mirrored() const; // legs 1 and 2 swapped (the same robot after a leg relabelling)
};

// A link's parameters with relative errors applied: mass (1 + e.mass), inertia (1 + e.inertia), com (1 + e.com).
LinkParams perturbed(const LinkParams& p, const LinkError& e);

// Model options (not in the file): the paper's unknown torso load, the reflected rotor inertia and per-link
// parameter errors (the uncertainty set's link draw, applied to a true plant only).
struct Options {
  double load_mass = 0.0;                // kg, point mass on the torso, >= 0
  std::optional<double> load_position;   // m along the torso from the hip; default: the torso's COM
  bool rotor_inertia = false;            // add gear^2 * J_rotor to each actuated joint's diagonal of M
  LinkErrors link_errors{};              // relative errors of each link's mass, inertia, COM (default none)
  // The load position actually used (load_position or the torso COM distance of `d`).
  double loadPosition(const Description& d) const { return load_position.value_or(d.torso.com); }
};

// The heaviest torso load any load option, range or grid accepts (kg): a limit of the tool, not of a robot.
inline constexpr double kLoadMassMax = 100.0;
// Throws rcbf::InputError("FIELD: expected a value in [0, 100] kg, got MASS") unless 0 <= mass <= kLoadMassMax.
void checkLoadMass(double mass, const std::string& field);

// Checks the options against the description; throws rcbf::InputError naming the option
// (load mass < 0, load position outside [0, torso length], a link error outside (-1, 1) or a perturbed COM
// outside its link).
void validate(const Description& d, const Options& o);

// The torso's combined mass, COM distance and inertia about the combined COM once the point load is attached
// (parallel-axis theorem); the torso's own parameters with its link error applied first.
LinkParams loadedTorso(const Description& d, const Options& o);

// Link and point names of the biped tree.
namespace biped {
inline constexpr const char* kTorso = "torso";
inline constexpr const char* kFemur1 = "femur_1";   // leg 1: the stance leg in walking::Rabbit
inline constexpr const char* kFemur2 = "femur_2";
inline constexpr const char* kTibia1 = "tibia_1";
inline constexpr const char* kTibia2 = "tibia_2";
inline constexpr const char* kHip = "hip";
inline constexpr const char* kTorsoTop = "torso_top";
inline constexpr const char* kKnee1 = "knee_1";
inline constexpr const char* kKnee2 = "knee_2";
inline constexpr const char* kFoot1 = "foot_1";
inline constexpr const char* kFoot2 = "foot_2";
}  // namespace biped

// The floating-base planar tree of the biped, rooted at the torso with its frame at the hip:
// links [torso, femur_1, femur_2, tibia_1, tibia_2], q = [x_hip, z_hip, q_torso, q_hip1, q_hip2, q_knee1,
// q_knee2]. In the zero configuration the torso points up (+z) and both legs hang straight down (-z).
// q_torso is the torso's absolute angle, q_hip_i the femur's angle relative to the torso, q_knee_i the tibia's
// relative to the femur (rotation about +y, see planar.hpp). With rotor_inertia the reflected inertia is the
// armature of the four leg joints. Points: hip, torso_top, knee_1, knee_2, foot_1, foot_2.
model::Planar makeBiped(const Description& d, const Options& o = {});

}  // namespace rcbf::walking

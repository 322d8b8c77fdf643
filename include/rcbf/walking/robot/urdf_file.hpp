#pragma once
// A planar five-link biped as URDF (read with urdfdom, written as text): the Description it holds, the map from
// its joints to the model's coordinates and its joint limits. What is accepted, how links are found and how
// the lengths are taken: docs/model.md "URDF".
#include "rcbf/walking/robot/biped.hpp"

#include <array>
#include <optional>
#include <string>

namespace rcbf::walking {

// One actuated joint of the URDF and the model coordinate it becomes: q_model = sign * q_urdf + offset (rad).
struct UrdfJoint {
  std::string name;        // the URDF joint's name
  std::string coordinate;  // "q31", "q32" (hips, femur relative to torso), "q41", "q42" (knees)
  double sign = 1.0;       // +1 for the axis 0 1 0, -1 for 0 -1 0
  double offset = 0.0;     // rad, in (-pi, pi]: from the link lines' directions in their frames and the origin's pitch
  std::optional<double> lower, upper;  // the URDF limit (revolute joints), in model coordinates, rad
};

// What a URDF file gives: the description (gravity 9.81 unless the file has rcbf's <gravity value="..."/>), the
// four joints in the order hip_1, hip_2, knee_1, knee_2 (leg 1: the root's first revolute child joint in
// urdfdom's order, i.e. by joint name), the names of the five links in makeBiped's order (torso, femur_1,
// femur_2, tibia_1, tibia_2), and the torso's offset: q_torso = phi_root + torso_offset (phi_root the root
// frame's pitch).
struct UrdfBiped {
  Description description;
  std::array<UrdfJoint, 4> joints;
  std::array<std::string, 5> links;
  double torso_offset = 0.0;
};

// True when `path` ends in ".urdf" (any case): loadModel reads it as URDF.
bool isUrdfPath(const std::string& path);

// Reads a URDF file. Throws rcbf::InputError with one line naming the file and the element (link or joint name)
// for what the Description cannot hold: another topology than a root with two two-link legs, a joint about
// another axis than +-y (or a fixed one in a leg), an origin rotated about another axis, a missing inertial, a
// COM off the link's line or outside the link, legs that differ, unequal transmissions, no length for the
// torso or a tibia (no fixed child frame and no collision or visual geometry).
UrdfBiped readUrdf(const std::string& path);

// The same from URDF text; `source` names it in messages.
UrdfBiped parseUrdf(const std::string& xml, const std::string& source);

// The URDF of a description: links torso, femur_1/2, tibia_1/2 pointing along their lines (torso +z, legs -z),
// joints hip_1/2, knee_1/2 about 0 1 0 with zero offsets (the URDF's joint angles are the model's coordinates),
// fixed frames torso_top and foot_1/2 at the ends, transmissions with the gear ratio and rotor inertia, and
// rcbf's <gravity>. parseUrdf(writeUrdf(d)) gives d back (to the printed precision, 17 digits).
std::string writeUrdf(const Description& d);

}  // namespace rcbf::walking

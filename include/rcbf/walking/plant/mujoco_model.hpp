#pragma once
// RABBIT as a MuJoCo 2.2.2 model with contact (the plant of docs/mujoco.md), written by the project from the model
// description and its options (the contact-free cross-check of rcbf/reference/mujoco_rabbit.hpp is where it
// started from).
#include "rcbf/walking/robot/biped.hpp"
#include "rcbf/walking/plant/plant_config.hpp"

#include <string>

namespace rcbf::walking {

// Names of the MJCF's elements, looked up by the plant.
namespace mjcf {
inline constexpr const char* kTorso = "torso";           // body; its frame is at the hip
inline constexpr const char* kSlideX = "x";              // joints of the planar floating base
inline constexpr const char* kSlideZ = "z";
inline constexpr const char* kPitch = "pitch";
inline constexpr const char* kHip[2] = {"hip_1", "hip_2"};     // joints and their motors
inline constexpr const char* kKnee[2] = {"knee_1", "knee_2"};
inline constexpr const char* kTibia[2] = {"tibia_1", "tibia_2"};  // bodies
inline constexpr const char* kFoot[2] = {"foot_1", "foot_2"};     // sites at the model's foot points
inline constexpr const char* kFootGeom[2] = {"foot_1_sphere", "foot_2_sphere"};
inline constexpr const char* kGround = "ground";
}  // namespace mjcf

// The MJCF text:
// - a planar floating base on the torso body, whose frame is the hip: slide x, slide z (the torso body sits at
//   height femur + tibia length, so qpos = 0 is the robot standing with straight legs, the feet on the ground,
//   and the z slide's qpos is the hip height minus that), hinge `pitch` about +y (the torso's absolute angle q1);
// - torso, femur_i, tibia_i with the description's masses, COMs and planar inertias (explicit <inertial>, the y
//   entry of diaginertia), hinges hip_i (femur relative to torso) and knee_i (tibia relative to femur) about +y,
//   the reflected rotor inertia as their armature when options.rotor_inertia;
// - the torso load as a welded body `load` holding the point mass at options.loadPosition() along the torso;
// - each foot a sphere of radius settings.foot_radius, its centre on the tibia axis one radius above the model's
//   foot point (site foot_i at the tibia's end), so the leg is as long as the model's and touches the ground at
//   the model's foot while the tibia is vertical; the spheres collide with the ground plane only (not with each
//   other); the links carry visual capsules that collide with nothing and have no mass;
// - the ground plane z = 0; friction, solref, solimp on both the feet and the ground (MuJoCo combines them: the
//   same values stay the same), condim 3;
// - motors on hip_1, hip_2, knee_1, knee_2: gear 1, ctrlrange +-150 N m (clamped by MuJoCo);
// - <option>: gravity (0, 0, -g), timestep, integrator, solver, iterations, tolerance, cone of `settings`.
// Throws std::invalid_argument on bad options or settings (model::validate, validate(MujocoSettings)).
std::string mujocoMjcf(const walking::Description& d, const walking::Options& o, const MujocoSettings& settings = {});

}  // namespace rcbf::walking

#pragma once
// RABBIT as a MuJoCo 2.2.2 model with contact, written by the project from the model description and its options:
// the one MJCF writer and loader of the project. The MuJoCo plant (docs/mujoco.md) runs it, and the dynamics
// cross-check (tests/walking/plant/test_mujoco_model.cpp, bench_dynamics, `rcbf bench dynamics`) compares our
// mass matrix and bias forces with MuJoCo's on it, link errors included.
#include "rcbf/walking/robot/biped.hpp"
#include "rcbf/walking/plant/plant_config.hpp"
#include "rcbf/walking/plant/terrain.hpp"

#include <Eigen/Dense>

#include <array>
#include <string>

struct mjModel_;
struct mjData_;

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
// Stone k of a terrain with heights: a box geom "stone_<k>" (k = 0 the start stone).
std::string stone(int k);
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
//   same values stay the same), condim 3; with a terrain that has heights (Terrain::heights) instead: the ground
//   plane at the floor's height z = terrain->floor and one box geom per stone (mjcf::stone(k)) from the floor up to
//   its top, x over [lo, hi], 1 m deep along y, nothing between the stones, the same contact attributes as the
//   ground (a miss, a stub, a foot on an edge are MuJoCo's contact); a flat terrain or none gives the plane z = 0
//   alone (the flat experiment's model, text for text);
// - motors on hip_1, hip_2, knee_1, knee_2: gear 1, ctrlrange +-150 N m (clamped by MuJoCo);
// - <option>: gravity (0, 0, -g), timestep, integrator, solver, iterations, tolerance, cone of `settings`.
// Throws std::invalid_argument on bad options or settings (model::validate, validate(MujocoSettings)).
std::string mujocoMjcf(const walking::Description& d, const walking::Options& o, const MujocoSettings& settings = {},
                       const Terrain* terrain = nullptr);

// Loads MJCF text through MuJoCo's virtual file system (no file on disk). The caller owns the model
// (mj_deleteModel). Throws std::runtime_error with MuJoCo's message when it does not load.
mjModel_* loadMjcf(const std::string& xml);

// A loaded mujocoMjcf model and its data, read in walking::makeBiped's floating order
// [x_hip, z_hip, q_torso, q_hip1, q_hip2, q_knee1, q_knee2] (joints found by name; the hip's world z, the z slide's
// qpos plus the torso body's height). The dynamics cross-check's view of the plant's model. Not thread-safe.
class MujocoRabbitModel {
 public:
  // Writes mujocoMjcf(d, o, settings) and loads it (std::runtime_error, std::invalid_argument as those do).
  MujocoRabbitModel(const walking::Description& d, const walking::Options& o = {}, const MujocoSettings& settings = {});
  ~MujocoRabbitModel();
  MujocoRabbitModel(const MujocoRabbitModel&) = delete;
  MujocoRabbitModel& operator=(const MujocoRabbitModel&) = delete;

  int nv() const;
  // Sets qpos, qvel (zero ctrl) from floating-order q, v and runs mj_forward.
  void forward(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  // After forward(): the dense mass matrix (mj_fullM of qM) and the bias forces qfrc_bias, in floating order.
  Eigen::MatrixXd massMatrix() const;
  Eigen::VectorXd biasForces() const;

  const std::string& mjcf() const { return xml_; }
  mjModel_* model() const { return m_; }
  mjData_* data() const { return d_; }

 private:
  std::string xml_;
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  std::array<int, 7> dof_{};   // MuJoCo dof index of each floating-order coordinate
  std::array<int, 7> qpos_{};  // MuJoCo qpos index of each floating-order coordinate
  double z0_ = 0.0;            // torso body height at qpos_z = 0
};

}  // namespace rcbf::walking

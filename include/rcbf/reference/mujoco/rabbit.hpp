#pragma once
// The biped of a model file as a MuJoCo 2.2 model, the independent reference for rcbf::model's dynamics.
// Used by tests and benchmarks only.
#include "rcbf/walking/robot/biped.hpp"

#include <Eigen/Dense>

#include <string>

struct mjModel_;
struct mjData_;

namespace rcbf::reference {

// MJCF of the biped: a floating planar base (slide x, slide z, hinge about y at the hip, on the torso body),
// femur_i and tibia_i bodies with hinges about y, explicit <inertial> mass / pos / diaginertia (the y entry is
// the planar inertia), the torso load as a separate welded body holding a point mass, the reflected rotor
// inertia as the `armature` of the four leg hinges, gravity (0, 0, -g), contacts disabled and no geoms.
std::string bipedMjcf(const walking::Description& d, const walking::Options& o = {});

// A loaded MuJoCo model and its data. Vectors use the coordinate order of walking::makeBiped:
// [x_hip, z_hip, q_torso, q_hip1, q_hip2, q_knee1, q_knee2] (the joints are found by name).
class MujocoBiped {
 public:
  // Loads bipedMjcf(d, o) through MuJoCo's virtual file system; throws std::runtime_error with MuJoCo's message.
  MujocoBiped(const walking::Description& d, const walking::Options& o = {});
  ~MujocoBiped();
  MujocoBiped(const MujocoBiped&) = delete;
  MujocoBiped& operator=(const MujocoBiped&) = delete;

  int nv() const;
  // Sets qpos, qvel (zero ctrl) and runs mj_forward.
  void forward(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  // After forward(): the dense mass matrix (mj_fullM of qM) and the bias forces qfrc_bias, in makeBiped's order.
  Eigen::MatrixXd massMatrix() const;
  Eigen::VectorXd biasForces() const;
  // Runs mj_forward on the current qpos / qvel only (for timing).
  void forwardOnly();

  mjModel_* model() const { return m_; }
  mjData_* data() const { return d_; }

 private:
  mjModel_* m_ = nullptr;
  mjData_* d_ = nullptr;
  int dof_[7];    // MuJoCo dof index of each makeBiped coordinate
  int qpos_[7];   // MuJoCo qpos index of each makeBiped coordinate
};

}  // namespace rcbf::reference

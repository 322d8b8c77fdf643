// The biped as a MuJoCo model (MJCF written from the same model description) and a thin wrapper around it.
#include "rcbf/reference/mujoco/rabbit.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace rcbf::reference {

namespace {

// <inertial> of a link whose COM is `com` along -z (legs) or +z (torso) from its frame; the planar inertia is
// the y entry (the x, z entries equal it so the triangle inequality holds; they never enter planar motion).
void inertial(std::ostringstream& s, double com_z, double mass, double inertia) {
  s << "<inertial pos=\"0 0 " << com_z << "\" mass=\"" << mass << "\" diaginertia=\"" << inertia << ' ' << inertia
    << ' ' << inertia << "\"/>";
}

void leg(std::ostringstream& s, const walking::Description& d, int i, double armature) {
  s << "<body name=\"femur_" << i << "\" pos=\"0 0 0\">"
    << "<joint name=\"hip_" << i << "\" type=\"hinge\" axis=\"0 1 0\" armature=\"" << armature << "\"/>";
  inertial(s, -d.femur.com, d.femur.mass, d.femur.inertia);
  s << "<body name=\"tibia_" << i << "\" pos=\"0 0 " << -d.femur.length << "\">"
    << "<joint name=\"knee_" << i << "\" type=\"hinge\" axis=\"0 1 0\" armature=\"" << armature << "\"/>";
  inertial(s, -d.tibia.com, d.tibia.mass, d.tibia.inertia);
  s << "</body></body>";
}

}  // namespace

std::string bipedMjcf(const walking::Description& d, const walking::Options& o) {
  walking::validate(d, o);
  const double armature = o.rotor_inertia ? d.actuators.reflectedInertia() : 0.0;
  std::ostringstream s;
  s.precision(17);
  s << "<mujoco model=\"" << (d.name.empty() ? "biped" : d.name) << "\">"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>"
    << "<option gravity=\"0 0 " << -d.gravity << "\" timestep=\"0.001\"><flag contact=\"disable\"/></option>"
    << "<worldbody><body name=\"torso\" pos=\"0 0 0\">"
    << "<joint name=\"x\" type=\"slide\" axis=\"1 0 0\"/>"
    << "<joint name=\"z\" type=\"slide\" axis=\"0 0 1\"/>"
    << "<joint name=\"pitch\" type=\"hinge\" axis=\"0 1 0\"/>";
  inertial(s, d.torso.com, d.torso.mass, d.torso.inertia);
  if (o.load_mass > 0.0)
    s << "<body name=\"load\" pos=\"0 0 " << o.loadPosition(d) << "\"><inertial pos=\"0 0 0\" mass=\""
      << o.load_mass << "\" diaginertia=\"0 0 0\"/></body>";
  leg(s, d, 1, armature);
  leg(s, d, 2, armature);
  s << "</body></worldbody></mujoco>";
  return s.str();
}

MujocoBiped::MujocoBiped(const walking::Description& d, const walking::Options& o) {
  const std::string xml = bipedMjcf(d, o);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "biped.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot create the virtual model file");
  const int f = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[f], xml.data(), xml.size());
  char error[1000] = "";
  m_ = mj_loadXML(file, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m_) throw std::runtime_error(std::string("MuJoCo: ") + error);
  d_ = mj_makeData(m_);
  const char* names[7] = {"x", "z", "pitch", "hip_1", "hip_2", "knee_1", "knee_2"};
  for (int i = 0; i < 7; ++i) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, names[i]);
    dof_[i] = m_->jnt_dofadr[j];
    qpos_[i] = m_->jnt_qposadr[j];
  }
}

MujocoBiped::~MujocoBiped() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int MujocoBiped::nv() const { return m_->nv; }

void MujocoBiped::forward(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  for (int i = 0; i < 7; ++i) {
    d_->qpos[qpos_[i]] = q[i];
    d_->qvel[dof_[i]] = v[i];
  }
  mj_forward(m_, d_);
}

void MujocoBiped::forwardOnly() { mj_forward(m_, d_); }

Eigen::MatrixXd MujocoBiped::massMatrix() const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m_->nv, m_->nv);
  mj_fullM(m_, full.data(), d_->qM);
  Eigen::MatrixXd M(7, 7);
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) M(i, j) = full(dof_[i], dof_[j]);
  return M;
}

Eigen::VectorXd MujocoBiped::biasForces() const {
  Eigen::VectorXd h(7);
  for (int i = 0; i < 7; ++i) h[i] = d_->qfrc_bias[dof_[i]];
  return h;
}

}  // namespace rcbf::reference

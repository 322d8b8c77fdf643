// The MJCF of the MuJoCo plant, its loader, and the floating-order view of the cross-check.
#include "rcbf/walking/plant/mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {
namespace {

const char* mjName(MujocoSolver s) {
  return s == MujocoSolver::kNewton ? "Newton" : s == MujocoSolver::kCG ? "CG" : "PGS";
}
const char* mjName(MujocoIntegrator i) {
  return i == MujocoIntegrator::kEuler ? "Euler" : i == MujocoIntegrator::kRK4 ? "RK4" : "implicit";
}

// <inertial> of a link whose COM is `com_z` along z from its frame; the planar inertia is the y entry (x and z equal
// it so the triangle inequality holds; they never enter planar motion).
void inertial(std::ostringstream& s, double com_z, double mass, double inertia) {
  s << "<inertial pos=\"0 0 " << com_z << "\" mass=\"" << mass << "\" diaginertia=\"" << inertia << ' ' << inertia
    << ' ' << inertia << "\"/>";
}

// A capsule from the frame to (0, 0, to_z), for the viewer only (no collision, no mass: inertiafromgeom is false).
void visual(std::ostringstream& s, double to_z, double radius, const char* rgba) {
  s << "<geom type=\"capsule\" fromto=\"0 0 0 0 0 " << to_z << "\" size=\"" << radius
    << "\" contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"" << rgba << "\"/>";
}

// friction (sliding, torsional, rolling), solref, solimp and condim of a colliding geom.
void contactAttributes(std::ostringstream& s, const MujocoSettings& c) {
  s << " condim=\"3\" friction=\"" << c.friction << " 0 0\" solref=\"" << c.timeconst << ' ' << c.dampratio
    << "\" solimp=\"" << c.solimp[0] << ' ' << c.solimp[1] << ' ' << c.solimp[2] << ' ' << c.solimp[3] << ' '
    << c.solimp[4] << "\" margin=\"0\"";
}

// Leg i (0, 1) with its links' parameter errors (LinkErrors order: torso, femur_1, femur_2, tibia_1, tibia_2).
void leg(std::ostringstream& s, const walking::Description& d, const walking::Options& o, const MujocoSettings& c,
         int i, double armature) {
  const LinkParams femur = perturbed(d.femur, o.link_errors.links[static_cast<std::size_t>(1 + i)]);
  const LinkParams tibia = perturbed(d.tibia, o.link_errors.links[static_cast<std::size_t>(3 + i)]);
  const char* rgba = i == 0 ? "0.85 0.35 0.2 1" : "0.2 0.45 0.85 1";
  s << "<body name=\"femur_" << i + 1 << "\" pos=\"0 0 0\">"
    << "<joint name=\"" << mjcf::kHip[i] << "\" type=\"hinge\" axis=\"0 1 0\" armature=\"" << armature << "\"/>";
  inertial(s, -femur.com, femur.mass, femur.inertia);
  visual(s, -d.femur.length, 0.03, rgba);
  s << "<body name=\"" << mjcf::kTibia[i] << "\" pos=\"0 0 " << -d.femur.length << "\">"
    << "<joint name=\"" << mjcf::kKnee[i] << "\" type=\"hinge\" axis=\"0 1 0\" armature=\"" << armature << "\"/>";
  inertial(s, -tibia.com, tibia.mass, tibia.inertia);
  visual(s, -(d.tibia.length - c.foot_radius), 0.025, rgba);
  // Feet collide with the ground only: contype 1 / conaffinity 2 against the ground's 2 / 1.
  s << "<geom name=\"" << mjcf::kFootGeom[i] << "\" type=\"sphere\" size=\"" << c.foot_radius << "\" pos=\"0 0 "
    << -(d.tibia.length - c.foot_radius) << "\" contype=\"1\" conaffinity=\"2\" rgba=\"0.1 0.1 0.1 1\"";
  contactAttributes(s, c);
  s << "/>";
  s << "<site name=\"" << mjcf::kFoot[i] << "\" pos=\"0 0 " << -d.tibia.length << "\" size=\"0.005\"/>";
  s << "</body></body>";
}

}  // namespace

namespace mjcf {
std::string stone(int k) { return "stone_" + std::to_string(k); }
}  // namespace mjcf

std::string mujocoMjcf(const walking::Description& d, const walking::Options& o, const MujocoSettings& c,
                       const Terrain* terrain) {
  const bool stones = terrain && terrain->heights;
  walking::validate(d, o);
  validate(c, d.source.empty() ? "<settings>" : d.source);
  const double armature = o.rotor_inertia ? d.actuators.reflectedInertia() : 0.0;
  const double leg_length = d.femur.length + d.tibia.length;
  std::ostringstream s;
  s.precision(17);
  s << "<mujoco model=\"" << (d.name.empty() ? "biped" : d.name) << "\">\n"
    << "<!-- Written by rcbf from " << d.source << " (load " << o.load_mass << " kg at " << o.loadPosition(d)
    << " m along the torso). Planar: slides x, z and hinges about +y. -->\n"
    << "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option gravity=\"0 0 " << -d.gravity << "\" timestep=\"" << c.timestep << "\" integrator=\""
    << mjName(c.integrator) << "\" solver=\"" << mjName(c.solver) << "\" iterations=\"" << c.solver_iterations
    << "\" tolerance=\"" << c.solver_tolerance << "\" cone=\"" << toString(c.cone) << "\" impratio=\""
    << c.impratio << "\"/>\n"
    << "<visual><global offwidth=\"1280\" offheight=\"720\"/></visual>\n"
    << "<worldbody>\n"
    << "<light pos=\"0 -2 3\" dir=\"0 1 -1\" directional=\"true\"/>\n"
    << "<geom name=\"" << mjcf::kGround << "\" type=\"plane\" size=\"0 0 1\" contype=\"2\" conaffinity=\"1\"";
  if (stones) s << " pos=\"0 0 " << terrain->floor << "\"";
  s << " rgba=\"0.6 0.6 0.55 1\"";
  contactAttributes(s, c);
  s << "/>\n";
  if (stones)
    for (std::size_t k = 0; k < terrain->stones.size(); ++k) {
      const Stone& st = terrain->stones[k];
      const double half_height = 0.5 * (st.top - terrain->floor);
      s << "<geom name=\"" << mjcf::stone(static_cast<int>(k)) << "\" type=\"box\" pos=\"" << st.center << " 0 "
        << st.top - half_height << "\" size=\"" << 0.5 * st.width << " 0.5 " << half_height
        << "\" contype=\"2\" conaffinity=\"1\" rgba=\"0.45 0.42 0.38 1\"";
      contactAttributes(s, c);
      s << "/>\n";
    }
  s
    << "<body name=\"" << mjcf::kTorso << "\" pos=\"0 0 " << leg_length << "\">"
    << "<joint name=\"" << mjcf::kSlideX << "\" type=\"slide\" axis=\"1 0 0\"/>"
    << "<joint name=\"" << mjcf::kSlideZ << "\" type=\"slide\" axis=\"0 0 1\"/>"
    << "<joint name=\"" << mjcf::kPitch << "\" type=\"hinge\" axis=\"0 1 0\"/>";
  const LinkParams torso = perturbed(d.torso, o.link_errors.links[0]);
  inertial(s, torso.com, torso.mass, torso.inertia);
  visual(s, d.torso.length, 0.04, "0.5 0.5 0.5 1");
  s << "\n";
  if (o.load_mass > 0.0)
    s << "<body name=\"load\" pos=\"0 0 " << o.loadPosition(d) << "\"><inertial pos=\"0 0 0\" mass=\""
      << o.load_mass << "\" diaginertia=\"0 0 0\"/><geom type=\"box\" size=\"0.06 0.06 0.04\" contype=\"0\""
      << " conaffinity=\"0\" group=\"1\" rgba=\"0.9 0.75 0.1 1\"/></body>\n";
  leg(s, d, o, c, 0, armature);
  s << "\n";
  leg(s, d, o, c, 1, armature);
  s << "\n</body>\n</worldbody>\n<actuator>";
  for (int i = 0; i < 2; ++i)
    s << "<motor name=\"" << mjcf::kHip[i] << "\" joint=\"" << mjcf::kHip[i]
      << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-150 150\"/>";
  for (int i = 0; i < 2; ++i)
    s << "<motor name=\"" << mjcf::kKnee[i] << "\" joint=\"" << mjcf::kKnee[i]
      << "\" gear=\"1\" ctrllimited=\"true\" ctrlrange=\"-150 150\"/>";
  s << "</actuator>\n</mujoco>\n";
  return s.str();
}

mjModel* loadMjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "rabbit_plant.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot create the virtual model file");
  const int f = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[f], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(file, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return m;
}

MujocoRabbitModel::MujocoRabbitModel(const walking::Description& d, const walking::Options& o,
                                     const MujocoSettings& settings)
    : xml_(mujocoMjcf(d, o, settings, nullptr)) {
  m_ = loadMjcf(xml_);
  d_ = mj_makeData(m_);
  const char* names[7] = {mjcf::kSlideX, mjcf::kSlideZ, mjcf::kPitch, mjcf::kHip[0],
                          mjcf::kHip[1], mjcf::kKnee[0], mjcf::kKnee[1]};
  for (int i = 0; i < 7; ++i) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, names[i]);
    if (j < 0) throw std::runtime_error(std::string("MuJoCo model: no joint named ") + names[i]);
    dof_[static_cast<std::size_t>(i)] = m_->jnt_dofadr[j];
    qpos_[static_cast<std::size_t>(i)] = m_->jnt_qposadr[j];
  }
  z0_ = m_->body_pos[3 * mj_name2id(m_, mjOBJ_BODY, mjcf::kTorso) + 2];
}

MujocoRabbitModel::~MujocoRabbitModel() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

int MujocoRabbitModel::nv() const { return m_->nv; }

void MujocoRabbitModel::forward(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  for (std::size_t i = 0; i < 7; ++i) {
    d_->qpos[qpos_[i]] = q[static_cast<Eigen::Index>(i)];
    d_->qvel[dof_[i]] = v[static_cast<Eigen::Index>(i)];
  }
  d_->qpos[qpos_[1]] -= z0_;
  mj_forward(m_, d_);
}

Eigen::MatrixXd MujocoRabbitModel::massMatrix() const {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m_->nv, m_->nv);
  mj_fullM(m_, full.data(), d_->qM);
  Eigen::MatrixXd M(7, 7);
  for (std::size_t i = 0; i < 7; ++i)
    for (std::size_t j = 0; j < 7; ++j)
      M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = full(dof_[i], dof_[j]);
  return M;
}

Eigen::VectorXd MujocoRabbitModel::biasForces() const {
  Eigen::VectorXd h(7);
  for (std::size_t i = 0; i < 7; ++i) h[static_cast<Eigen::Index>(i)] = d_->qfrc_bias[dof_[i]];
  return h;
}

}  // namespace rcbf::walking

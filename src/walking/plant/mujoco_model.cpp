// The MJCF of the MuJoCo plant.
#include "rcbf/walking/plant/mujoco_model.hpp"

#include <sstream>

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

std::string mujocoMjcf(const walking::Description& d, const walking::Options& o, const MujocoSettings& c) {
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
    << "<geom name=\"" << mjcf::kGround << "\" type=\"plane\" size=\"0 0 1\" contype=\"2\" conaffinity=\"1\""
    << " rgba=\"0.6 0.6 0.55 1\"";
  contactAttributes(s, c);
  s << "/>\n"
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

}  // namespace rcbf::walking

// The URDF reader and writer: RABBIT's URDF (laid out as FROST's five_link_walker.urdf) has models/rabbit.yaml's
// dynamics, the second biped's mass matrix matches the kinetic energy of the URDF's own kinematics, round trips,
// and one refusal an element kind.
#include "../../common/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/model/planar.hpp"
#include "rcbf/walking/robot/biped.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/urdf_file.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <string>

namespace {

using namespace rcbf::walking;
using rcbf::model::Base;
using rcbf::model::Link;
using rcbf::model::Planar;
using rcbf::model::Vec2;
using rcbf::model::Workspace;

std::string dataFile(const std::string& name) { return rcbf::dataPath(name); }

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

void expectSameDescription(const Description& a, const Description& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.gravity, b.gravity);
  for (const auto& [x, y] : {std::pair{&a.torso, &b.torso}, {&a.femur, &b.femur}, {&a.tibia, &b.tibia}}) {
    EXPECT_EQ(x->mass, y->mass);
    EXPECT_EQ(x->length, y->length);
    EXPECT_EQ(x->inertia, y->inertia);
    EXPECT_EQ(x->com, y->com);
  }
  EXPECT_EQ(a.actuators.gear_ratio, b.actuators.gear_ratio);
  EXPECT_EQ(a.actuators.rotor_inertia, b.actuators.rotor_inertia);
}

Eigen::VectorXd randomState(std::mt19937& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x(i) = u(rng);
  return x;
}

// The planar tree of the URDF file as it is written (its link frames, joint angles and COMs, not the reader's
// Description), with gear^2 J_rotor at the four joints when `rotor`: joints about +y with unrotated origins only.
Planar urdfFrames(const urdf::ModelInterface& m, const UrdfBiped& u, double armature) {
  Planar p(Base::Floating, Vec2(0.0, -9.81));
  auto add = [&](const std::string& name, int parent) {
    const urdf::LinkConstSharedPtr l = m.getLink(name);
    Vec2 joint = Vec2::Zero();
    if (parent >= 0) {
      const urdf::Vector3& o = l->parent_joint->parent_to_joint_origin_transform.position;
      joint = Vec2(o.x, o.z);
      EXPECT_EQ(l->parent_joint->axis.y, 1.0);
    }
    const urdf::Inertial& in = *l->inertial;
    return p.addLink({name, parent, joint, in.mass, Vec2(in.origin.position.x, in.origin.position.z), in.iyy,
                      parent >= 0 ? armature : 0.0});
  };
  const int t = add(u.links[0], -1);
  const int f1 = add(u.links[1], t), f2 = add(u.links[2], t);
  add(u.links[3], f1);
  add(u.links[4], f2);
  return p;
}

TEST(UrdfFile, RabbitReadsAsTheYamlModel) {
  const UrdfBiped u = readUrdf(dataFile("models/rabbit.urdf"));
  Description yaml = loadModel(dataFile("models/rabbit.yaml"));
  yaml.source = u.description.source;
  expectSameDescription(u.description, yaml);
  // Leg 1 is the first hip in urdfdom's order (by name): q1_left.
  EXPECT_EQ(u.links[0], "torso");
  EXPECT_EQ(u.links[1], "left_thigh");
  EXPECT_EQ(u.links[4], "right_shin");
  const char* names[4] = {"q1_left", "q1_right", "q2_left", "q2_right"};
  const char* coords[4] = {"q31", "q32", "q41", "q42"};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(u.joints[k].name, names[k]);
    EXPECT_EQ(u.joints[k].coordinate, coords[k]);
    EXPECT_EQ(u.joints[k].sign, 1.0);
    // The legs point up at zero hip angle in FROST's layout: the model's hip angle is the URDF's + pi.
    EXPECT_NEAR(u.joints[k].offset, k < 2 ? std::numbers::pi : 0.0, 1e-15);
    EXPECT_FALSE(u.joints[k].lower.has_value());
  }
  EXPECT_EQ(u.torso_offset, 0.0);
  // loadModel dispatches on the extension.
  expectSameDescription(loadModel(dataFile("models/rabbit.urdf")), yaml);
}

// M and h of the model read from the URDF equal the YAML model's, and equal those of the URDF's own frames (legs
// up, q_urdf = q_model - offset) to 1e-12, at random states, with and without the reflected rotor inertia.
TEST(UrdfFile, RabbitDynamicsEqualTheYamlModels) {
  const std::string path = dataFile("models/rabbit.urdf");
  const UrdfBiped u = readUrdf(path);
  const Description yaml = loadModel(dataFile("models/rabbit.yaml"));
  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(path);
  ASSERT_TRUE(m);
  std::mt19937 rng(7);
  double worst_yaml = 0.0, worst_frames = 0.0;
  for (const bool rotor : {false, true}) {
    Options o;
    o.rotor_inertia = rotor;
    const Planar from_urdf = makeBiped(u.description, o), from_yaml = makeBiped(yaml, o);
    const Planar frames = urdfFrames(*m, u, rotor ? u.description.actuators.reflectedInertia() : 0.0);
    Workspace w1(from_urdf), w2(from_yaml), w3(frames);
    for (int s = 0; s < 100; ++s) {
      const Eigen::VectorXd q = randomState(rng, 7, 3.0), v = randomState(rng, 7, 4.0);
      Eigen::VectorXd qf = q;  // the URDF's joint angles
      for (int k = 0; k < 4; ++k) qf(3 + k) = u.joints[k].sign * (q(3 + k) - u.joints[k].offset);
      qf(2) = q(2) - u.torso_offset;
      const Eigen::MatrixXd M1 = rcbf::model::massMatrix(from_urdf, w1, q);
      const Eigen::MatrixXd M2 = rcbf::model::massMatrix(from_yaml, w2, q);
      const Eigen::MatrixXd M3 = rcbf::model::massMatrix(frames, w3, qf);
      const Eigen::VectorXd h1 = rcbf::model::biasForces(from_urdf, w1, q, v);
      const Eigen::VectorXd h2 = rcbf::model::biasForces(from_yaml, w2, q, v);
      const Eigen::VectorXd h3 = rcbf::model::biasForces(frames, w3, qf, v);
      worst_yaml = std::max({worst_yaml, maxAbs(M1 - M2), maxAbs(h1 - h2)});
      worst_frames = std::max({worst_frames, maxAbs(M1 - M3), maxAbs(h1 - h3) / std::max(1.0, maxAbs(h1))});
    }
  }
  EXPECT_EQ(worst_yaml, 0.0);  // the same numbers make the same tree
  EXPECT_LT(worst_frames, 1e-12) << worst_frames;
}

// The second biped: its numbers, and M against the URDF's own 3-D kinematics (urdfdom's poses, Eigen's rotations):
// 1/2 v'Mv = sum 1/2 m |v_com|^2 + 1/2 I_y w^2 with the velocities by central differences of the positions, and
// the gravity part of h = dV/dq.
struct Kinematics {
  Eigen::Vector3d com[5];
  double angle[5];
};

Kinematics forward(const urdf::ModelInterface& m, const UrdfBiped& u, const Eigen::VectorXd& q) {
  auto pose = [](const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
    t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
    return t;
  };
  std::map<std::string, double> angle;  // URDF joint angles from the model's coordinates
  for (int k = 0; k < 4; ++k) angle[u.joints[k].name] = u.joints[k].sign * (q(3 + k) - u.joints[k].offset);
  Kinematics out;
  std::map<std::string, Eigen::Isometry3d> world;
  Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
  root.translate(Eigen::Vector3d(q(0), 0.0, q(1)));  // the hip is the root frame's origin in both bipeds
  root.rotate(Eigen::AngleAxisd(q(2) - u.torso_offset, Eigen::Vector3d::UnitY()));
  world[u.links[0]] = root;
  for (int i = 1; i < 5; ++i) {
    const urdf::LinkConstSharedPtr l = m.getLink(u.links[i]);
    const urdf::Joint& j = *l->parent_joint;
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    world[l->name] = world.at(j.parent_link_name) * pose(j.parent_to_joint_origin_transform) *
                     Eigen::AngleAxisd(angle.at(j.name), axis);
  }
  for (int i = 0; i < 5; ++i) {
    const Eigen::Isometry3d& t = world.at(u.links[i]);
    const urdf::Vector3& c = m.getLink(u.links[i])->inertial->origin.position;
    out.com[i] = t * Eigen::Vector3d(c.x, c.y, c.z);
    out.angle[i] = std::atan2(t.linear()(0, 2), t.linear()(0, 0));
  }
  return out;
}

double inertiaAboutY(const urdf::Inertial& in) {
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(in.origin.rotation.w, in.origin.rotation.x, in.origin.rotation.y, in.origin.rotation.z)
          .toRotationMatrix();
  return (R * I * R.transpose())(1, 1);
}

TEST(UrdfFile, CompactBipedMatchesItsOwnKinematics) {
  const std::string path = dataFile("models/compact.urdf");
  const UrdfBiped u = readUrdf(path);
  const Description& d = u.description;
  EXPECT_EQ(d.name, "compact");
  EXPECT_NEAR(d.totalMass(), 34.8, 1e-12);
  EXPECT_EQ(d.torso.length, 0.5);  // the fixed frame head
  EXPECT_EQ(d.torso.com, 0.18);
  EXPECT_EQ(d.torso.inertia, 1.6);
  EXPECT_EQ(d.femur.length, 0.3);
  EXPECT_NEAR(d.femur.inertia, 0.12, 1e-15);  // the yawed inertial frame's ixx
  EXPECT_EQ(d.femur.com, 0.12);
  EXPECT_EQ(d.tibia.length, 0.36);  // the fixed frame sole
  EXPECT_EQ(d.tibia.com, 0.15);
  EXPECT_EQ(d.tibia.inertia, 0.09);
  EXPECT_EQ(d.actuators.gear_ratio, 80.0);
  EXPECT_EQ(d.actuators.rotor_inertia, 1.5e-4);
  EXPECT_EQ(u.joints[0].name, "hip_a");
  EXPECT_EQ(u.joints[2].name, "knee_a");
  EXPECT_EQ(u.joints[0].sign, 1.0);
  EXPECT_EQ(u.joints[2].sign, -1.0);
  for (const UrdfJoint& j : u.joints) EXPECT_EQ(j.offset, 0.0) << j.name;
  // The knee about -y: the limit [-2.5, 0.05] of the URDF is [-0.05, 2.5] in the model's coordinate.
  ASSERT_TRUE(u.joints[2].lower && u.joints[2].upper);
  EXPECT_EQ(*u.joints[2].lower, -0.05);
  EXPECT_EQ(*u.joints[2].upper, 2.5);

  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(path);
  ASSERT_TRUE(m);
  double mass[5], inertia[5];
  for (int i = 0; i < 5; ++i) {
    const urdf::Inertial& in = *m->getLink(u.links[i])->inertial;
    mass[i] = in.mass;
    inertia[i] = inertiaAboutY(in);
  }
  const Planar p = makeBiped(d);
  Workspace w(p);
  std::mt19937 rng(3);
  const double h = 1e-6;
  double worst_ke = 0.0, worst_gravity = 0.0, min_eig = 1e9, asym = 0.0;
  for (int s = 0; s < 50; ++s) {
    const Eigen::VectorXd q = randomState(rng, 7, 2.0), v = randomState(rng, 7, 3.0);
    const Eigen::MatrixXd M = rcbf::model::massMatrix(p, w, q);
    asym = std::max(asym, maxAbs(M - M.transpose()));
    min_eig = std::min(min_eig, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff());
    const Kinematics a = forward(*m, u, q + h * v), b = forward(*m, u, q - h * v);
    double ke = 0.0;
    for (int i = 0; i < 5; ++i) {
      const Eigen::Vector3d vc = (a.com[i] - b.com[i]) / (2.0 * h);
      const double wy = std::remainder(a.angle[i] - b.angle[i], 2.0 * std::numbers::pi) / (2.0 * h);
      ke += 0.5 * mass[i] * vc.squaredNorm() + 0.5 * inertia[i] * wy * wy;
    }
    const double ke_model = 0.5 * v.dot(M * v);
    worst_ke = std::max(worst_ke, std::abs(ke - ke_model) / ke_model);
    // Gravity: h(q, 0) = dV/dq, V = sum m g z_com.
    const Eigen::VectorXd g = rcbf::model::biasForces(p, w, q, Eigen::VectorXd::Zero(7));
    for (int k = 0; k < 7; ++k) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(7);
      e(k) = h;
      const Kinematics up = forward(*m, u, q + e), down = forward(*m, u, q - e);
      double dv = 0.0;
      for (int i = 0; i < 5; ++i) dv += mass[i] * 9.81 * (up.com[i].z() - down.com[i].z()) / (2.0 * h);
      worst_gravity = std::max(worst_gravity, std::abs(dv - g(k)));
    }
  }
  EXPECT_EQ(asym, 0.0);
  EXPECT_GT(min_eig, 1e-3);
  EXPECT_LT(worst_ke, 1e-7) << worst_ke;
  EXPECT_LT(worst_gravity, 1e-6) << worst_gravity;
}

TEST(UrdfFile, RoundTrips) {
  for (const char* file : {"models/rabbit.yaml", "models/compact.urdf"}) {
    const Description d = loadModel(dataFile(file));
    const Description y = parseModel(writeModel(d), "x.yaml");
    expectSameDescription(y, d);
    const UrdfBiped u = parseUrdf(writeUrdf(d), "x.urdf");
    expectSameDescription(u.description, d);
    for (const UrdfJoint& j : u.joints) {
      EXPECT_EQ(j.sign, 1.0);
      EXPECT_EQ(j.offset, 0.0);
    }
  }
}

// The writer's URDF of RABBIT with `from` replaced by `to` (first occurrence), and the reader's message for it.
std::string refusal(const std::string& from, const std::string& to) {
  std::string s = writeUrdf(loadModel(dataFile("models/rabbit.yaml")));
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return "";
  s.replace(at, from.size(), to);
  try {
    parseUrdf(s, "x.urdf");
  } catch (const rcbf::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(UrdfFile, RefusesWhatTheModelCannotHold) {
  EXPECT_EQ(refusal("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 0 0\"/>"),
            "x.urdf: joint hip_1: axis 1 0 0: expected the common axis 0 1 0 (or 0 -1 0) of the x-z plane");
  EXPECT_EQ(refusal("<parent link=\"femur_1\"/>", "<parent link=\"torso\"/>"),
            "x.urdf: link torso: the root has 3 revolute or continuous child joints: expected two hips (a "
            "five-link biped)");
  EXPECT_EQ(refusal("<origin xyz=\"0 0 -0.11\"", "<origin xyz=\"0.02 0 -0.11\""),
            "x.urdf: link femur_1: inertial origin: the COM lies 0.02 m off the line from its joint to its end (the "
            "model holds COMs on the link's line)");
  EXPECT_EQ(refusal("<origin xyz=\"0 0 -0.24\" rpy=\"0 0 0\"/>\n      <mass value=\"3.2\"/>\n      <inertia ixx=\"0\" "
                    "ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0\"/>",
                    "<origin xyz=\"0 0 -0.24\" rpy=\"0 0 0\"/>\n      <mass value=\"3.3\"/>\n      <inertia ixx=\"0\" "
                    "ixy=\"0\" ixz=\"0\" iyy=\"0.2\" iyz=\"0\" izz=\"0\"/>"),
            "x.urdf: link tibia_2: mass 3.2 differs from tibia_1's 3.3 (the model holds two equal legs)");
  const std::string tibia = "<link name=\"tibia_1\">\n    <inertial>\n      <origin xyz=\"0 0 -0.24\" rpy=\"0 0 0\"/>\n"
                            "      <mass value=\"3.2\"/>\n      <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0.2\" "
                            "iyz=\"0\" izz=\"0\"/>\n    </inertial>\n  </link>";
  EXPECT_EQ(refusal(tibia, "<link name=\"tibia_1\"/>"),
            "x.urdf: link tibia_1: no <inertial>: expected its mass, COM and inertia");
  EXPECT_EQ(refusal("type=\"continuous\"", "type=\"floating\""),
            "x.urdf: joint hip_1: type floating: expected revolute or continuous (or fixed, to a massless frame)");
  EXPECT_EQ(refusal("<origin xyz=\"0 0 -0.4\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 0 -0.4\" rpy=\"0.1 0 0\"/>"),
            "x.urdf: joint knee_1: origin rpy 0.1 0 0: expected a rotation about the common axis y only (rpy 0 P 0)");
  EXPECT_EQ(refusal("<link name=\"foot_1\"/>", "<link name=\"foot_1\"><inertial><mass value=\"0.5\"/><inertia ixx=\"0\" "
                                               "ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link>"),
            "x.urdf: link foot_1: fixed to tibia_1 with mass 0.5 kg: expected a massless frame (the model holds five "
            "bodies)");
  EXPECT_EQ(refusal("<parent link=\"tibia_1\"/>\n    <child link=\"foot_1\"/>", "<parent link=\"femur_1\"/>\n    <child link=\"foot_1\"/>"),
            "x.urdf: link tibia_1: no fixed child frame and no collision or visual geometry give its length: add a "
            "fixed child frame at the foot");
  EXPECT_EQ(refusal("<mechanicalReduction>50</mechanicalReduction>", "<mechanicalReduction>40</mechanicalReduction>"),
            "x.urdf: transmission hip_2_transmission: mechanicalReduction 50, motorInertia 0.000332 differ from "
            "transmission hip_1_transmission's (the model holds one gear ratio and rotor inertia)");
  EXPECT_EQ(refusal("<joint name=\"knee_2\"/>", "<joint name=\"nothing\"/>"),
            "x.urdf: joint knee_2: no transmission while others have one: expected one for each hip and knee");
  EXPECT_EQ(refusal("<robot", "<robot><robot").substr(0, 14), "x.urdf: line 1");  // where TinyXML stops
  EXPECT_EQ(refusal("<child link=\"femur_1\"/>", "<child link=\"femur_9\"/>").substr(0, 17), "x.urdf: urdfdom: ");
}

}  // namespace

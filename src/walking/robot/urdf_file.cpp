// A planar five-link biped from URDF (urdfdom for the tree, TinyXML, urdfdom's own XML parser, for the
// transmissions and rcbf's <gravity>), and the URDF of a description.
#include "rcbf/walking/robot/urdf_file.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"

#include <Eigen/Dense>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace rcbf::walking {

namespace {

using Eigen::Vector2d;

constexpr double kTol = 1e-9;  // m and rad: what counts as zero in a file written to 9 digits or more

// The shortest text that reads back as exactly x.
std::string num(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// Text for an XML attribute value.
std::string escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& element, const std::string& what) const {
    throw rcbf::InputError(source + ": " + element + ": " + what);
  }

  static Vector2d plane(const urdf::Vector3& v) { return {v.x, v.z}; }

  // The pitch of a rotation about y; fail when it turns the y axis (the joints' common axis) away.
  double pitch(const urdf::Rotation& r, const std::string& element) const {
    const urdf::Vector3 y = r * urdf::Vector3(0.0, 1.0, 0.0);
    if (std::abs(y.x) > kTol || std::abs(y.z) > kTol || y.y < 0.0) {
      double rpy[3];
      r.getRPY(rpy[0], rpy[1], rpy[2]);
      std::ostringstream s;
      s.precision(6);
      s << rpy[0] + 0.0 << " " << rpy[1] + 0.0 << " " << rpy[2] + 0.0;  // + 0.0: no "-0"
      fail(element, "origin rpy " + s.str() +
                        ": expected a rotation about the common axis y only (rpy 0 P 0)");
    }
    const urdf::Vector3 x = r * urdf::Vector3(1.0, 0.0, 0.0);
    return std::atan2(-x.z, x.x);
  }

  // +1 or -1: the joint's axis is +y or -y.
  double axisSign(const urdf::Joint& j) const {
    const urdf::Vector3& a = j.axis;
    const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
    if (!(n > 0.0) || std::abs(a.x) > kTol * n || std::abs(a.z) > kTol * n)
      fail("joint " + j.name, "axis " + num(a.x) + " " + num(a.y) + " " + num(a.z) +
                                  ": expected the common axis 0 1 0 (or 0 -1 0) of the x-z plane");
    return a.y > 0.0 ? 1.0 : -1.0;
  }

  // The link's fixed children (massless frames) and its revolute / continuous child joints.
  struct Children {
    std::vector<urdf::JointConstSharedPtr> moving, fixed;
  };
  Children children(const urdf::Link& link) const {
    Children c;
    for (const auto& j : link.child_joints) {
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
        c.moving.push_back(j);
      } else if (j->type == urdf::Joint::FIXED) {
        c.fixed.push_back(j);
      } else {
        static const char* kTypes[] = {"unknown", "revolute", "continuous", "prismatic", "floating", "planar",
                                       "fixed"};
        fail("joint " + j->name, std::string("type ") + kTypes[j->type] +
                                     ": expected revolute or continuous (or fixed, to a massless frame)");
      }
    }
    return c;
  }

  // A fixed child is a frame: no mass, no children of its own that move.
  void checkFrame(const urdf::ModelInterface& m, const urdf::Joint& j) const {
    const urdf::LinkConstSharedPtr l = m.getLink(j.child_link_name);
    if (l->inertial && l->inertial->mass != 0.0)
      fail("link " + l->name, "fixed to " + j.parent_link_name + " with mass " + num(l->inertial->mass) +
                                  " kg: expected a massless frame (the model holds five bodies)");
    if (!l->child_joints.empty())
      fail("link " + l->name, "a frame with child joint " + l->child_joints.front()->name +
                                  ": expected five links (torso, two femurs, two tibias) and massless end frames");
  }

  // The far end of a link without a moving child, in its frame: a fixed child frame's origin (the farthest from
  // `from` when several), else the first collision or visual geometry's end along the line from `from` to its
  // centre (cylinder along that line: centre + length / 2; box: + the half side along it; sphere: + radius).
  Vector2d end(const urdf::ModelInterface& m, const urdf::Link& link, const Children& c, const Vector2d& from,
               const char* what) const {
    if (!c.fixed.empty()) {
      Vector2d best = from;
      for (const auto& j : c.fixed) {
        checkFrame(m, *j);
        const Vector2d p = plane(j->parent_to_joint_origin_transform.position);
        if ((p - from).norm() > (best - from).norm()) best = p;
      }
      if ((best - from).norm() > kTol) return best;
    }
    const urdf::Pose* origin = nullptr;
    const urdf::Geometry* geometry = nullptr;
    const char* kind = "";
    if (link.collision && link.collision->geometry) {
      origin = &link.collision->origin, geometry = link.collision->geometry.get(), kind = "collision";
    } else if (link.visual && link.visual->geometry) {
      origin = &link.visual->origin, geometry = link.visual->geometry.get(), kind = "visual";
    }
    const std::string el = "link " + link.name;
    const std::string add = std::string(": add a fixed child frame at the ") + what;
    if (!geometry) fail(el, std::string("no fixed child frame and no collision or visual geometry give its length") + add);
    const Vector2d centre = plane(origin->position);
    const double d = (centre - from).norm();
    if (d < kTol) fail(el, std::string(kind) + " geometry centred at the joint gives no direction" + add);
    const Vector2d b = (centre - from) / d;
    auto along = [&](const urdf::Vector3& axis) {
      const urdf::Vector3 w = origin->rotation * axis;
      return std::abs(w.x * b.x() + w.z * b.y());
    };
    double extent = 0.0;
    if (geometry->type == urdf::Geometry::CYLINDER) {
      if (std::abs(along(urdf::Vector3(0, 0, 1)) - 1.0) > kTol)
        fail(el, std::string(kind) + " cylinder: expected its axis along the line from the joint to its centre" + add);
      extent = static_cast<const urdf::Cylinder*>(geometry)->length / 2.0;
    } else if (geometry->type == urdf::Geometry::BOX) {
      const urdf::Vector3& s = static_cast<const urdf::Box*>(geometry)->dim;
      const double sides[3] = {s.x, s.y, s.z};
      const urdf::Vector3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      bool found = false;
      for (int i = 0; i < 3 && !found; ++i)
        if (std::abs(along(axes[i]) - 1.0) <= kTol) extent = sides[i] / 2.0, found = true;
      if (!found) fail(el, std::string(kind) + " box: expected a side along the line from the joint to its centre" + add);
    } else if (geometry->type == urdf::Geometry::SPHERE) {
      extent = static_cast<const urdf::Sphere*>(geometry)->radius;
    } else {
      fail(el, std::string(kind) + " mesh: gives no length" + add);
    }
    return from + (d + extent) * b;
  }

  // The link's parameters along its line from `from` (its proximal joint) to `to` (its far end), both in its frame.
  LinkParams params(const urdf::Link& link, const Vector2d& from, const Vector2d& to) const {
    const std::string el = "link " + link.name;
    if (!link.inertial) fail(el, "no <inertial>: expected its mass, COM and inertia");
    const urdf::Inertial& in = *link.inertial;
    if (!(in.mass > 0.0) || !std::isfinite(in.mass)) fail(el, "inertial mass " + num(in.mass) + ": expected > 0 kg");
    LinkParams p;
    p.mass = in.mass;
    p.length = (to - from).norm();
    const Vector2d b = (to - from) / p.length;
    const Vector2d c = plane(in.origin.position) - from;
    const double off = c.x() * b.y() - c.y() * b.x();
    if (std::abs(off) > kTol * std::max(1.0, p.length))
      fail(el, "inertial origin: the COM lies " + num(std::abs(off)) +
                   " m off the line from its joint to its end (the model holds COMs on the link's line)");
    p.com = std::clamp(c.dot(b), 0.0, p.length);
    if (std::abs(p.com - c.dot(b)) > kTol)
      fail(el, "inertial origin: the COM at " + num(c.dot(b)) + " m along the link lies outside [0, " +
                   num(p.length) + "] m");
    // The inertia about the plane's normal y: e_y' R I R' e_y with R the inertial frame's rotation.
    const urdf::Vector3 y = in.origin.rotation.GetInverse() * urdf::Vector3(0.0, 1.0, 0.0);
    const double I[3][3] = {{in.ixx, in.ixy, in.ixz}, {in.ixy, in.iyy, in.iyz}, {in.ixz, in.iyz, in.izz}};
    const double v[3] = {y.x, y.y, y.z};
    double iy = 0.0;
    for (int r = 0; r < 3; ++r)
      for (int s = 0; s < 3; ++s) iy += v[r] * I[r][s] * v[s];
    if (!(iy >= 0.0) || !std::isfinite(iy)) fail(el, "inertia about y " + num(iy) + ": expected >= 0 kg m^2");
    p.inertia = std::abs(iy) < 1e-15 ? 0.0 : iy;
    return p;
  }

  // Angle of the direction b in a frame, as R(beta) (0, 1) = (sin beta, cos beta).
  static double angle(const Vector2d& b) { return std::atan2(b.x(), b.y()); }

  static double wrap(double a) {
    a = std::remainder(a, 2.0 * std::numbers::pi);
    if (std::abs(a) < 1e-15) a = 0.0;
    return a <= -std::numbers::pi + 1e-15 ? a + 2.0 * std::numbers::pi : a;
  }

  void sameLink(const urdf::Link& a, const LinkParams& pa, const urdf::Link& b, const LinkParams& pb) const {
    for (const auto& [what, x, y] : {std::tuple{"mass", pa.mass, pb.mass}, {"length", pa.length, pb.length},
                                     {"inertia", pa.inertia, pb.inertia}, {"com", pa.com, pb.com}})
      if (std::abs(x - y) > kTol * std::max(1.0, std::abs(x)))
        fail("link " + b.name, std::string(what) + " " + num(y) + " differs from " + a.name + "'s " + num(x) +
                                   " (the model holds two equal legs)");
  }
};

// The text of the one element `name` under `parent` (or under its <actuator>), as a number; nothing if absent.
std::optional<double> transmissionValue(const Reader& r, const TiXmlElement& t, const char* name,
                                        const std::string& element) {
  const TiXmlElement* e = t.FirstChildElement(name);
  if (!e)
    for (const TiXmlElement* a = t.FirstChildElement("actuator"); a && !e; a = a->NextSiblingElement("actuator"))
      e = a->FirstChildElement(name);
  if (!e) return std::nullopt;
  const char* text = e->GetText();
  char* endp = nullptr;
  const double x = text ? std::strtod(text, &endp) : 0.0;
  if (!text || endp == text || *endp != '\0' || !std::isfinite(x))
    r.fail(element, std::string(name) + " '" + (text ? text : "") + "': expected a number");
  return x;
}

// console_bridge's messages of one urdfdom parse, kept for the one-line error instead of printed.
class Capture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

urdf::ModelInterfaceSharedPtr parseTree(const Reader& r, const std::string& xml) {
  static std::mutex mutex;  // console_bridge's handler is global
  const std::lock_guard<std::mutex> lock(mutex);
  Capture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  if (!m) r.fail("urdfdom", capture.first.empty() ? std::string("not a URDF robot") : capture.first);
  return m;
}

UrdfBiped parse(const std::string& xml, const std::string& source) {
  const Reader r{source};
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    r.fail("line " + std::to_string(doc.ErrorRow()), std::string("XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) r.fail("(top level)", "expected a <robot> element");
  const urdf::ModelInterfaceSharedPtr m = parseTree(r, xml);

  UrdfBiped out;
  Description& d = out.description;
  d.source = source;
  d.name = m->getName();
  d.gravity = 9.81;
  if (const TiXmlElement* g = robot->FirstChildElement("gravity")) {
    double v = 0.0;
    if (g->QueryDoubleAttribute("value", &v) != TIXML_SUCCESS || !(v > 0.0) || !std::isfinite(v))
      r.fail("gravity", "value: expected a number > 0 (m/s^2, along -z)");
    d.gravity = v;
  }

  // The topology from the root: torso -> two hips -> femur -> knee -> tibia, massless fixed frames anywhere.
  const urdf::Link& torso = *m->getRoot();
  const Reader::Children tc = r.children(torso);
  if (tc.moving.size() != 2)
    r.fail("link " + torso.name, "the root has " + std::to_string(tc.moving.size()) +
                                     " revolute or continuous child joints: expected two hips (a five-link biped)");
  const urdf::Link* femur[2];
  const urdf::Link* tibia[2];
  const urdf::Joint* joint[4];  // hip_1, hip_2, knee_1, knee_2
  Reader::Children fc[2], bc[2];
  for (int i = 0; i < 2; ++i) {
    joint[i] = tc.moving[static_cast<std::size_t>(i)].get();
    femur[i] = m->getLink(joint[i]->child_link_name).get();
    fc[i] = r.children(*femur[i]);
    if (fc[i].moving.size() != 1)
      r.fail("link " + femur[i]->name, "has " + std::to_string(fc[i].moving.size()) +
                                           " revolute or continuous child joints: expected one knee");
    for (const auto& j : fc[i].fixed) r.checkFrame(*m, *j);
    joint[2 + i] = fc[i].moving.front().get();
    tibia[i] = m->getLink(joint[2 + i]->child_link_name).get();
    bc[i] = r.children(*tibia[i]);
    if (!bc[i].moving.empty())
      r.fail("joint " + bc[i].moving.front()->name, "a third joint in the leg of " + joint[i]->name +
                                                        ": expected two links a leg (femur, tibia)");
  }
  out.links = {torso.name, femur[0]->name, femur[1]->name, tibia[0]->name, tibia[1]->name};

  double sign[4], rho[4];
  for (int k = 0; k < 4; ++k) {
    sign[k] = r.axisSign(*joint[k]);
    rho[k] = r.pitch(joint[k]->parent_to_joint_origin_transform.rotation, "joint " + joint[k]->name);
  }
  const Vector2d hip = Reader::plane(joint[0]->parent_to_joint_origin_transform.position);
  const Vector2d hip2 = Reader::plane(joint[1]->parent_to_joint_origin_transform.position);
  if ((hip - hip2).norm() > kTol)
    r.fail("joint " + joint[1]->name, "origin x z " + num(hip2.x()) + " " + num(hip2.y()) + ": expected at " +
                                          joint[0]->name + "'s x z " + num(hip.x()) + " " + num(hip.y()) +
                                          " (the model has both hips at one point)");

  // Lines: torso from the hip to its top, femur from the hip to the knee, tibia from the knee to the foot.
  const Vector2d torso_top = r.end(*m, torso, tc, hip, "torso's top");
  const LinkParams t = r.params(torso, hip, torso_top);
  LinkParams f[2], b[2];
  double beta_f[2], beta_b[2];
  for (int i = 0; i < 2; ++i) {
    const Vector2d knee = Reader::plane(joint[2 + i]->parent_to_joint_origin_transform.position);
    if (knee.norm() < kTol) r.fail("joint " + joint[2 + i]->name, "origin at the hip: expected the femur's length");
    f[i] = r.params(*femur[i], Vector2d::Zero(), knee);
    const Vector2d foot = r.end(*m, *tibia[i], bc[i], Vector2d::Zero(), "foot");
    b[i] = r.params(*tibia[i], Vector2d::Zero(), foot);
    beta_f[i] = Reader::angle(knee);
    beta_b[i] = Reader::angle(foot);
  }
  r.sameLink(*femur[0], f[0], *femur[1], f[1]);
  r.sameLink(*tibia[0], b[0], *tibia[1], b[1]);
  d.torso = t, d.femur = f[0], d.tibia = b[0];

  const double beta_t = Reader::angle(torso_top - hip);
  out.torso_offset = Reader::wrap(beta_t);
  static const char* kCoords[4] = {"q31", "q32", "q41", "q42"};
  for (int k = 0; k < 4; ++k) {
    const int i = k % 2;
    UrdfJoint& u = out.joints[static_cast<std::size_t>(k)];
    u.name = joint[k]->name;
    u.coordinate = kCoords[k];
    u.sign = sign[k];
    // Hip: femur line = torso line + q_hip + pi (legs hang down at zero); knee: tibia line = femur line + q_knee.
    u.offset = Reader::wrap(k < 2 ? rho[k] + beta_f[i] - beta_t - std::numbers::pi : rho[k] + beta_b[i] - beta_f[i]);
    if (joint[k]->type == urdf::Joint::REVOLUTE && joint[k]->limits) {
      const double lo = joint[k]->limits->lower, hi = joint[k]->limits->upper;
      if (!(lo <= hi)) r.fail("joint " + u.name, "limit lower " + num(lo) + " > upper " + num(hi));
      u.lower = u.sign > 0 ? lo + u.offset : -hi + u.offset;
      u.upper = u.sign > 0 ? hi + u.offset : -lo + u.offset;
    }
  }

  // Transmissions: one for each of the four joints or none (gear ratio 1, no rotor); all equal.
  std::map<std::string, std::pair<double, double>> trans;  // joint -> (reduction, motor inertia)
  std::map<std::string, std::string> trans_name;
  for (const TiXmlElement* e = robot->FirstChildElement("transmission"); e; e = e->NextSiblingElement("transmission")) {
    const char* tn = e->Attribute("name");
    const std::string el = std::string("transmission ") + (tn ? tn : "(unnamed)");
    const TiXmlElement* j = e->FirstChildElement("joint");
    const char* jn = j ? j->Attribute("name") : nullptr;
    if (!jn) r.fail(el, "expected <joint name=\"...\"/>");
    const std::optional<double> red = transmissionValue(r, *e, "mechanicalReduction", el);
    const double inertia = transmissionValue(r, *e, "motorInertia", el).value_or(0.0);
    if (!red || !(*red > 0.0)) r.fail(el, "mechanicalReduction: expected a number > 0");
    if (!(inertia >= 0.0)) r.fail(el, "motorInertia " + num(inertia) + ": expected a number >= 0 (kg m^2)");
    trans[jn] = {*red, inertia};
    trans_name[jn] = el;
  }
  d.actuators = {1.0, 0.0};
  if (!trans.empty()) {
    const UrdfJoint* first = nullptr;
    for (const UrdfJoint& u : out.joints) {
      const auto it = trans.find(u.name);
      if (it == trans.end())
        r.fail("joint " + u.name, "no transmission while others have one: expected one for each hip and knee");
      if (!first) {
        first = &u;
        d.actuators = {it->second.first, it->second.second};
      } else if (it->second.first != d.actuators.gear_ratio || it->second.second != d.actuators.rotor_inertia) {
        r.fail(trans_name[u.name], "mechanicalReduction " + num(it->second.first) + ", motorInertia " +
                                       num(it->second.second) + " differ from " + trans_name[first->name] +
                                       "'s (the model holds one gear ratio and rotor inertia)");
      }
    }
  }
  return out;
}

}  // namespace

bool isUrdfPath(const std::string& path) {
  if (path.size() < 5) return false;
  std::string ext = path.substr(path.size() - 5);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".urdf";
}

UrdfBiped parseUrdf(const std::string& xml, const std::string& source) { return parse(xml, source); }

UrdfBiped readUrdf(const std::string& path) { return parse(yaml::readFile(path, "the URDF file"), path); }

std::string writeUrdf(const Description& d) {
  std::ostringstream s;
  auto inertial = [&](const LinkParams& l, double dir) {
    s << "    <inertial>\n      <origin xyz=\"0 0 " << num(dir * l.com) << "\" rpy=\"0 0 0\"/>\n"
      << "      <mass value=\"" << num(l.mass) << "\"/>\n"
      << "      <inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"" << num(l.inertia) << "\" iyz=\"0\" izz=\"0\"/>\n"
      << "    </inertial>\n";
  };
  auto link = [&](const std::string& name, const LinkParams& l, double dir) {
    s << "  <link name=\"" << name << "\">\n";
    inertial(l, dir);
    s << "  </link>\n";
  };
  auto frame = [&](const std::string& name, const std::string& parent, double z) {
    s << "  <link name=\"" << name << "\"/>\n  <joint name=\"" << name << "_frame\" type=\"fixed\">\n"
      << "    <origin xyz=\"0 0 " << num(z) << "\" rpy=\"0 0 0\"/>\n    <parent link=\"" << parent
      << "\"/>\n    <child link=\"" << name << "\"/>\n  </joint>\n";
  };
  auto joint = [&](const std::string& name, const std::string& parent, const std::string& child, double z) {
    s << "  <joint name=\"" << name << "\" type=\"continuous\">\n    <origin xyz=\"0 0 " << num(z)
      << "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"0 1 0\"/>\n    <parent link=\"" << parent << "\"/>\n    <child link=\""
      << child << "\"/>\n  </joint>\n";
  };
  s << "<?xml version=\"1.0\"?>\n"
    << "<!-- A planar five-link biped written by rcbf (docs/model.md \"URDF\"): links along their lines (torso +z,\n"
    << "     legs -z), joints about 0 1 0 whose angles are the model's coordinates q31 q32 (hips), q41 q42 (knees). -->\n"
    << "<robot name=\"" << escaped(d.name) << "\">\n"
    << "  <!-- rcbf's gravity (m/s^2 along -z); other URDF tools ignore it -->\n"
    << "  <gravity value=\"" << num(d.gravity) << "\"/>\n";
  link("torso", d.torso, 1.0);
  frame("torso_top", "torso", d.torso.length);
  for (const char* leg : {"1", "2"}) {
    const std::string femur = std::string("femur_") + leg, tibia = std::string("tibia_") + leg;
    link(femur, d.femur, -1.0);
    joint(std::string("hip_") + leg, "torso", femur, 0.0);
    link(tibia, d.tibia, -1.0);
    joint(std::string("knee_") + leg, femur, tibia, -d.femur.length);
    frame(std::string("foot_") + leg, tibia, -d.tibia.length);
  }
  for (const char* j : {"hip_1", "hip_2", "knee_1", "knee_2"})
    s << "  <transmission name=\"" << j << "_transmission\" type=\"SimpleTransmission\">\n    <joint name=\"" << j
      << "\"/>\n    <actuator name=\"" << j << "_motor\"/>\n    <mechanicalReduction>"
      << num(d.actuators.gear_ratio) << "</mechanicalReduction>\n    <motorInertia>"
      << num(d.actuators.rotor_inertia) << "</motorInertia>\n  </transmission>\n";
  s << "</robot>\n";
  return s.str();
}

}  // namespace rcbf::walking

// rcbf.model: model file, options, planar tree and its algorithms (include/rcbf/model).
// The algorithms mirror the C++ free functions f(model, workspace, ...) and return numpy copies.
#include "bindings.hpp"
#include "rcbf/model/planar.hpp"
#include "rcbf/walking/robot/biped.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/robot/urdf_file.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>

namespace py = pybind11;

namespace rcbf::python {

namespace {

using namespace rcbf::model;
using namespace rcbf::walking;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using Vec = Eigen::Ref<const VectorXd>;

// The C++ algorithms trust their sizes; from Python a wrong length is a ValueError naming the argument.
void requireSize(const Vec& v, int n, const char* name) {
  if (v.size() != n)
    throw std::invalid_argument(std::string(name) + ": expected length " + std::to_string(n) + ", got " +
                                std::to_string(v.size()));
}

int pointArg(const Planar& model, const py::object& point) {
  if (py::isinstance<py::str>(point)) return model.pointIndex(point.cast<std::string>());
  const int i = point.cast<int>();
  if (i < 0 || i >= model.pointCount())
    throw std::invalid_argument("point: expected an index in [0, " + std::to_string(model.pointCount()) +
                                ") or a point name, got " + std::to_string(i));
  return i;
}

}  // namespace

void bindModel(py::module_& m) {
  m.attr("MAX_LINKS") = kMaxLinks;
  m.attr("MAX_DOF") = kMaxDof;

  py::class_<LinkParams>(m, "LinkParams", "mass (kg), length (m), inertia about the COM (kg m^2), COM distance (m)")
      .def(py::init<>())
      .def_readwrite("mass", &LinkParams::mass)
      .def_readwrite("length", &LinkParams::length)
      .def_readwrite("inertia", &LinkParams::inertia)
      .def_readwrite("com", &LinkParams::com);

  py::class_<Actuators>(m, "Actuators")
      .def(py::init<>())
      .def_readwrite("gear_ratio", &Actuators::gear_ratio)
      .def_readwrite("rotor_inertia", &Actuators::rotor_inertia)
      .def("reflected_inertia", &Actuators::reflectedInertia, "gear_ratio^2 * rotor_inertia (kg m^2)");

  py::class_<Description>(m, "Description", "The contents of a model file (models/rabbit.yaml)")
      .def(py::init<>())
      .def_readwrite("source", &Description::source)
      .def_readwrite("name", &Description::name)
      .def_readwrite("torso", &Description::torso)
      .def_readwrite("femur", &Description::femur)
      .def_readwrite("tibia", &Description::tibia)
      .def_readwrite("gravity", &Description::gravity)
      .def_readwrite("actuators", &Description::actuators)
      .def("total_mass", &Description::totalMass);

  py::class_<Options>(m, "Options", "Model options: torso point load (kg, m from the hip) and rotor inertia")
      .def(py::init([](double load_mass, std::optional<double> load_position, bool rotor_inertia) {
             Options o;
             o.load_mass = load_mass;
             o.load_position = load_position;
             o.rotor_inertia = rotor_inertia;
             return o;
           }),
           py::arg("load_mass") = 0.0, py::arg("load_position") = py::none(), py::arg("rotor_inertia") = false)
      .def_readwrite("load_mass", &Options::load_mass)
      .def_readwrite("load_position", &Options::load_position)
      .def_readwrite("rotor_inertia", &Options::rotor_inertia)
      .def("effective_load_position", &Options::loadPosition, py::arg("description"));

  m.def("default_model_path", &defaultModelPath);
  m.def("load_model", &loadModel, py::arg("path"),
        "reads and validates a model file, YAML or URDF (a path ending in .urdf; ValueError on bad input)");
  m.def("write_model", &writeModel, py::arg("description"), "the YAML model file of a description");

  py::class_<UrdfJoint>(m, "UrdfJoint", "A URDF joint and its model coordinate: q = sign * q_urdf + offset (rad)")
      .def_readonly("name", &UrdfJoint::name)
      .def_readonly("coordinate", &UrdfJoint::coordinate)
      .def_readonly("sign", &UrdfJoint::sign)
      .def_readonly("offset", &UrdfJoint::offset)
      .def_readonly("lower", &UrdfJoint::lower)
      .def_readonly("upper", &UrdfJoint::upper);
  py::class_<UrdfBiped>(m, "UrdfBiped", "A URDF biped: description, joints (hip_1, hip_2, knee_1, knee_2), links")
      .def_readonly("description", &UrdfBiped::description)
      .def_readonly("joints", &UrdfBiped::joints)
      .def_readonly("links", &UrdfBiped::links)
      .def_readonly("torso_offset", &UrdfBiped::torso_offset);
  m.def("read_urdf", &readUrdf, py::arg("path"), "reads a URDF biped with its joint map (docs/model.md \"URDF\")");
  m.def("parse_urdf", &parseUrdf, py::arg("xml"), py::arg("source") = "<string>");
  m.def("model_from_urdf", [](const std::string& path) { return readUrdf(path).description; }, py::arg("path"),
        "the Description of a URDF biped");
  m.def("write_urdf", &writeUrdf, py::arg("description"), "the URDF of a description (zero joint offsets)");
  m.def("parse_model", &parseModel, py::arg("yaml_text"), py::arg("source") = "<string>");
  m.def("validate", &validate, py::arg("description"), py::arg("options"));
  m.def("loaded_torso", &loadedTorso, py::arg("description"), py::arg("options"));

  py::enum_<Base>(m, "Base").value("Floating", Base::Floating).value("Fixed", Base::Fixed);

  py::class_<Link>(m, "Link", "A rigid link and the revolute joint to its parent (body-frame vectors, SI)")
      .def(py::init([](std::string name, int parent, Vec2 joint, double mass, Vec2 com, double inertia,
                       double armature) {
             return Link{std::move(name), parent, joint, mass, com, inertia, armature};
           }),
           py::arg("name"), py::arg("parent") = -1, py::arg("joint") = Vec2::Zero().eval(), py::arg("mass") = 0.0,
           py::arg("com") = Vec2::Zero().eval(), py::arg("inertia") = 0.0, py::arg("armature") = 0.0)
      .def_readwrite("name", &Link::name)
      .def_readwrite("parent", &Link::parent)
      .def_readwrite("joint", &Link::joint)
      .def_readwrite("mass", &Link::mass)
      .def_readwrite("com", &Link::com)
      .def_readwrite("inertia", &Link::inertia)
      .def_readwrite("armature", &Link::armature);

  py::class_<Point>(m, "Point")
      .def_readonly("name", &Point::name)
      .def_readonly("link", &Point::link)
      .def_readonly("offset", &Point::offset);

  py::class_<Planar>(m, "Planar", "Immutable planar kinematic tree (x forward, z up, angles about +y)")
      .def(py::init<Base, Vec2, Vec2>(), py::arg("base"), py::arg("gravity"),
           py::arg("root_position") = Vec2::Zero().eval())
      .def("add_link", &Planar::addLink, py::arg("link"))
      .def("add_point", &Planar::addPoint, py::arg("name"), py::arg("link"), py::arg("offset"))
      .def_property_readonly("base", &Planar::base)
      .def_property_readonly("gravity", &Planar::gravity)
      .def_property_readonly("root_position", &Planar::rootPosition)
      .def_property_readonly("nq", &Planar::nq)
      .def_property_readonly("nv", &Planar::nv)
      .def_property_readonly("links", &Planar::links)
      .def_property_readonly("points", [](const Planar& p) {
        std::vector<Point> pts;
        for (int i = 0; i < p.pointCount(); ++i) pts.push_back(p.point(i));
        return pts;
      })
      .def("angle_index", &Planar::angleIndex, py::arg("link"))
      .def("point_index", &Planar::pointIndex, py::arg("name"))
      .def("link_index", &Planar::linkIndex, py::arg("name"))
      .def("total_mass", &Planar::totalMass);

  m.def("make_biped", &makeBiped, py::arg("description"), py::arg("options") = Options(),
        "floating-base tree, q = [x_hip, z_hip, q_torso, q_hip1, q_hip2, q_knee1, q_knee2]");

  py::class_<Workspace>(m, "Workspace", "Scratch and results of the algorithms for one model (one per thread)")
      .def(py::init<const Planar&>(), py::arg("model"))
      .def_property_readonly("M", [](const Workspace& w) { return MatrixXd(w.M); })
      .def_property_readonly("h", [](const Workspace& w) { return VectorXd(w.h); })
      .def_property_readonly("tau", [](const Workspace& w) { return VectorXd(w.tau); })
      .def_property_readonly("J", [](const Workspace& w) { return MatrixXd(w.J); });

  m.def("forward_kinematics", [](const Planar& p, Workspace& w, const Vec& q, std::optional<VectorXd> v) {
        requireSize(q, p.nq(), "q");
        if (v) {
          requireSize(*v, p.nv(), "v");
          forwardKinematics(p, w, q, *v);
        } else {
          forwardKinematics(p, w, q);
        }
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v") = py::none());
  m.def("mass_matrix", [](const Planar& p, Workspace& w, const Vec& q) {
        requireSize(q, p.nq(), "q");
        return MatrixXd(massMatrix(p, w, q));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), "joint-space inertia M(q) (CRBA), symmetric PD");
  m.def("bias_forces", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        return VectorXd(biasForces(p, w, q, v));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"), "h(q, v) = C(q, v) v + G(q)");
  m.def("rnea", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v, const Vec& a) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        requireSize(a, p.nv(), "a");
        return VectorXd(rnea(p, w, q, v, a));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"), py::arg("a"), "tau = M(q) a + h(q, v)");
  m.def("point_position", [](const Planar& p, Workspace& w, const Vec& q, const py::object& pt) {
        requireSize(q, p.nq(), "q");
        return pointPosition(p, w, q, pointArg(p, pt));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("point"), "world position (m); point: index or name");
  m.def("point_velocity", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v, const py::object& pt) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        return pointVelocity(p, w, q, v, pointArg(p, pt));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"), py::arg("point"));
  m.def("point_jacobian", [](const Planar& p, Workspace& w, const Vec& q, const py::object& pt) {
        requireSize(q, p.nq(), "q");
        return MatrixXd(pointJacobian(p, w, q, pointArg(p, pt)));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("point"), "d(point position)/dq, 2 x nv");
  m.def("point_jdot_qdot", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v, const py::object& pt) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        return pointJdotQdot(p, w, q, v, pointArg(p, pt));
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"), py::arg("point"));
  m.def("kinetic_energy", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        return kineticEnergy(p, w, q, v);
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"), "J, from link velocities");
  m.def("potential_energy", [](const Planar& p, Workspace& w, const Vec& q) {
        requireSize(q, p.nq(), "q");
        return potentialEnergy(p, w, q);
      }, py::arg("model"), py::arg("ws"), py::arg("q"), "J, -sum(m g . p_com)");
  m.def("center_of_mass", [](const Planar& p, Workspace& w, const Vec& q) {
        requireSize(q, p.nq(), "q");
        return centerOfMass(p, w, q);
      }, py::arg("model"), py::arg("ws"), py::arg("q"));
  m.def("linear_momentum", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        return linearMomentum(p, w, q, v);
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"));
  m.def("angular_momentum", [](const Planar& p, Workspace& w, const Vec& q, const Vec& v, const Vec2& about) {
        requireSize(q, p.nq(), "q");
        requireSize(v, p.nv(), "v");
        return angularMomentum(p, w, q, v, about);
      }, py::arg("model"), py::arg("ws"), py::arg("q"), py::arg("v"), py::arg("about") = Vec2::Zero().eval());
}

}  // namespace rcbf::python

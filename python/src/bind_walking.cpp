// rcbf.walking: RABBIT (include/rcbf/walking/robot/rabbit.hpp): stance and extended dynamics, impact map, ground
// reaction, energies; the phase variable, gait files, the virtual constraints (output kinematics, the zero dynamics
// surface, post-impact correction) and the controllers' nominal model RabbitControlModel.
#include "bindings.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/gait/phase.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/contact.hpp"
#include "rcbf/walking/robot/rabbit.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

namespace py = pybind11;

namespace rcbf::python {

namespace {

using namespace rcbf::walking;

// Lets Python classes derive from StanceBarrier (extra barrier rows of RabbitControlModel): count(), name(i) and
// evaluate(ctx, h, Lfh, Lgh), which writes its rows into the numpy views h, Lfh (count) and Lgh (count x 4) of the
// model's AffineTerms storage. ctx and the views are only valid during the call. A Python barrier has no scratch
// (its data is the base StanceBarrierData, not passed to Python).
class PyStanceBarrier : public StanceBarrier {
 public:
  using StanceBarrier::StanceBarrier;
  int count() const override { PYBIND11_OVERRIDE_PURE(int, StanceBarrier, count, ); }
  std::string name(int i) const override { PYBIND11_OVERRIDE_PURE(std::string, StanceBarrier, name, i); }
  void evaluate(StanceBarrierData&, const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h,
                Eigen::Ref<Eigen::VectorXd> Lfh, Eigen::Ref<Eigen::MatrixXd> Lgh) const override {
    py::gil_scoped_acquire gil;
    py::function override = py::get_override(static_cast<const StanceBarrier*>(this), "evaluate");
    if (!override) py::pybind11_fail("StanceBarrier.evaluate(ctx, h, Lfh, Lgh) is not implemented");
    const auto ref = py::return_value_policy::reference;
    override(py::cast(&ctx, ref), py::cast(h, ref), py::cast(Lfh, ref), py::cast(Lgh, ref));
  }
};

void bindRabbit(py::module_& m) {
  m.attr("NQ") = kNq;
  m.attr("NX") = kNx;
  m.attr("NU") = kNu;
  m.attr("NQE") = kNqe;
  m.attr("COORDINATE_NAMES") = std::vector<std::string>(kCoordinateNames, kCoordinateNames + kNq);

  py::class_<GuardSettings>(m, "GuardSettings")
      .def(py::init([](double min_step) { return GuardSettings{min_step}; }), py::arg("min_step") = 0.05)
      .def_readwrite("min_step", &GuardSettings::min_step);
  py::class_<ImpactSettings>(m, "ImpactSettings")
      .def(py::init([](double friction) { return ImpactSettings{friction}; }), py::arg("friction") = 0.8)
      .def_readwrite("friction", &ImpactSettings::friction);

  py::class_<Rabbit>(m, "Rabbit", "RABBIT, q = [q31, q32, q41, q42, q1], x = [q; dq], u = [u31, u32, u41, u42]")
      .def(py::init<const walking::Description&, const walking::Options&>(), py::arg("description"),
           py::arg("options") = walking::Options())
      .def_static("load", &Rabbit::load, py::arg("path"), py::arg("options") = walking::Options(),
                  "reads a model file (e.g. rcbf.model.default_model_path())")
      .def_property_readonly("description", &Rabbit::description)
      .def_property_readonly("options", &Rabbit::options)
      .def_property_readonly("floating", &Rabbit::floating, "7-DOF floating-base tree (rcbf.model.Planar)")
      .def_property_readonly("pinned", &Rabbit::pinned, "5-DOF tree pinned at the stance foot")
      .def("total_mass", &Rabbit::totalMass, "kg, including the load");

  py::class_<RabbitWorkspace>(m, "RabbitWorkspace", "Scratch of the RABBIT functions (one per thread)")
      .def(py::init<const Rabbit&>(), py::arg("rabbit"))
      .def_readonly("D", &RabbitWorkspace::D)
      .def_readonly("H", &RabbitWorkspace::H)
      .def_readonly("De", &RabbitWorkspace::De)
      .def_readonly("He", &RabbitWorkspace::He);

  m.def("input_matrix", &inputMatrix, "B = [I4; 0] (5 x 4)");
  m.def("extended_input_matrix", &extendedInputMatrix, "Be = [I4; 0; 0; 0] (7 x 4)");
  m.def("pinned_dynamics", [](const Rabbit& r, RabbitWorkspace& ws, const Vec5& q, const Vec5& dq) {
        pinnedDynamics(r, ws, q, dq);
        return py::make_tuple(Mat5(ws.D), Vec5(ws.H));
      }, py::arg("rabbit"), py::arg("ws"), py::arg("q"), py::arg("dq"),
      "(D, H) of the pinned stance D ddq + H = B u");
  m.def("acceleration", &acceleration, py::arg("rabbit"), py::arg("ws"), py::arg("x"), py::arg("u"),
        "ddq = D^-1 (B u - H)");
  m.def("stance_vector_fields", [](const Rabbit& r, RabbitWorkspace& ws, const Vec10& x) {
        Vec10 f;
        Mat10x4 g;
        stanceVectorFields(r, ws, x, f, g);
        return py::make_tuple(f, g);
      }, py::arg("rabbit"), py::arg("ws"), py::arg("x"), "(f, g) of x' = f(x) + g(x) u, eq. (1)");
  m.def("extended_dynamics", [](const Rabbit& r, RabbitWorkspace& ws, const Vec7& qe, const Vec7& dqe) {
        extendedDynamics(r, ws, qe, dqe);
        return py::make_tuple(Mat7(ws.De), Vec7(ws.He));
      }, py::arg("rabbit"), py::arg("ws"), py::arg("qe"), py::arg("dqe"),
      "(De, He) of the free 7-DOF model, qe = [q; x_hip; z_hip]");
  m.def("extended_coordinates", &extendedCoordinates, py::arg("rabbit"), py::arg("ws"), py::arg("q"),
        py::arg("stance_foot") = Vec2::Zero().eval());
  m.def("extended_velocity", &extendedVelocity, py::arg("rabbit"), py::arg("ws"), py::arg("q"), py::arg("dq"));
  m.def("extended_foot_position", &extendedFootPosition, py::arg("rabbit"), py::arg("ws"), py::arg("qe"),
        py::arg("swing"));
  m.def("extended_foot_jacobian", &extendedFootJacobian, py::arg("rabbit"), py::arg("ws"), py::arg("qe"),
        py::arg("swing"));
  m.def("extended_foot_jdot_qdot", &extendedFootJdotQdot, py::arg("rabbit"), py::arg("ws"), py::arg("qe"),
        py::arg("dqe"), py::arg("swing"));
  m.def("to_floating_order", &toFloatingOrder, py::arg("qe"));
  m.def("from_floating_order", &fromFloatingOrder, py::arg("q_planar"));

  py::class_<Points>(m, "Points", "Key points of a pinned configuration, stance foot at the origin (m)")
      .def_readonly("stance_foot", &Points::stance_foot)
      .def_readonly("stance_knee", &Points::stance_knee)
      .def_readonly("hip", &Points::hip)
      .def_readonly("swing_knee", &Points::swing_knee)
      .def_readonly("swing_foot", &Points::swing_foot)
      .def_readonly("torso_top", &Points::torso_top)
      .def_readonly("com", &Points::com);
  m.def("points", &points, py::arg("rabbit"), py::arg("ws"), py::arg("q"));
  py::class_<SwingFoot>(m, "SwingFoot", "Swing foot relative to the stance foot: p, v = J dq, J, J' dq")
      .def_readonly("p", &SwingFoot::p)
      .def_readonly("v", &SwingFoot::v)
      .def_readonly("J", &SwingFoot::J)
      .def_readonly("Jdot_dq", &SwingFoot::Jdot_dq);
  m.def("swing_foot", &swingFoot, py::arg("rabbit"), py::arg("ws"), py::arg("x"));
  m.def("swing_foot_height", &swingFootHeight, py::arg("rabbit"), py::arg("ws"), py::arg("q"));
  m.def("guard_armed", &guardArmed, py::arg("rabbit"), py::arg("ws"), py::arg("x"),
        py::arg("settings") = GuardSettings());
  m.def("relabel", &relabel, py::arg("q"));
  m.def("relabel_matrix", &relabelMatrix);

  py::class_<ImpactResult>(m, "ImpactResult")
      .def_readonly("x_plus", &ImpactResult::x_plus)
      .def_readonly("dqe_plus", &ImpactResult::dqe_plus)
      .def_readonly("impulse", &ImpactResult::impulse)
      .def_readonly("step_length", &ImpactResult::step_length)
      .def_readonly("liftoff_velocity", &ImpactResult::liftoff_velocity)
      .def_readonly("friction_ok", &ImpactResult::friction_ok)
      .def_readonly("liftoff_ok", &ImpactResult::liftoff_ok)
      .def_readonly("valid", &ImpactResult::valid)
      .def_readonly("reason", &ImpactResult::reason);
  m.def("impact_map", &impactMap, py::arg("rabbit"), py::arg("ws"), py::arg("x_minus"),
        py::arg("settings") = ImpactSettings(), "rigid plastic impact and leg relabelling");

  py::class_<GroundReaction>(m, "GroundReaction", "lambda = [F; N] = A u + b at the stance foot")
      .def_readonly("A", &GroundReaction::A)
      .def_readonly("b", &GroundReaction::b)
      .def("__call__", &GroundReaction::operator(), py::arg("u"));
  m.def("ground_reaction", py::overload_cast<const Rabbit&, RabbitWorkspace&, const Vec10&>(&groundReaction),
        py::arg("rabbit"), py::arg("ws"), py::arg("x"));
  m.def("ground_reaction_force", &groundReactionForce, py::arg("rabbit"), py::arg("ws"), py::arg("x"),
        py::arg("u"));
  m.def("kinetic_energy", &kineticEnergy, py::arg("rabbit"), py::arg("ws"), py::arg("x"), "1/2 dq' D dq (J)");
  m.def("potential_energy", &potentialEnergy, py::arg("rabbit"), py::arg("ws"), py::arg("q"),
        "J, stance foot at height 0");
  m.def("total_energy", &totalEnergy, py::arg("rabbit"), py::arg("ws"), py::arg("x"));

  py::class_<ContactLimits>(m, "ContactLimits")
      .def_readwrite("min_normal", &ContactLimits::min_normal)
      .def_readwrite("friction", &ContactLimits::friction)
      .def_readwrite("pull_mass", &ContactLimits::pull_mass);
  m.def("contact_limits", &contactLimits, py::arg("rabbit"), py::arg("normal_fraction") = 0.1,
        py::arg("friction") = 0.8, "delta_N = fraction * m g (nominal m), k_f");
  py::class_<ContactRows>(m, "ContactRows", "A u <= b, eq. (12): N >= delta_N, |F| <= k_f N")
      .def_readonly("A", &ContactRows::A)
      .def_readonly("b", &ContactRows::b);
  m.def("contact_rows", &contactRows, py::arg("reaction"), py::arg("limits"), py::arg("pull") = 0.0);
  m.def("contact_margins", &contactMargins, py::arg("lam"), py::arg("limits"));
}

void bindGait(py::module_& m) {
  py::class_<PhaseVariable>(m, "PhaseVariable", "theta(q) = q1 + q31 + beta(q41), s = (theta - theta+) / range")
      .def(py::init<>())
      .def_readwrite("femur_length", &PhaseVariable::femur_length)
      .def_readwrite("tibia_length", &PhaseVariable::tibia_length)
      .def_readwrite("theta_plus", &PhaseVariable::theta_plus)
      .def_readwrite("theta_minus", &PhaseVariable::theta_minus)
      .def("range", &PhaseVariable::range);
  m.def("make_phase_variable", &makePhaseVariable, py::arg("rabbit"), py::arg("theta_plus"),
        py::arg("theta_minus"));
  py::class_<PhaseState>(m, "PhaseState")
      .def_readonly("theta", &PhaseState::theta)
      .def_readonly("dtheta_dq", &PhaseState::dtheta_dq)
      .def_readonly("dtheta", &PhaseState::dtheta)
      .def_readonly("drift", &PhaseState::drift)
      .def_readonly("s", &PhaseState::s)
      .def_readonly("ds", &PhaseState::ds);
  m.def("phase_state", &phaseState, py::arg("phase"), py::arg("q"), py::arg("dq"));
  m.def("phase_angle", &phaseAngle, py::arg("phase"), py::arg("q"));

  py::class_<Gait>(m, "Gait", "Bezier virtual constraints: alpha (4 x (M+1), rad) in the phase s")
      .def(py::init<>())
      .def_readwrite("alpha", &Gait::alpha)
      .def_readwrite("phase", &Gait::phase)
      .def("degree", &Gait::degree);
  py::class_<GaitProperties>(m, "GaitProperties")
      .def_readonly("dtheta_plus", &GaitProperties::dtheta_plus)
      .def_readonly("step_length", &GaitProperties::step_length)
      .def_readonly("step_duration", &GaitProperties::step_duration)
      .def_readonly("speed", &GaitProperties::speed)
      .def_readonly("max_abs_torque", &GaitProperties::max_abs_torque)
      .def_readonly("min_normal_force", &GaitProperties::min_normal_force)
      .def_readonly("max_friction_ratio", &GaitProperties::max_friction_ratio)
      .def_readonly("min_clearance_mid", &GaitProperties::min_clearance_mid)
      .def_readonly("cost_of_transport", &GaitProperties::cost_of_transport)
      .def_readonly("torque_cost", &GaitProperties::torque_cost)
      .def_readonly("zero_dynamics_eigenvalue", &GaitProperties::zero_dynamics_eigenvalue)
      .def_readonly("impact_friction_ratio", &GaitProperties::impact_friction_ratio)
      .def_readonly("liftoff_velocity", &GaitProperties::liftoff_velocity);
  py::class_<GaitFile>(m, "GaitFile")
      .def_readwrite("gait", &GaitFile::gait)
      .def_readonly("properties", &GaitFile::properties)
      .def_readonly("model_file", &GaitFile::model_file)
      .def_readonly("load_mass", &GaitFile::load_mass)
      .def_readonly("rotor_inertia", &GaitFile::rotor_inertia)
      .def_readonly("provenance", &GaitFile::provenance);
  m.def("validate_gait", &validateGait, py::arg("gait"), py::arg("source") = "gait");
  m.def("load_gait", &loadGait, py::arg("path"));
  m.def("parse_gait", &parseGait, py::arg("yaml_text"), py::arg("source") = "<string>");
  m.def("gait_to_yaml", &gaitToYaml, py::arg("file"));
  m.def("default_gait_path", &defaultGaitPath);

  // Virtual constraints y = H0 q - h_d(s(q)) (virtual_constraints.hpp).
  py::class_<OutputTerms>(m, "OutputTerms", "y = H0 q - h_d(s) and y' = Jy dq of a gait at (q, dq) (rad, rad/s)")
      .def_readonly("phase", &OutputTerms::phase)
      .def_readonly("hd", &OutputTerms::hd)
      .def_readonly("dhd", &OutputTerms::dhd)
      .def_readonly("ddhd", &OutputTerms::ddhd)
      .def_readonly("y", &OutputTerms::y)
      .def_readonly("dy", &OutputTerms::dy)
      .def_readonly("Jy", &OutputTerms::Jy);
  m.def("output_selection", &outputSelection, "H0 (4 x 5): the actuated joints of q");
  m.def("output_kinematics", [](const Gait& gait, const Vec5& q, const Vec5& dq) {
        OutputTerms out;
        outputKinematics(gait, q, dq, out);
        return out;
      }, py::arg("gait"), py::arg("q"), py::arg("dq"), "phase, h_d and its s-derivatives, y, y', Jy (no dynamics)");
  py::class_<SurfacePoint>(m, "SurfacePoint", "q = Phi(theta) on Z = {y = 0, y' = 0}, Phi', Phi''")
      .def_readonly("q", &SurfacePoint::q)
      .def_readonly("dq_dtheta", &SurfacePoint::dq_dtheta)
      .def_readonly("ddq_dtheta2", &SurfacePoint::ddq_dtheta2);
  m.def("surface_point", &surfacePoint, py::arg("gait"), py::arg("theta"));
  m.def("start_gait_at", [](const Gait& gait, const Vec10& x_plus) {
        Gait started = gait;
        const bool ok = startGaitAt(started, x_plus);
        return py::make_tuple(ok, started);
      }, py::arg("gait"), py::arg("x_plus"),
      "post-impact correction: (ok, started) with `started` a copy of `gait` whose theta+, alpha_0, alpha_1 make "
      "y(x_plus) = 0 and y'(x_plus) = 0; ok False (and `started` equal to `gait`) when theta'+ <= 0 or "
      "theta(q+) >= theta-. `gait` itself is never modified.");

  py::class_<SwingFootState>(m, "SwingFootState",
                             "swing foot r = (l_f, h_f) from the stance foot, r', J (2 x 5), J' dq, D^-1 B, D^-1 H")
      .def_readonly("r", &SwingFootState::r)
      .def_readonly("r_dot", &SwingFootState::r_dot)
      .def_readonly("J", &SwingFootState::J)
      .def_readonly("Jdot_dq", &SwingFootState::Jdot_dq)
      .def_readonly("Dinv_B", &SwingFootState::Dinv_B)
      .def_readonly("Dinv_H", &SwingFootState::Dinv_H);
  py::class_<StanceContext>(m, "StanceContext", "what a StanceBarrier sees at one state (nominal model)")
      .def_readonly("q", &StanceContext::q)
      .def_readonly("dq", &StanceContext::dq)
      .def_readonly("swing", &StanceContext::swing);
  py::class_<StanceBarrier, PyStanceBarrier, std::shared_ptr<StanceBarrier>>(
      m, "StanceBarrier",
      "Base class of extra barrier rows of RabbitControlModel: override count(), name(i) and "
      "evaluate(ctx, h, Lfh, Lgh) writing h[i], Lfh[i], Lgh[i, :] in place (call super().__init__())")
      .def(py::init<>())
      .def("count", &StanceBarrier::count)
      .def("name", &StanceBarrier::name, py::arg("i"));

  py::class_<RabbitControlSettings>(m, "RabbitControlSettings")
      .def(py::init<>())
      .def_readwrite("contact_constraints", &RabbitControlSettings::contact_constraints)
      .def_readwrite("min_normal_fraction", &RabbitControlSettings::min_normal_fraction)
      .def_readwrite("friction", &RabbitControlSettings::friction)
      .def_readwrite("torque_limit", &RabbitControlSettings::torque_limit);
  py::class_<RabbitControlModel, control::AffineSystem>(
      m, "RabbitControlModel", "RABBIT tracking a gait as a control.AffineSystem (x = [q; dq], 4 outputs)")
      .def(py::init<const Rabbit&, const Gait&, const RabbitControlSettings&>(), py::arg("rabbit"),
           py::arg("gait"), py::arg("settings") = RabbitControlSettings(), py::keep_alive<1, 2>())
      .def("add_barrier", [](RabbitControlModel& model, std::shared_ptr<StanceBarrier> b) { model.addBarrier(b); },
           py::arg("barrier"), py::keep_alive<1, 2>(), "appends the barrier's rows (before building controllers)")
      .def("barrier_names", &RabbitControlModel::barrierNames)
      .def("apply_torque_bounds", &RabbitControlModel::applyTorqueBounds, py::arg("settings"),
           "sets settings.u_min / u_max to -/+ torque_limit")
      .def_property_readonly("gait", &RabbitControlModel::gait)
      .def_property_readonly("settings", &RabbitControlModel::settings)
      .def_property_readonly("contact_limits", &RabbitControlModel::contactLimits);
}

}  // namespace

void bindWalking(py::module_& m) {
  bindRabbit(m);
  bindGait(m);
}

}  // namespace rcbf::python

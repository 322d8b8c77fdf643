// rcbf.control: the generic QP controllers of include/rcbf/control for any control-affine system, including a
// system written in Python (a subclass of AffineSystem, through the trampoline below).
#include "bindings.hpp"
#include "rcbf/control/barrier.hpp"
#include "rcbf/control/clf.hpp"
#include "rcbf/control/controller.hpp"
#include "rcbf/control/io_linearization.hpp"
#include "rcbf/control/system.hpp"
#include "rcbf/control/uncertainty.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace py = pybind11;

namespace rcbf::python {

namespace {

using namespace rcbf::control;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// Lets Python classes derive from AffineSystem: dimensions() and evaluate(x, out) are looked up on the Python
// object. evaluate() receives the C++ AffineTerms by reference and must write into it (out.y[:] = ... or
// out.y = ...); the controller has already sized it to dimensions(). `out` is only valid during the call. A Python
// system has no scratch: the data argument of the C++ evaluate(data, x, out) (the base SystemData) is not passed.
class PyAffineSystem : public AffineSystem {
 public:
  using AffineSystem::AffineSystem;
  Dimensions dimensions() const override { PYBIND11_OVERRIDE_PURE(Dimensions, AffineSystem, dimensions, ); }
  // PYBIND11_OVERRIDE would pass `out` by copy (pybind11 copies lvalue references), so the override is called
  // with a non-owning reference: Python writes straight into the controller's storage.
  void evaluate(SystemData&, const VectorXd& x, AffineTerms& out) const override {
    py::gil_scoped_acquire gil;
    py::function override = py::get_override(static_cast<const AffineSystem*>(this), "evaluate");
    if (!override) py::pybind11_fail("AffineSystem.evaluate(x, out) is not implemented in the Python subclass");
    override(VectorXd(x), py::cast(&out, py::return_value_policy::reference));
  }
};

// A writeable numpy view of an Eigen member of AffineTerms (assigning an array of another size reallocates the
// member, which invalidates earlier views of it).
template <typename T, T AffineTerms::*member>
void viewMember(py::class_<AffineTerms>& cls, const char* name, const char* doc) {
  cls.def_property(
      name,
      py::cpp_function([](AffineTerms& t) -> T& { return t.*member; }, py::return_value_policy::reference_internal),
      [](AffineTerms& t, const T& value) { t.*member = value; }, doc);
}

}  // namespace

void bindControl(py::module_& m) {
  py::class_<Dimensions>(m, "Dimensions", "Sizes of a system: n_state, n_outputs (= n_inputs), n_barriers, "
                                          "n_constraints")
      .def(py::init([](int n_state, int n_outputs, int n_inputs, int n_barriers, int n_constraints) {
             return Dimensions{n_state, n_outputs, n_inputs < 0 ? n_outputs : n_inputs, n_barriers, n_constraints};
           }),
           py::arg("n_state") = 0, py::arg("n_outputs") = 0, py::arg("n_inputs") = -1, py::arg("n_barriers") = 0,
           py::arg("n_constraints") = 0, "n_inputs defaults to n_outputs")
      .def_readwrite("n_state", &Dimensions::n_state)
      .def_readwrite("n_outputs", &Dimensions::n_outputs)
      .def_readwrite("n_inputs", &Dimensions::n_inputs)
      .def_readwrite("n_barriers", &Dimensions::n_barriers)
      .def_readwrite("n_constraints", &Dimensions::n_constraints)
      .def("validate", [](const Dimensions& d) { validate(d); })
      .def("__repr__", [](const Dimensions& d) {
        return "Dimensions(n_state=" + std::to_string(d.n_state) + ", n_outputs=" + std::to_string(d.n_outputs) +
               ", n_inputs=" + std::to_string(d.n_inputs) + ", n_barriers=" + std::to_string(d.n_barriers) +
               ", n_constraints=" + std::to_string(d.n_constraints) + ")";
      });

  py::class_<AffineTerms> terms(m, "AffineTerms",
                                "The nominal model's terms at one state: y'' = Lf2y + LgLfy u (eq. 2), "
                                "h' = Lfh + Lgh u, Acu u <= bcu (eq. 12). Members are writeable numpy views.");
  terms.def(py::init<>())
      .def(py::init<const Dimensions&>(), py::arg("dims"))
      .def("resize", &AffineTerms::resize, py::arg("dims"), "allocates every member for dims (zeros)")
      .def("validate", &AffineTerms::validate, py::arg("dims"));
  viewMember<VectorXd, &AffineTerms::y>(terms, "y", "m, output y(x)");
  viewMember<VectorXd, &AffineTerms::dy>(terms, "dy", "m, y'(x) = Lf y");
  viewMember<VectorXd, &AffineTerms::Lf2y>(terms, "Lf2y", "m, Lf^2 y");
  viewMember<MatrixXd, &AffineTerms::LgLfy>(terms, "LgLfy", "m x m decoupling matrix");
  viewMember<VectorXd, &AffineTerms::h>(terms, "h", "n_b, safety functions h_j(x) >= 0");
  viewMember<VectorXd, &AffineTerms::Lfh>(terms, "Lfh", "n_b");
  viewMember<MatrixXd, &AffineTerms::Lgh>(terms, "Lgh", "n_b x m");
  viewMember<MatrixXd, &AffineTerms::Acu>(terms, "Acu", "k x m");
  viewMember<VectorXd, &AffineTerms::bcu>(terms, "bcu", "k");

  py::class_<SystemData>(m, "SystemData",
                         "per-thread scratch of one system (AffineSystem.create_data()); use it only with that system");
  py::class_<AffineSystem, PyAffineSystem>(m, "AffineSystem",
                                            "Base class of a control-affine system x' = f(x) + g(x) u. Override "
                                            "dimensions() -> Dimensions and evaluate(x, out: AffineTerms) -> None "
                                            "(call super().__init__() in __init__).")
      .def(py::init<>())
      .def("dimensions", &AffineSystem::dimensions)
      .def("create_data", &AffineSystem::createData, py::keep_alive<0, 1>(),
           "a new SystemData for this system (its scratch; keeps the system alive)")
      .def("evaluate", [](const AffineSystem& s, const VectorXd& x, AffineTerms& out) {
             const std::unique_ptr<SystemData> d = s.createData();
             s.evaluate(*d, x, out);
           }, py::arg("x"), py::arg("out"), "fills out at x (with a new data object)")
      .def("evaluate", [](const AffineSystem& s, SystemData& d, const VectorXd& x, AffineTerms& out) {
             if (!d.createdBy(s)) throw std::invalid_argument("AffineSystem.evaluate: data was not created by this system");
             s.evaluate(d, x, out);
           }, py::arg("data"), py::arg("x"), py::arg("out"), "fills out at x, with data from create_data()")
      .def("terms", [](const AffineSystem& s, const VectorXd& x) {
             AffineTerms t(s.dimensions());
             const std::unique_ptr<SystemData> d = s.createData();
             s.evaluate(*d, x, t);
             return t;
           }, py::arg("x"), "a new AffineTerms evaluated at x");

  // Barriers, eqs. (16-20).
  py::class_<PositionBarrier>(m, "PositionBarrier")
      .def_readonly("h", &PositionBarrier::h)
      .def_readonly("Lfh", &PositionBarrier::Lfh);
  m.def("position_barrier", &positionBarrier, py::arg("gamma_b"), py::arg("g"), py::arg("Lfg"), py::arg("Lf2g"),
        "eq. (20): h = gamma_b g + g', Lfh = gamma_b Lfg + Lf2g (Lgh = LgLfg)");
  py::enum_<BarrierKind>(m, "BarrierKind")
      .value("Reciprocal", BarrierKind::Reciprocal)
      .value("Exponential", BarrierKind::Exponential)
      .def("__str__", [](BarrierKind k) { return std::string(toString(k)); }, py::prepend());
  py::class_<BarrierSettings>(m, "BarrierSettings")
      .def(py::init([](BarrierKind kind, double gamma, double h_floor) {
             return BarrierSettings{kind, gamma, h_floor};
           }),
           py::arg("kind") = BarrierKind::Exponential, py::arg("gamma") = 1.0, py::arg("h_floor") = 1e-9)
      .def_readwrite("kind", &BarrierSettings::kind)
      .def_readwrite("gamma", &BarrierSettings::gamma)
      .def_readwrite("h_floor", &BarrierSettings::h_floor);
  py::class_<BarrierRow>(m, "BarrierRow")
      .def_readonly("B", &BarrierRow::B)
      .def_readonly("LfB", &BarrierRow::LfB)
      .def_readonly("kappa", &BarrierRow::kappa)
      .def_readonly("scale", &BarrierRow::scale)
      .def_readonly("used_exponential_fallback", &BarrierRow::used_exponential_fallback);
  m.def("barrier_row", [](const BarrierSettings& s, double h, double Lfh, const Eigen::RowVectorXd& Lgh) {
        Eigen::RowVectorXd LgB(Lgh.size());
        const BarrierRow row = barrierRow(s, h, Lfh, Lgh, LgB);
        return py::make_tuple(row, LgB);
      }, py::arg("settings"), py::arg("h"), py::arg("Lfh"), py::arg("Lgh"),
      "eqs. (16-17): (BarrierRow, LgB) of the condition LfB + LgB u <= kappa");

  // RES-CLF, eqs. (6-11).
  py::class_<CareResult>(m, "CareResult")
      .def_readonly("P", &CareResult::P)
      .def_readonly("residual", &CareResult::residual)
      .def_readonly("newton_iterations", &CareResult::newton_iterations);
  m.def("solve_care", &solveCare, py::arg("F"), py::arg("G"), py::arg("Q"), "F'P + PF - PGG'P + Q = 0");
  m.def("transverse_F", &transverseF, py::arg("m"), "[0 I; 0 0], eq. (6)");
  m.def("transverse_G", &transverseG, py::arg("m"), "[0; I], eq. (6)");
  py::class_<ResClf>(m, "ResClf")
      .def_readonly("m", &ResClf::m)
      .def_readonly("eps", &ResClf::eps)
      .def_readonly("P", &ResClf::P)
      .def_readonly("P_eps", &ResClf::P_eps)
      .def_readonly("c1", &ResClf::c1)
      .def_readonly("c2", &ResClf::c2)
      .def_readonly("c3", &ResClf::c3)
      .def_readonly("care_residual", &ResClf::care_residual);
  m.def("make_res_clf", &makeResClf, py::arg("m"), py::arg("eps"), py::arg("Q") = MatrixXd(),
        "eqs. (7-9); Q empty = identity");
  py::class_<ClfTerms>(m, "ClfTerms")
      .def_readonly("V", &ClfTerms::V)
      .def_readonly("LfV", &ClfTerms::LfV)
      .def_readonly("LgV", &ClfTerms::LgV)
      .def_readonly("psi0", &ClfTerms::psi0)
      .def_readonly("psi0_max", &ClfTerms::psi0_max);
  m.def("evaluate_clf", [](const ResClf& clf, const VectorXd& eta, double dH_max) {
        if (eta.size() != 2 * clf.m)
          throw std::invalid_argument("eta: expected length " + std::to_string(2 * clf.m) + ", got " +
                                      std::to_string(eta.size()));
        ClfTerms t;
        t.LgV.setZero(clf.m);
        evaluateClf(clf, eta, dH_max, t);
        return t;
      }, py::arg("clf"), py::arg("eta"), py::arg("dH_max") = 0.0, "eqs. (10-11, 14, 40-41)");

  py::class_<IoLinearization>(m, "IoLinearization", "u = u* + (LgLfy)^-1 mu, eqs. (3-4)")
      .def(py::init<int>(), py::arg("m"))
      .def("compute", &IoLinearization::compute, py::arg("LgLfy"), py::arg("Lf2y"), py::arg("min_rcond") = 1e-12)
      .def("input", [](const IoLinearization& io, const VectorXd& mu) {
             VectorXd u(io.u_star.size());
             io.input(mu, u);
             return u;
           }, py::arg("mu"))
      .def_readonly("u_star", &IoLinearization::u_star)
      .def_readonly("LgLfy_inv", &IoLinearization::LgLfy_inv)
      .def_readonly("rcond", &IoLinearization::rcond);

  // Uncertainty, eqs. (24, 39, 49-51).
  py::class_<UncertaintyBounds>(m, "UncertaintyBounds")
      .def(py::init<>())
      .def_static("zero", &UncertaintyBounds::zero, py::arg("dims"))
      .def("validate", &UncertaintyBounds::validate, py::arg("dims"))
      .def_readwrite("delta_H_max", &UncertaintyBounds::delta_H_max)
      .def_readwrite("delta_G_max", &UncertaintyBounds::delta_G_max)
      .def_readwrite("barrier_delta1", &UncertaintyBounds::barrier_delta1)
      .def_readwrite("barrier_delta2", &UncertaintyBounds::barrier_delta2)
      .def_readwrite("constraint_delta1", &UncertaintyBounds::constraint_delta1)
      .def_readwrite("constraint_delta2", &UncertaintyBounds::constraint_delta2)
      .def_readwrite("margin", &UncertaintyBounds::margin);
  py::class_<PointUncertainty>(m, "PointUncertainty")
      .def_readonly("delta1", &PointUncertainty::delta1)
      .def_readonly("delta2", &PointUncertainty::delta2)
      .def_readonly("barrier_delta1", &PointUncertainty::barrier_delta1)
      .def_readonly("barrier_delta2", &PointUncertainty::barrier_delta2)
      .def_readonly("constraint_delta1", &PointUncertainty::constraint_delta1)
      .def_readonly("constraint_delta2", &PointUncertainty::constraint_delta2);
  m.def("point_uncertainty", &pointUncertainty, py::arg("nominal"), py::arg("truth"), py::arg("dims"),
        py::arg("u_min") = VectorXd(), py::arg("u_max") = VectorXd());
  py::class_<EstimatorSettings>(m, "EstimatorSettings")
      .def(py::init<>())
      .def_readwrite("margin", &EstimatorSettings::margin)
      .def_readwrite("u_min", &EstimatorSettings::u_min)
      .def_readwrite("u_max", &EstimatorSettings::u_max);
  py::class_<UncertaintyEstimate>(m, "UncertaintyEstimate")
      .def_readonly("bounds", &UncertaintyEstimate::bounds)
      .def_readonly("raw", &UncertaintyEstimate::raw)
      .def_readonly("n_states", &UncertaintyEstimate::n_states)
      .def_readonly("n_models", &UncertaintyEstimate::n_models);
  m.def("estimate_uncertainty", [](const AffineSystem& nominal, const std::vector<const AffineSystem*>& truths,
                                   const std::vector<VectorXd>& states, const EstimatorSettings& s) {
        return estimateUncertainty(nominal, truths, states, s);
      }, py::arg("nominal"), py::arg("truths"), py::arg("states"), py::arg("settings") = EstimatorSettings());

  // Row bounds fitted to closed-loop (state, input) samples (uncertainty.hpp, eq. 49 per row).
  py::class_<InputSample>(m, "InputSample", "a state x and the input u applied there")
      .def(py::init([](const VectorXd& x, const VectorXd& u) { return InputSample{x, u, {}, {}}; }), py::arg("x"),
           py::arg("u"))
      .def_readwrite("x", &InputSample::x)
      .def_readwrite("u", &InputSample::u);
  m.def("fit_row_bound", [](const std::vector<double>& error, const std::vector<double>& abs_rate,
                            double max_delta2) {
        double delta1 = 0.0, delta2 = 0.0;
        fitRowBound(error, abs_rate, max_delta2, delta1, delta2);
        return py::make_tuple(delta1, delta2);
      }, py::arg("error"), py::arg("abs_rate"), py::arg("max_delta2"),
      "(Delta_1, Delta_2): error[i] <= Delta_1 + Delta_2 abs_rate[i] for all i with the least tightening "
      "Delta_1 / (1 - Delta_2), Delta_1 >= 0, Delta_2 in [0, max_delta2] (ties: the smaller Delta_2)");
  py::class_<SampleEstimatorSettings>(m, "SampleEstimatorSettings")
      .def(py::init([](double margin, double max_delta2, bool one_sided) {
             return SampleEstimatorSettings{margin, max_delta2, one_sided};
           }),
           py::arg("margin") = 1.2, py::arg("max_delta2") = 0.9, py::arg("one_sided") = true)
      .def_readwrite("margin", &SampleEstimatorSettings::margin)
      .def_readwrite("max_delta2", &SampleEstimatorSettings::max_delta2)
      .def_readwrite("one_sided", &SampleEstimatorSettings::one_sided);
  py::class_<SampleEstimator>(m, "SampleEstimator",
                              "collects (error, rate) pairs of every row over families of (nominal, truths, "
                              "samples), then fits the bounds (fit_row_bound per row)")
      .def(py::init<const Dimensions&>(), py::arg("dims"))
      .def("add", &SampleEstimator::add, py::arg("nominal"), py::arg("truths"), py::arg("samples"),
           "evaluates every true model and the nominal one at each sample (list of InputSample)")
      .def("samples", &SampleEstimator::samples, "number of samples added so far")
      .def("estimate", &SampleEstimator::estimate, py::arg("settings") = SampleEstimatorSettings());
  m.def("estimate_uncertainty_from_samples", &estimateUncertaintyFromSamples, py::arg("nominal"),
        py::arg("truths"), py::arg("samples"), py::arg("settings") = SampleEstimatorSettings(),
        "one family: SampleEstimator(dims).add(...).estimate(settings)");

  // The controller.
  py::enum_<Mode>(m, "Mode")
      .value("Nominal", Mode::Nominal)
      .value("RobustClf", Mode::RobustClf)
      .value("Robust", Mode::Robust);  // its names are rcbf.walking.ControllerKind's (control_mode)
  py::enum_<Fallback>(m, "Fallback")
      .value("None_", Fallback::None)
      .value("SlackQp", Fallback::SlackQp)
      .value("Saturation", Fallback::Saturation)
      .def("__str__", [](Fallback f) { return std::string(toString(f)); }, py::prepend());

  py::class_<ControllerSettings>(m, "ControllerSettings")
      .def(py::init<>())
      .def_readwrite("mode", &ControllerSettings::mode)
      .def_readwrite("eps", &ControllerSettings::eps)
      .def_readwrite("Q", &ControllerSettings::Q)
      .def_readwrite("p", &ControllerSettings::p)
      .def_readwrite("p1", &ControllerSettings::p1)
      .def_readwrite("p2", &ControllerSettings::p2)
      .def_readwrite("barriers", &ControllerSettings::barriers, "list of BarrierSettings (assign a whole list)")
      .def_readwrite("viol", &ControllerSettings::viol)
      .def_readwrite("u_min", &ControllerSettings::u_min)
      .def_readwrite("u_max", &ControllerSettings::u_max)
      .def_readwrite("fallback_weight", &ControllerSettings::fallback_weight)
      .def_readwrite("min_rcond", &ControllerSettings::min_rcond)
      .def_readwrite("qp", &ControllerSettings::qp)
      .def("validate", &ControllerSettings::validate, py::arg("dims"));

  py::class_<ControlResult>(m, "ControlResult")
      .def_readonly("u", &ControlResult::u)
      .def_readonly("mu", &ControlResult::mu)
      .def_readonly("u_star", &ControlResult::u_star)
      .def_readonly("d", &ControlResult::d)
      .def_readonly("mu_b", &ControlResult::mu_b)
      .def_readonly("mu_c", &ControlResult::mu_c)
      .def_readonly("fallback_slack", &ControlResult::fallback_slack)
      .def_readonly("status", &ControlResult::status)
      .def_readonly("qp_iterations", &ControlResult::qp_iterations)
      .def_readonly("fallback", &ControlResult::fallback)
      .def_readonly("V", &ControlResult::V)
      .def_readonly("clf_margin", &ControlResult::clf_margin)
      .def_readonly("barrier_h", &ControlResult::barrier_h)
      .def_readonly("barrier_B", &ControlResult::barrier_B)
      .def_readonly("barrier_margin", &ControlResult::barrier_margin)
      .def_readonly("barrier_exponential_fallback", &ControlResult::barrier_exponential_fallback)
      .def_readonly("constraint_value", &ControlResult::constraint_value)
      .def_readonly("constraint_margin", &ControlResult::constraint_margin)
      .def_readonly("input_margin", &ControlResult::input_margin);

  py::class_<Controller>(m, "Controller", "CLF-QP / CBF-CLF-QP / robust controllers (modes: see Mode)")
      .def(py::init<const Dimensions&, const ControllerSettings&, const UncertaintyBounds&>(), py::arg("dims"),
           py::arg("settings"), py::arg("bounds") = UncertaintyBounds())
      .def("compute", [](Controller& c, const AffineTerms& t) { return c.compute(t); }, py::arg("terms"),
           "one control step from the nominal terms; returns a copy of the ControlResult")
      .def("compute", [](Controller& c, const AffineSystem& s, const VectorXd& x) {
             const std::unique_ptr<SystemData> d = s.createData();
             return c.compute(s, *d, x);
           }, py::arg("system"), py::arg("x"), "evaluates system at x (with a new data object), then compute(terms)")
      .def("compute", [](Controller& c, const AffineSystem& s, SystemData& d, const VectorXd& x) { return c.compute(s, d, x); },
           py::arg("system"), py::arg("data"), py::arg("x"),
           "evaluates system at x with data from system.create_data(), then compute(terms)")
      .def("set_bounds", &Controller::setBounds, py::arg("bounds"))
      .def_property_readonly("bounds", &Controller::bounds)
      .def_property_readonly("settings", &Controller::settings)
      .def_property_readonly("dimensions", &Controller::dimensions)
      .def_property_readonly("clf", &Controller::clf)
      .def("result", [](const Controller& c) { return c.result(); }, "a copy of the last ControlResult")
      .def("last_problem", [](const Controller& c) { return c.lastProblem(); }, "a copy of the last main QP");
}

}  // namespace rcbf::python

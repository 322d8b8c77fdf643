// rcbf.qp: the dense QP of include/rcbf/qp (problem.hpp, solver.hpp, validate.hpp, random.hpp).
#include "bindings.hpp"
#include "rcbf/qp/problem.hpp"
#include "rcbf/qp/random.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/qp/validate.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <optional>

namespace py = pybind11;

namespace rcbf::python {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using OptMat = std::optional<MatrixXd>;
using OptVec = std::optional<VectorXd>;

// Problem(H, g, A=None, b=None, C=None, l=None, u=None, lb=None, ub=None): omitted A, C are 0 x n.
qp::Problem makeProblem(const MatrixXd& H, const VectorXd& g, const OptMat& A, const OptVec& b, const OptMat& C,
                        const OptVec& l, const OptVec& u, const OptVec& lb, const OptVec& ub) {
  qp::Problem p;
  const auto n = g.size();
  p.H = H;
  p.g = g;
  p.A = A.value_or(MatrixXd(0, n));
  p.b = b.value_or(VectorXd(0));
  p.C = C.value_or(MatrixXd(0, n));
  p.l = l.value_or(VectorXd(0));
  p.u = u.value_or(VectorXd(0));
  p.lb = lb.value_or(VectorXd(0));
  p.ub = ub.value_or(VectorXd(0));
  return p;
}

}  // namespace

void bindQp(py::module_& m) {
  m.attr("INF") = qp::kInf;

  py::enum_<qp::Status>(m, "Status", "Outcome of a solve")
      .value("Solved", qp::Status::Solved)
      .value("PrimalInfeasible", qp::Status::PrimalInfeasible)
      .value("NonConvex", qp::Status::NonConvex)
      .value("InvalidInput", qp::Status::InvalidInput)
      .value("MaxIterations", qp::Status::MaxIterations)
      .value("Inaccurate", qp::Status::Inaccurate)
      .def("__str__", [](qp::Status s) { return std::string(qp::toString(s)); }, py::prepend());

  py::class_<qp::Problem>(m, "Problem",
                          "minimise 1/2 x'Hx + g'x  s.t.  A x = b,  l <= C x <= u,  lb <= x <= ub "
                          "(use rcbf.qp.INF for one-sided rows; lb, ub may be empty)")
      .def(py::init(&makeProblem), py::arg("H"), py::arg("g"), py::arg("A") = py::none(),
           py::arg("b") = py::none(), py::arg("C") = py::none(), py::arg("l") = py::none(),
           py::arg("u") = py::none(), py::arg("lb") = py::none(), py::arg("ub") = py::none())
      .def_readwrite("H", &qp::Problem::H)
      .def_readwrite("g", &qp::Problem::g)
      .def_readwrite("A", &qp::Problem::A)
      .def_readwrite("b", &qp::Problem::b)
      .def_readwrite("C", &qp::Problem::C)
      .def_readwrite("l", &qp::Problem::l)
      .def_readwrite("u", &qp::Problem::u)
      .def_readwrite("lb", &qp::Problem::lb)
      .def_readwrite("ub", &qp::Problem::ub)
      .def_property_readonly("n", &qp::Problem::n, "number of variables")
      .def_property_readonly("p", &qp::Problem::p, "number of equalities")
      .def_property_readonly("m", &qp::Problem::m, "number of general rows");

  py::class_<qp::Settings>(m, "Settings")
      .def(py::init<>())
      .def_readwrite("kernel", &qp::Settings::kernel)
      .def_readwrite("max_iterations", &qp::Settings::max_iterations)
      .def_readwrite("feasibility_tol", &qp::Settings::feasibility_tol)
      .def_readwrite("zero_tol", &qp::Settings::zero_tol)
      .def_readwrite("dependency_tol", &qp::Settings::dependency_tol)
      .def_readwrite("warm_start", &qp::Settings::warm_start);

  py::class_<qp::Result>(m, "Result",
                         "x, multipliers y (equalities), z (rows, > 0 at the upper side), w (bounds) with "
                         "H x + g + A'y + C'z + w = 0")
      .def_readonly("x", &qp::Result::x)
      .def_readonly("y", &qp::Result::y)
      .def_readonly("z", &qp::Result::z)
      .def_readonly("w", &qp::Result::w)
      .def_readonly("status", &qp::Result::status)
      .def_readonly("iterations", &qp::Result::iterations)
      .def_readonly("active_set", &qp::Result::active_set)
      .def_readonly("primal_residual", &qp::Result::primal_residual)
      .def_readonly("dual_residual", &qp::Result::dual_residual)
      .def_readonly("objective", &qp::Result::objective)
      .def_readonly("certificate", &qp::Result::certificate)
      .def_property_readonly("message", [](const qp::Result& r) { return std::string(r.message); })
      .def("__repr__", [](const qp::Result& r) {
        return "<rcbf.qp.Result status=" + std::string(qp::toString(r.status)) +
               " iterations=" + std::to_string(r.iterations) + ">";
      });

  py::enum_<qp::Kernel>(m, "Kernel", "Instruction set of the solver: AUTO picks AVX2_FMA where the CPU has it")
      .value("AUTO", qp::Kernel::Auto)
      .value("GENERIC", qp::Kernel::Generic)
      .value("AVX2_FMA", qp::Kernel::Avx2Fma);
  m.def("kernel_available", &qp::kernelAvailable, py::arg("kernel"), "whether this build and CPU can run the kernel");
  m.def("auto_kernel", &qp::autoKernel, "what Kernel.AUTO resolves to in this process");
  m.def("set_default_kernel", &qp::setDefaultKernel, py::arg("kernel"),
        "sets what Kernel.AUTO resolves to (AUTO: the best this CPU has; RCBF_QP_KERNEL sets it at import)");

  py::class_<qp::Solver>(m, "Solver", "Reusable dual active-set solver (Goldfarb-Idnani) with warm start")
      .def(py::init<qp::Kernel>(), py::arg("kernel") = qp::Kernel::Auto,
           "raises ValueError for a kernel this CPU or build cannot run")
      .def_property_readonly("kernel", &qp::Solver::kernel, "the instruction set it runs on (GENERIC or AVX2_FMA)")
      .def("setup", &qp::Solver::setup, py::arg("n"), py::arg("p"), py::arg("m"), py::arg("bounds"),
           "allocates for at most n variables, p equalities, m rows (and bounds); forgets the warm start")
      .def("solve", [](qp::Solver& s, const qp::Problem& p, const qp::Settings& st) { return s.solve(p, st); },
           py::arg("problem"), py::arg("settings") = qp::Settings(), "solves and returns a copy of the result")
      .def("result", [](const qp::Solver& s) { return s.result(); }, "a copy of the last result");

  m.def("solve", [](const qp::Problem& p, const qp::Settings& s) { return qp::solve(p, s); }, py::arg("problem"),
        py::arg("settings") = qp::Settings(), "one-shot solve (setup + solve)");
  m.def("validate", [](const qp::Problem& p) -> std::optional<std::string> {
        const char* msg = qp::validate(p);
        if (msg == nullptr) return std::nullopt;
        return std::string(msg);
      }, py::arg("problem"), "None when the problem is well formed, else the message naming the bad field");

  py::class_<qp::Lcg>(m, "Lcg", "64-bit linear congruential generator (the same stream on every platform)")
      .def(py::init<std::uint64_t>(), py::arg("seed"))
      .def("next", &qp::Lcg::next)
      .def("uniform", py::overload_cast<>(&qp::Lcg::uniform))
      .def("uniform", py::overload_cast<double, double>(&qp::Lcg::uniform), py::arg("a"), py::arg("b"))
      .def("normal", &qp::Lcg::normal)
      .def("integer", &qp::Lcg::integer, py::arg("a"), py::arg("b"));
  m.def("random_bench_problem", &qp::randomBenchProblem, py::arg("rng"), py::arg("n"), py::arg("m"),
        "random feasible control-like QP with n variables and m two-sided rows (advances rng)");
}

}  // namespace rcbf::python

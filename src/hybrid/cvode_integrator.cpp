// The CVODE (SUNDIALS 6.4) integrator: CVodeReInit at every hold interval, CVodeRootInit root finding, and an
// Illinois refinement on CVODE's dense output when its own root tolerance is wider than event_tol.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <stdexcept>
#include <vector>

#include "flow_integrator.hpp"

namespace rcbf::hybrid::detail {
namespace {

int cvodeDirection(GuardDirection d) {
  switch (d) {
    case GuardDirection::Decreasing:
      return -1;
    case GuardDirection::Increasing:
      return 1;
    case GuardDirection::Both:
      return 0;
  }
  return 0;
}

class CvodeIntegrator final : public FlowIntegrator {
 public:
  CvodeIntegrator(HybridSystem& s, const SimulationSettings& st);
  ~CvodeIntegrator() override;
  Outcome advance(double t, Eigen::VectorXd& x, double t_stop, const Eigen::VectorXd& u, Crossing& crossing,
                  std::string& message, double& t_fail) override;

 private:
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data);
  static int root(sunrealtype t, N_Vector y, sunrealtype* gout, void* data);
  static void error(int code, const char* module, const char* function, char* msg, void* data);
  void check(int flag, const char* what) const {
    if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed with flag " + std::to_string(flag));
  }
  void guardsAt(double t, Eigen::VectorXd& out);
  double refineRoot(int i, double troot, double& bracket);

  HybridSystem& sys_;
  SimulationSettings st_;
  int n_, ng_;
  const Eigen::VectorXd* u_ = nullptr;
  SUNContext ctx_ = nullptr;
  void* mem_ = nullptr;
  N_Vector y_ = nullptr, tmp_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  SUNMatrix jac_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  Eigen::VectorXd g_, g_lo_;
  std::vector<int> roots_;
  std::exception_ptr callback_error_;
  std::string cvode_message_;
};

CvodeIntegrator::CvodeIntegrator(HybridSystem& s, const SimulationSettings& st)
    : sys_(s),
      st_(st),
      n_(s.stateSize()),
      ng_(s.guardCount()),
      g_(Eigen::VectorXd::Zero(ng_)),
      g_lo_(Eigen::VectorXd::Zero(ng_)),
      roots_(std::max(ng_, 1), 0) {
  check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
  y_ = N_VNew_Serial(n_, ctx_);
  tmp_ = N_VNew_Serial(n_, ctx_);
  mem_ = CVodeCreate(st_.method == Method::Bdf ? CV_BDF : CV_ADAMS, ctx_);
  if (!y_ || !tmp_ || !mem_) throw std::runtime_error("CVODE: allocation failed");
  N_VConst(0.0, y_);
  check(CVodeSetErrHandlerFn(mem_, error, this), "CVodeSetErrHandlerFn");
  check(CVodeInit(mem_, rhs, 0.0, y_), "CVodeInit");
  check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
  check(CVodeSStolerances(mem_, st_.rtol, st_.atol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(mem_, st_.max_steps_per_sample), "CVodeSetMaxNumSteps");
  if (st_.max_step > 0.0) check(CVodeSetMaxStep(mem_, st_.max_step), "CVodeSetMaxStep");
  if (st_.iteration == Iteration::FixedPoint) {
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
  } else {
    jac_ = SUNDenseMatrix(n_, n_, ctx_);
    ls_ = SUNLinSol_Dense(y_, jac_, ctx_);
    check(CVodeSetLinearSolver(mem_, ls_, jac_), "CVodeSetLinearSolver");
  }
  if (ng_ > 0) {
    check(CVodeRootInit(mem_, ng_, root), "CVodeRootInit");
    std::vector<int> dirs(ng_);
    for (int i = 0; i < ng_; ++i) dirs[i] = cvodeDirection(sys_.guardDirection(i));
    check(CVodeSetRootDirection(mem_, dirs.data()), "CVodeSetRootDirection");
    check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
  }
}

CvodeIntegrator::~CvodeIntegrator() {
  if (mem_) CVodeFree(&mem_);
  if (nls_) SUNNonlinSolFree(nls_);
  if (ls_) SUNLinSolFree(ls_);
  if (jac_) SUNMatDestroy(jac_);
  if (tmp_) N_VDestroy(tmp_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

int CvodeIntegrator::rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* s = static_cast<CvodeIntegrator*>(data);
  try {
    Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), s->n_);
    Eigen::Map<Eigen::VectorXd> xd(N_VGetArrayPointer(ydot), s->n_);
    s->sys_.flow(t, x, *s->u_, xd);
    ++s->rhs_evaluations;
    return 0;
  } catch (...) {
    s->callback_error_ = std::current_exception();
    return -1;
  }
}

int CvodeIntegrator::root(sunrealtype t, N_Vector y, sunrealtype* gout, void* data) {
  auto* s = static_cast<CvodeIntegrator*>(data);
  try {
    Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), s->n_);
    Eigen::Map<Eigen::VectorXd> g(gout, s->ng_);
    s->sys_.guards(t, x, g);
    ++s->guard_evaluations;
    return 0;
  } catch (...) {
    s->callback_error_ = std::current_exception();
    return -1;
  }
}

void CvodeIntegrator::error(int, const char* module, const char* function, char* msg, void* data) {
  static_cast<CvodeIntegrator*>(data)->cvode_message_ = std::string(module) + "::" + function + ": " + msg;
}

void CvodeIntegrator::guardsAt(double t, Eigen::VectorXd& out) {
  check(CVodeGetDky(mem_, t, 0, tmp_), "CVodeGetDky");
  Eigen::Map<const Eigen::VectorXd> xs(N_VGetArrayPointer(tmp_), n_);
  sys_.guards(t, xs, out);
  ++guard_evaluations;
}

// Returns the crossing time on the crossed side, the state there in tmp_, and the bracket width.
double CvodeIntegrator::refineRoot(int i, double troot, double& bracket) {
  double tn = 0.0, hu = 0.0;
  check(CVodeGetCurrentTime(mem_, &tn), "CVodeGetCurrentTime");
  check(CVodeGetLastStep(mem_, &hu), "CVodeGetLastStep");
  // CVODE's own root tolerance (cvRcheck3): the crossing lies in [troot - ttol, troot].
  const double ttol = (std::abs(tn) + std::abs(hu)) * std::numeric_limits<double>::epsilon() * 100.0;
  if (ttol <= st_.event_tol) {
    bracket = ttol;
    check(CVodeGetDky(mem_, troot, 0, tmp_), "CVodeGetDky");
    return troot;
  }
  // Illinois (modified regula falsi) on the dense output; the crossed side is b.
  const double t_start = tn - hu;
  double a = std::max(troot - 2.0 * ttol, t_start), b = troot;
  guardsAt(b, g_);
  double gb = g_[i];
  guardsAt(a, g_lo_);
  double ga = g_lo_[i];
  if (ga * gb > 0.0 || ga == 0.0) {  // no sign change seen: widen to the whole last step
    a = t_start;
    guardsAt(a, g_lo_);
    ga = g_lo_[i];
  }
  int side = 0;
  while (b - a > st_.event_tol && gb != 0.0 && ga * gb < 0.0) {
    double c = b - gb * (b - a) / (gb - ga);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if (!(c > a && c < b)) break;  // the bracket is down to adjacent doubles
    guardsAt(c, g_);
    const double gc = g_[i];
    if (gc * gb < 0.0) {
      a = c;
      ga = gc;
      if (side == -1) gb *= 0.5;
      side = -1;
    } else {
      b = c;
      gb = gc;
      if (side == 1) ga *= 0.5;
      side = 1;
    }
  }
  bracket = gb == 0.0 ? 0.0 : b - a;  // g = 0 exactly: the crossing is b itself
  check(CVodeGetDky(mem_, b, 0, tmp_), "CVodeGetDky");
  return b;
}

Outcome CvodeIntegrator::advance(double t, Eigen::VectorXd& x, double t_stop, const Eigen::VectorXd& u,
                                 Crossing& crossing, std::string& message, double& t_fail) {
  u_ = &u;
  callback_error_ = nullptr;
  std::copy(x.data(), x.data() + n_, N_VGetArrayPointer(y_));
  check(CVodeReInit(mem_, t, y_), "CVodeReInit");
  check(CVodeSetStopTime(mem_, t_stop), "CVodeSetStopTime");
  auto countSteps = [&] {
    long nst = 0;
    CVodeGetNumSteps(mem_, &nst);
    steps += nst;
  };
  while (true) {
    double tret = t;
    const int flag = CVode(mem_, t_stop, y_, &tret, CV_NORMAL);
    if (flag < 0) {
      countSteps();
      if (callback_error_) std::rethrow_exception(callback_error_);
      x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y_), n_);
      message = "CVODE flag " + std::to_string(flag) + ": " + cvode_message_;
      t_fail = tret;
      return Outcome::Failure;
    }
    if (flag == CV_ROOT_RETURN) {
      check(CVodeGetRootInfo(mem_, roots_.data()), "CVodeGetRootInfo");
      Eigen::Map<const Eigen::VectorXd> yr(N_VGetArrayPointer(y_), n_);
      int fired = -1;
      for (int i = 0; i < ng_ && fired < 0; ++i)
        if (roots_[i] != 0 && sys_.guardEnabled(i, tret, yr)) fired = i;
      if (fired < 0) continue;  // a crossing that is not an event: keep integrating
      crossing.guard = fired;
      crossing.t = refineRoot(fired, tret, crossing.bracket);
      crossing.x_minus = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(tmp_), n_);
      countSteps();
      return Outcome::Event;
    }
    if (tret >= t_stop) {
      countSteps();
      x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y_), n_);
      return Outcome::Reached;
    }
  }
}

}  // namespace

std::unique_ptr<FlowIntegrator> makeCvodeIntegrator(HybridSystem& system, const SimulationSettings& settings) {
  return std::make_unique<CvodeIntegrator>(system, settings);
}

}  // namespace rcbf::hybrid::detail

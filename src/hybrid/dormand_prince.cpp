// Explicit Dormand-Prince 5(4) (Dormand & Prince 1980; Hairer, Norsett, Wanner, Solving ODEs I, table 5.2) with
// local extrapolation and step-size control. A one-step method: restarting at every hold interval costs nothing
// (unlike a multistep method, which restarts at order 1). Guard crossings are bracketed by the signs at step ends
// and located by Illinois iteration, each trial point being a fresh RK step of the trial length from the step's
// start, so the crossing is as accurate as the integration itself.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "flow_integrator.hpp"

namespace rcbf::hybrid::detail {
namespace {

// Butcher tableau.
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176, a65 = -5103.0 / 18656;
// 5th-order weights (= row 7, FSAL).
constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
// b - b* (difference to the embedded 4th-order weights), for the error estimate.
constexpr double e1 = 35.0 / 384 - 5179.0 / 57600, e3 = 500.0 / 1113 - 7571.0 / 16695, e4 = 125.0 / 192 - 393.0 / 640,
                 e5 = -2187.0 / 6784 + 92097.0 / 339200, e6 = 11.0 / 84 - 187.0 / 2100, e7 = -1.0 / 40;

class DormandPrince final : public FlowIntegrator {
 public:
  DormandPrince(HybridSystem& s, const SimulationSettings& st)
      : sys_(s), st_(st), n_(s.stateSize()), ng_(s.guardCount()) {
    for (auto* v : {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &y_, &ytmp_, &yc_}) v->setZero(n_);
    for (auto* v : {&g0_, &g1_, &gc_}) v->setZero(ng_);
  }
  void restart() override { h_ = 0.0; }
  Outcome advance(double t, Eigen::VectorXd& x, double t_stop, const Eigen::VectorXd& u, Crossing& crossing,
                  std::string& message, double& t_fail) override;

 private:
  void f(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    sys_.flow(t, x, *u_, out);
    ++rhs_evaluations;
  }
  void guards(double t, const Eigen::VectorXd& x, Eigen::VectorXd& out) {
    sys_.guards(t, x, out);
    ++guard_evaluations;
  }
  // One step of length h from (t, x) with k1 = f(t, x): the 5th-order solution into `out` (stages k2..k6).
  void stage(double t, const Eigen::VectorXd& x, double h, Eigen::VectorXd& out);
  bool crossed(int i, double before, double after) const;
  // Locates the crossing of guard i in (0, h] of the step from (t, x); fills crossing (time, state, bracket).
  void locate(int i, double t, const Eigen::VectorXd& x, double h, Crossing& crossing);

  HybridSystem& sys_;
  SimulationSettings st_;
  int n_, ng_;
  const Eigen::VectorXd* u_ = nullptr;
  double h_ = 0.0;  // proposed next step (0: none yet)
  Eigen::VectorXd k1_, k2_, k3_, k4_, k5_, k6_, k7_, y_, ytmp_, yc_, g0_, g1_, gc_;
  std::vector<int> candidates_;  // guards that crossed in the current step
};

void DormandPrince::stage(double t, const Eigen::VectorXd& x, double h, Eigen::VectorXd& out) {
  ytmp_.noalias() = x + h * a21 * k1_;
  f(t + c2 * h, ytmp_, k2_);
  ytmp_.noalias() = x + h * (a31 * k1_ + a32 * k2_);
  f(t + c3 * h, ytmp_, k3_);
  ytmp_.noalias() = x + h * (a41 * k1_ + a42 * k2_ + a43 * k3_);
  f(t + c4 * h, ytmp_, k4_);
  ytmp_.noalias() = x + h * (a51 * k1_ + a52 * k2_ + a53 * k3_ + a54 * k4_);
  f(t + c5 * h, ytmp_, k5_);
  ytmp_.noalias() = x + h * (a61 * k1_ + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
  f(t + h, ytmp_, k6_);
  out.noalias() = x + h * (b1 * k1_ + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
}

bool DormandPrince::crossed(int i, double before, double after) const {
  switch (sys_.guardDirection(i)) {
    case GuardDirection::Decreasing:
      return before > 0.0 && after <= 0.0;
    case GuardDirection::Increasing:
      return before < 0.0 && after >= 0.0;
    case GuardDirection::Both:
      return (before > 0.0 && after <= 0.0) || (before < 0.0 && after >= 0.0);
  }
  return false;
}

void DormandPrince::locate(int i, double t, const Eigen::VectorXd& x, double h, Crossing& crossing) {
  // Illinois on theta in [a, b], g(a) on the old side, g(b) crossed; y(theta) = one RK step of length theta.
  // k1_ (= f(t, x)) is untouched by stage().
  double a = 0.0, b = h, ga = g0_[i], gb = g1_[i];
  int side = 0;
  yc_ = y_;
  while (b - a > st_.event_tol && gb != 0.0) {
    double c = b - gb * (b - a) / (gb - ga);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if (!(c > a && c < b)) break;  // the bracket is down to adjacent doubles
    stage(t, x, c, ytmp_);
    const Eigen::VectorXd& yc = ytmp_;
    guards(t + c, yc, gc_);
    const double gcv = gc_[i];
    if (crossed(i, ga, gcv)) {  // crossing in (a, c]
      b = c;
      gb = gcv;
      yc_ = yc;
      if (side == 1) ga *= 0.5;
      side = 1;
    } else {  // crossing in (c, b]
      a = c;
      ga = gcv;
      if (side == -1) gb *= 0.5;
      side = -1;
    }
  }
  crossing.guard = i;
  crossing.t = t + b;
  crossing.x_minus = yc_;
  crossing.bracket = gb == 0.0 ? 0.0 : b - a;  // g = 0 exactly: the crossing is b itself
}

Outcome DormandPrince::advance(double t, Eigen::VectorXd& x, double t_stop, const Eigen::VectorXd& u,
                               Crossing& crossing, std::string& message, double& t_fail) {
  u_ = &u;
  f(t, x, k1_);
  if (ng_ > 0) guards(t, x, g0_);
  if (h_ <= 0.0) h_ = std::min(t_stop - t, st_.control_period);
  if (st_.max_step > 0.0) h_ = std::min(h_, st_.max_step);
  long taken = 0;
  while (t < t_stop) {
    double h = h_;
    bool last = false;
    if (t + h >= t_stop || t_stop - (t + h) < 1e-3 * h) {  // do not leave a sliver at the end
      h = t_stop - t;
      last = true;
    }
    stage(t, x, h, y_);
    f(t + h, y_, k7_);
    // RMS error norm of (5th - 4th order), weighted by atol + rtol |y|.
    double err = 0.0;
    for (int j = 0; j < n_; ++j) {
      const double d = h * (e1 * k1_[j] + e3 * k3_[j] + e4 * k4_[j] + e5 * k5_[j] + e6 * k6_[j] + e7 * k7_[j]);
      const double sc = st_.atol + st_.rtol * std::max(std::abs(x[j]), std::abs(y_[j]));
      err += (d / sc) * (d / sc);
    }
    err = std::sqrt(err / n_);
    if (!std::isfinite(err)) err = 1e10;
    const double factor = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
    if (++taken > st_.max_steps_per_sample) {
      message = "Dormand-Prince: more than " + std::to_string(st_.max_steps_per_sample) +
                " steps in one sample (error norm " + std::to_string(err) + ")";
      t_fail = t;
      return Outcome::Failure;
    }
    if (err > 1.0) {  // reject and retry shorter
      h_ = h * std::min(factor, 0.9);
      if (h_ < 16.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t))) {
        message = "Dormand-Prince: step size " + std::to_string(h_) + " s underflows (error norm " +
                  std::to_string(err) + ")";
        t_fail = t;
        return Outcome::Failure;
      }
      continue;
    }
    ++steps;
    if (ng_ > 0) {
      guards(t + h, y_, g1_);
      candidates_.clear();
      for (int i = 0; i < ng_; ++i)
        if (crossed(i, g0_[i], g1_[i])) candidates_.push_back(i);
      if (!candidates_.empty()) {
        // Locate each crossing, take the earliest enabled one; disabled crossings are passed over.
        Crossing best;
        best.t = std::numeric_limits<double>::infinity();
        Crossing c;
        for (int i : candidates_) {
          locate(i, t, x, h, c);
          if (c.t < best.t && sys_.guardEnabled(i, c.t, c.x_minus)) best = c;
        }
        if (best.guard >= 0) {
          crossing = best;
          return Outcome::Event;
        }
      }
      g0_.swap(g1_);
    }
    t = last ? t_stop : t + h;
    x.swap(y_);
    k1_.swap(k7_);  // FSAL: f at the new point with the same input
    // Keep the unclipped proposal when the step was only shortened to land on t_stop.
    h_ = last ? std::max(h_, h * factor) : h * factor;
    if (st_.max_step > 0.0) h_ = std::min(h_, st_.max_step);
  }
  return Outcome::Reached;
}

}  // namespace

std::unique_ptr<FlowIntegrator> makeDormandPrince(HybridSystem& system, const SimulationSettings& settings) {
  return std::make_unique<DormandPrince>(system, settings);
}

}  // namespace rcbf::hybrid::detail

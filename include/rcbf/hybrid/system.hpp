#pragma once
// A hybrid system with one continuous mode: flow x' = f(t, x, u), guards g(t, x) whose zero crossings are events,
// and a reset map x+ = Delta(x-) per guard (Crocoddyl spirit: flow, guard and reset share one interface).
// An instance may own scratch space (a dynamics workspace): use one instance per thread.
#include <Eigen/Dense>
#include <string>
#include <utility>
#include <vector>

namespace rcbf::hybrid {

using VecRef = Eigen::Ref<Eigen::VectorXd>;
using ConstVecRef = Eigen::Ref<const Eigen::VectorXd>;

// Which zero crossings of a guard are events.
enum class GuardDirection {
  Decreasing,  // g goes from positive to negative (e.g. a foot height coming down)
  Increasing,  // g goes from negative to positive
  Both,
};

// The outcome of a reset map. `valid = false` (with `reason`) stops the simulation: an invalid impact is a
// failure to report, not to hide. `diagnostics` carries named scalars for logs (impulse, step length, ...).
struct ResetResult {
  Eigen::VectorXd x_plus;
  bool valid = true;
  std::string reason;
  std::vector<std::pair<std::string, double>> diagnostics;

  // The value of the diagnostic `name`; throws std::invalid_argument if there is none.
  double diagnostic(const std::string& name) const;
};

class HybridSystem {
 public:
  virtual ~HybridSystem() = default;

  // Dimension of the state x.
  virtual int stateSize() const = 0;
  // Dimension of the input u (0 for a passive system).
  virtual int inputSize() const = 0;

  // xdot = f(t, x, u), with u held constant by the simulator over each control sample.
  // Hot path: called many times per sample, must not allocate.
  virtual void flow(double t, const ConstVecRef& x, const ConstVecRef& u, VecRef xdot) = 0;

  // Number of guard functions (0: no events).
  virtual int guardCount() const { return 0; }
  // The crossing direction of guard i that counts as an event.
  virtual GuardDirection guardDirection(int i) const { return GuardDirection::Decreasing; }
  // g(t, x), size guardCount(). Must be continuous in x; no allocation.
  virtual void guards(double t, const ConstVecRef& x, VecRef g) {}
  // Whether a located crossing of guard i at (t, x) is an event. A crossing that is not (e.g. a swing foot
  // scuffing the ground behind the stance foot) is passed over and the flow continues. Default: always.
  virtual bool guardEnabled(int i, double t, const ConstVecRef& x) { return true; }
  // The reset map of guard i applied to x_minus at time t.
  virtual ResetResult reset(int i, double t, const ConstVecRef& x_minus);
};

}  // namespace rcbf::hybrid

#pragma once
// Internal: the integrator behind Simulator. advance() integrates the flow with a held input over one hold
// interval and stops at the first enabled guard crossing. Two implementations: CVODE (cvode_integrator.cpp)
// and an explicit Dormand-Prince 5(4) one-step method (dormand_prince.cpp).
#include <memory>
#include <string>

#include "rcbf/hybrid/simulator.hpp"

namespace rcbf::hybrid::detail {

struct Crossing {
  int guard = -1;
  double t = 0.0;
  Eigen::VectorXd x_minus;  // state at t (on the crossed side)
  double bracket = 0.0;     // s, width of the final bracket around t
};

enum class Outcome { Reached, Event, Failure };

class FlowIntegrator {
 public:
  virtual ~FlowIntegrator() = default;
  // From (t, x) to t_stop with u held. Reached: x = x(t_stop). Event: `crossing` filled, x unspecified.
  // Failure: `message` says why, x = the last good state, `t_fail` its time.
  virtual Outcome advance(double t, Eigen::VectorXd& x, double t_stop, const Eigen::VectorXd& u, Crossing& crossing,
                          std::string& message, double& t_fail) = 0;
  // Forget step-size history (start of a run).
  virtual void restart() {}

  long rhs_evaluations = 0, guard_evaluations = 0, steps = 0;
};

std::unique_ptr<FlowIntegrator> makeCvodeIntegrator(HybridSystem& system, const SimulationSettings& settings);
std::unique_ptr<FlowIntegrator> makeDormandPrince(HybridSystem& system, const SimulationSettings& settings);

}  // namespace rcbf::hybrid::detail

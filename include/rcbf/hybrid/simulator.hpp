#pragma once
// Hybrid simulator: the flow is integrated with the input held constant over each control sample (zero-order
// hold), guard crossings are located, the reset map is applied, and the integration restarts at every sample
// and after every reset. Integrators: an explicit Dormand-Prince 5(4) (default) or SUNDIALS 6.4 CVODE (Adams or
// BDF, CVodeReInit at every sample, CVodeRootInit root finding). docs/simulator.md has the measurements.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "rcbf/hybrid/controller.hpp"
#include "rcbf/hybrid/observer.hpp"
#include "rcbf/hybrid/system.hpp"

namespace rcbf::hybrid {

enum class Method {
  DormandPrince,  // explicit RK 5(4), one-step: no restart penalty at 1 kHz (default)
  Adams,          // CVODE Adams-Moulton (non-stiff)
  Bdf,            // CVODE BDF (stiff)
};

// CVODE's nonlinear solver (ignored by DormandPrince).
enum class Iteration {
  FixedPoint,  // functional iteration (default)
  Newton,      // Newton with a dense direct linear solver and a difference-quotient Jacobian
};

struct SimulationSettings {
  double t_final = 1.0;                // s, absolute end time of the run
  double control_period = 1e-3;        // s, zero-order-hold period T (1 kHz)
  double rtol = 1e-10;                 // relative tolerance of the local error
  double atol = 1e-10;                 // absolute tolerance of the local error (all components)
  int max_events = 1000;               // stop after this many events
  double event_tol = 1e-12;            // s, width of the bracket a guard crossing is located in
  double max_step = 0.0;               // s, largest integrator step; 0 = no limit
  long max_steps_per_sample = 100000;  // integrator steps allowed per control sample
  Method method = Method::DormandPrince;
  Iteration iteration = Iteration::FixedPoint;
  // After a reset: true = the controller is sampled at the event time and the sample clock restarts there;
  // false = the input of the interrupted sample is held until the next sample of the unchanged clock.
  bool sample_at_reset = true;

  // Throws std::invalid_argument naming the field if a value is out of range.
  void validate() const;
};

enum class StopReason {
  FinalTime,          // reached t_final
  MaxEvents,          // max_events events applied
  InvalidReset,       // a reset map returned valid = false (the state is x_minus of that event)
  Terminal,           // the caller's terminal check fired (e.g. a fall)
  IntegratorFailure,  // the integrator failed (message says how; x_end is the last good state)
};

const char* toString(StopReason r);

struct SimulationResult {
  StopReason reason = StopReason::FinalTime;
  std::string message;             // why it stopped, in words (reset reason, terminal reason, CVODE flag)
  double t_end = 0.0;              // s
  Eigen::VectorXd x_end;           // state at t_end
  int events = 0;                  // resets applied (an invalid one is not counted)
  long samples = 0;                // controller calls
  long rhs_evaluations = 0;        // flow() calls
  long guard_evaluations = 0;      // guards() calls
  long steps = 0;                  // accepted integrator steps
  double max_event_bracket = 0.0;  // s, the widest bracket around a located crossing (<= event_tol)
};

// Checked at every control sample (t, x, u held from t): a reason string stops the run (StopReason::Terminal).
using TerminalCheck =
    std::function<std::optional<std::string>(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& u)>;

// One call of Simulator::step: the flow under a held input from the simulator's (t, x) up to t_stop or to the
// first enabled guard crossing, whichever comes first.
struct StepResult {
  enum class Kind {
    Reached,       // t_stop reached: state() = x(t_stop)
    Event,         // a guard crossing was located and its reset applied (reset.valid): state() = x_plus
    InvalidReset,  // a crossing whose reset returned valid = false: state() = x_minus, the simulator stops
    Failure,       // the integrator failed (message): state() = the last good state at time()
  };
  Kind kind = Kind::Reached;
  double t = 0.0;                  // s, the time reached (t_stop, the crossing, or the failure)
  int guard = -1;                  // Event / InvalidReset: which guard
  Eigen::VectorXd x_minus;         // Event / InvalidReset: the state just before the reset
  ResetResult reset;               // Event / InvalidReset: the system's reset result (x_plus, diagnostics)
  double bracket = 0.0;            // s, Event / InvalidReset: the width of the bracket the crossing was located in
  std::string message;             // Failure: how; InvalidReset: the reset's reason
};

// The integrator workspace for one system; reuse it across runs (one per thread). Not copyable.
// Two ways to drive it: run() owns the sample loop (controller, observer, terminal check); start() + step() let the
// caller own it (a plant that advances one held input at a time, plant/rigid_plant.hpp). run() is start() and
// step() in a loop, so both give the same numbers.
class Simulator {
 public:
  // Allocates the integrator for `system` (kept by reference, must outlive the simulator). Throws
  // std::invalid_argument on bad settings.
  Simulator(HybridSystem& system, const SimulationSettings& settings);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // Simulates from (t0, x0) until settings.t_final, an invalid reset, max_events or a terminal condition.
  // x0 must have stateSize() entries and the controller must return inputSize() entries
  // (std::invalid_argument otherwise). `observer` and `terminal` are optional.
  SimulationResult run(double t0, const Eigen::VectorXd& x0, Controller& controller, Observer* observer = nullptr,
                       const TerminalCheck& terminal = {});

  // Sets the state (t0, x0) and forgets the integrator's step-size history. Throws std::invalid_argument if x0 has
  // the wrong size or is not finite.
  void start(double t0, const Eigen::VectorXd& x0);
  // Integrates with u held from time() to t_stop (> time()) or to the first enabled guard crossing; at a crossing
  // it applies the system's reset. Throws std::invalid_argument if u has the wrong size, t_stop <= time() or a reset
  // returns a state of the wrong size or not finite.
  StepResult step(const Eigen::VectorXd& u, double t_stop);
  double time() const;
  const Eigen::VectorXd& state() const;
  // Integrator counters since the last start().
  long rhsEvaluations() const;
  long guardEvaluations() const;
  long integratorSteps() const;

  const SimulationSettings& settings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot convenience: builds a Simulator and runs it.
SimulationResult simulate(HybridSystem& system, double t0, const Eigen::VectorXd& x0, Controller& controller,
                          const SimulationSettings& settings, Observer* observer = nullptr,
                          const TerminalCheck& terminal = {});

}  // namespace rcbf::hybrid

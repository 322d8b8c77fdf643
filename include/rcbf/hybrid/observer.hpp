#pragma once
// Callbacks of the simulator: one at every control sample and one at every event, for logging.
#include <Eigen/Dense>

#include "rcbf/hybrid/system.hpp"

namespace rcbf::hybrid {

// The state at a sample time and the input held from it.
struct Sample {
  double t;                  // s
  long index;                // 0, 1, 2, ... over the whole run
  int events;                // number of events (e.g. impacts = step index) before this sample
  const Eigen::VectorXd& x;  // sampled state
  const Eigen::VectorXd& u;  // input held over [t, t + T)
};

// One applied reset.
struct Event {
  double t;                        // s, the located guard crossing
  int guard;                       // which guard
  int index;                       // 0 for the first event of the run
  const Eigen::VectorXd& x_minus;  // state just before
  const ResetResult& reset;        // x_plus, validity, reason, diagnostics
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onSample(const Sample&) {}
  virtual void onEvent(const Event&) {}
};

}  // namespace rcbf::hybrid

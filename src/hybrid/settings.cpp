#include <cmath>
#include <stdexcept>
#include <string>

#include "rcbf/hybrid/simulator.hpp"

namespace rcbf::hybrid {

namespace {
void requirePositive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("SimulationSettings.") + field + " = " + std::to_string(v) +
                                ": expected a finite value > 0");
}
}  // namespace

void SimulationSettings::validate() const {
  if (!std::isfinite(t_final)) throw std::invalid_argument("SimulationSettings.t_final: expected a finite time in s");
  requirePositive(control_period, "control_period");
  requirePositive(rtol, "rtol");
  requirePositive(atol, "atol");
  requirePositive(event_tol, "event_tol");
  if (max_events < 0)
    throw std::invalid_argument("SimulationSettings.max_events = " + std::to_string(max_events) + ": expected >= 0");
  if (!(max_step >= 0.0) || !std::isfinite(max_step))
    throw std::invalid_argument("SimulationSettings.max_step = " + std::to_string(max_step) +
                                ": expected >= 0 (0 = no limit)");
  if (max_steps_per_sample < 1)
    throw std::invalid_argument("SimulationSettings.max_steps_per_sample = " + std::to_string(max_steps_per_sample) +
                                ": expected >= 1");
}

const char* toString(StopReason r) {
  switch (r) {
    case StopReason::FinalTime:
      return "final_time";
    case StopReason::MaxEvents:
      return "max_events";
    case StopReason::InvalidReset:
      return "invalid_reset";
    case StopReason::Terminal:
      return "terminal";
    case StopReason::IntegratorFailure:
      return "integrator_failure";
  }
  return "unknown";
}

}  // namespace rcbf::hybrid

#pragma once
// `rcbf gait check`: re-evaluation of a gait file on the nominal model (zero dynamics orbit, its integration
// accuracy, agreement with the recorded properties) and, when asked, the Poincare map of the full closed loop
// under the CLF-QP tracking controller (gait_poincare.hpp).
#include "rcbf/walking/gait/zero_dynamics.hpp"
#include "rcbf/walking/stance/gait_poincare.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace rcbf::walking {

struct GaitCheckSettings {
  int steps = 400;                // RK4 steps of the orbit; accuracy estimated against 2 * steps
  int samples = 201;              // samples for the extrema (max |u|, min N, ...)
  double clearance_window = 0.1;  // min swing clearance over s in [window, 1 - window]
  bool tracking = true;           // also the Poincare map under the CLF-QP (slower: ~seconds)
  TrackingSettings tracking_settings;
};

struct GaitCheck {
  Orbit orbit;                          // at `steps`
  double integration_error = 0.0;       // max relative change of w-, step duration, torque cost at 2 * steps
  double max_recorded_difference = 0.0; // max relative difference recorded vs re-evaluated properties
  std::string worst_recorded;           // the property with that difference
  double hybrid_invariance_residual = 0.0;
  double min_swing_clearance = 0.0;     // m, over s in [window, 1 - window]
  std::optional<TrackingFixedPoint> tracking;
  double tracking_eps = 0.0, tracking_p = 0.0, tracking_period = 0.0;  // the CLF-QP tuning used
  bool ok = false;                      // orbit exists (and, if computed, the tracking fixed point converged)
};

// Throws std::invalid_argument on a bad gait (validateGait) or settings.
GaitCheck checkGait(const Rabbit& rabbit, const GaitFile& file, const GaitCheckSettings& settings = {});

// The JSON of `rcbf gait check --json` (keys: docs/gait.md).
nlohmann::json toJson(const GaitCheck& check);
// A few human-readable lines.
std::string summary(const GaitCheck& check);

}  // namespace rcbf::walking

#pragma once
// How a walk chooses each step's gait (the controller kind's row says which: controller_kind.hpp gaitPolicy):
//   Library       the blend of the step-length library for the distance to the next stone (the paper's experiment)
//   LoadEstimate  (adaptive) an online least-squares estimate of the torso load (load_estimator.hpp) picks the blend
//                 of the gait grid (libraries by design load, gait_library.hpp GaitGrid; on a terrain with heights
//                 the step-height grid StepHeightGrid of config.height_gaits.grid, with the transition from the
//                 previous step's gait); before the first estimate the design load's gaits (designLoad);
//                 optionally a switch in the middle of the first step
//                 (config.adaptive.mid_step_switch) and the estimated model for the controller's rows
//                 (config.adaptive.estimated_model)
// One policy per walk (it keeps the estimator's state).
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/robot/rabbit.hpp"
#include "rcbf/walking/stance/footstep_barriers.hpp"
#include "rcbf/walking/walk/walk_setup.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace rcbf::walking {

// The load estimate one gait choice used (the first: the design load, before any sample), with when it was taken.
struct LoadChoice {
  double t = 0.0;
  double mass = 0.0, position = 0.0;  // kg, m from the hip
  int samples = 0;
};

class GaitPolicy {
 public:
  virtual ~GaitPolicy() = default;
  // The gait of a step that starts at time t towards a stone `distance` ahead (m, to its centre) whose top is
  // `window.height` above the stance stone's (footstep_barriers.hpp; 0 on flat ground): a blend of designed gaits
  // (not yet started at the post-impact state) and its post-impact phase velocity. On a terrain with heights
  // (hasHeights(window)) and with the setup's height library, the library's blend for (distance, height).
  virtual Gait stepGait(double t, double distance, const FootstepWindow& window, double& dtheta_plus) = 0;
  // At the sample (t, x) of step `steps_done`, before the controller runs, with the torque held since the previous
  // sample of the same step (null at the first sample of a step): a gait to track from x on (started at x, y = y' =
  // 0), or none.
  virtual std::optional<Gait> atSample(double t, const Vec10& x, const Vec4* held, int steps_done) {
    return std::nullopt;
  }
  // The model of the controller's rows for the current estimate; null: the walk's (nominal) model.
  virtual std::unique_ptr<Rabbit> controllerModel() const { return nullptr; }
  // Every estimate a gait choice used, in order (none for Library).
  virtual std::vector<LoadChoice> loadChoices() const { return {}; }
};

// The policy of `kind` for one walk; `true_load` (kg, m from the hip) only for config.adaptive.oracle.
std::unique_ptr<GaitPolicy> makeGaitPolicy(GaitPolicyKind kind, const WalkSetup& setup,
                                           std::pair<double, double> true_load);

}  // namespace rcbf::walking

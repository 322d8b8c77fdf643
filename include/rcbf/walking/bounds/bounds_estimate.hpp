#pragma once
// Uncertainty bounds of the stepping-stone experiment (paper eqs. 39, 51; docs/rabbit.md section 7): estimated with
// the control layer's generic estimator (control/uncertainty.hpp) between the nominal 32 kg model and the family
// of loaded models (loads 0..load_max kg on the torso), over states of simulated walking, times a margin.
// Stored as YAML (config/bounds_15kg.yaml), the file the robust controllers load.
#include "rcbf/control/uncertainty.hpp"
#include "rcbf/walking/config/bounds_file.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <string>
#include <vector>

namespace rcbf::walking {

enum class BoundsMethod {
  Samples,     // control::SampleEstimator: row bounds fitted to the walks' (state, torque) samples (default)
  Projection,  // control::estimateUncertainty: projection split, off-axis part over a torque box
};

struct BoundsSettings {
  BoundsMethod method = BoundsMethod::Samples;
  double max_delta2 = 0.9;  // Samples: cap on the fitted Delta_2 of a row, in [0, 1)
  bool two_sided = false;   // Samples: fit |error| (the paper's norm bound) instead of the worsening side only
  int robust_passes = 2;    // walks of the robust controller with the bounds so far, each followed by a re-fit
  double load_max = 15.0;   // kg; family: loads 0, load_max/n, ..., load_max (n = load_steps)
  int load_steps = 6;
  double margin = 1.2;      // >= 1, multiplies every raw maximum
  int walks_per_load = 2;   // walks (terrain seeds 1..walks_per_load) per load that generate the states
  int state_stride = 5;     // keep every state_stride-th control sample
  std::uint64_t seed = 1000;  // first terrain seed
  bool observed_torque_box = false;  // Projection: bound r mu over the torques the walks used, not +-150 N m
  double cutoff = 0.2;      // s: states of the last `cutoff` seconds before a failure are left out (a fall)
  // The declared set beyond the load mass (config: uncertainty.load_position range, uncertainty.links): the truths
  // are the load grid x `position_steps` positions (min..max) each with a link draw, plus `set_draws` random
  // draws of the whole set; every truth with link errors also as its mirror (the legs alternate as stance leg).
  int position_steps = 3;
  int set_draws = 8;
  // Coverage check: held-out draws of the set, each walked by the robust controller with the fitted bounds on
  // its own terrain; 0 = no check.
  int coverage_draws = 20;
  void validate() const;    // rcbf::InputError naming the field
};

// Walks the true plants (loads 0..load_max; for a config whose uncertainty set declares a load position range or
// link errors, the truths of BoundsSettings above) with the CLF-QP and the CBF-CLF-QP, fits the bounds to their
// samples, then `robust_passes` times walks them with the robust controller (B) using the bounds so far and
// re-fits over all samples (the last `cutoff` s before a failure left out). Each step is evaluated on the gait it
// tracked and on its barrier window. Margin applied. Progress lines go to `log` if not null.
// The recorded (state, torque) samples of a walk up to t_end, every stride-th, grouped by step: the samples the
// bounds are fitted to and checked on, each with its step (one gait and barrier window) and stance foot x. Steps
// without samples or without a recorded gait are left out. A walk with the sensing model (config sensing:) gives
// each sample the controller's view and command as (x, u) and the plant's state and torque as (x_true, u_true):
// the constraint rows' bounds are then fitted to the estimation and actuation errors too (control/uncertainty.hpp
// InputSample).
struct StepSamples {
  int step = 0;
  double stance_x = 0.0;
  std::vector<control::InputSample> samples;
};
std::vector<StepSamples> samplesByStep(const WalkResult& walk, double t_end, int stride);

BoundsFile estimateRabbitBounds(const ExperimentConfig& config, const BoundsSettings& settings,
                                std::ostream* log = nullptr);

// The coverage check alone: `draws` held-out draws of the config's set (drawTruth of deriveSeed(seed, 7000 + k),
// a stream the fit never uses), each walked with the robust controller using `bounds` on the draw's own terrain;
// every kept sample (as in the fit: the last `cutoff` s before a failure left out, every `stride`-th) evaluated
// against the draw's truth of that step (the mirror on odd steps for asymmetric link errors). Rows named h1, h2,
// h3, normal, friction_fwd, friction_back after delta_H, delta_G. `samples` receives the number of samples.
std::vector<control::RowCoverage> boundsCoverage(const ExperimentConfig& config, const BoundsFile& bounds, int draws,
                                                 std::uint64_t seed, int stride, double cutoff, long* samples = nullptr,
                                                 std::ostream* log = nullptr);

}  // namespace rcbf::walking

// The gait policies of the controller kinds.
#include "rcbf/walking/walk/gait_policy.hpp"

#include "rcbf/walking/gait/gait_library.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/load_estimator.hpp"

#include <array>
#include <optional>
#include <utility>

namespace rcbf::walking {

namespace {

// The transition from the previous step's staircase gait `from` (whose orbit the post-impact state is near) to
// `next`: coefficient k of degree M weighted (1 - k/M) from the previous gait, k/M from the next; the phase starts
// as the previous gait's and ends as the next's, with the previous post-impact phase velocity.
Gait transitionGait(const Gait& from, double dtheta_plus_from, Gait next, double& dtheta_plus) {
  const int M = next.degree();
  for (int k = 0; k <= M; ++k) {
    const double w = static_cast<double>(k) / M;
    next.alpha.col(k) = (1.0 - w) * from.alpha.col(k) + w * next.alpha.col(k);
  }
  next.phase.theta_plus = from.phase.theta_plus;
  dtheta_plus = dtheta_plus_from;
  return next;
}

class LibraryGaits final : public GaitPolicy {
 public:
  explicit LibraryGaits(const WalkSetup& s) : s_(s) {}
  Gait stepGait(double, double distance, const FootstepWindow& window, double& dtheta_plus) override {
    if (!(s_.heights && hasHeights(window))) return s_.library.gaitFor(distance, dtheta_plus);
    Gait next = s_.heights->gaitFor(distance, window.height, dtheta_plus);
    const bool transition = s_.config.height_gaits.transition && have_previous_;
    const double from_distance = previous_distance_, from_height = previous_height_;
    previous_distance_ = distance;
    previous_height_ = window.height;
    have_previous_ = true;
    if (!transition) return next;
    double dtp_from = 0.0;
    const Gait from = s_.heights->gaitFor(from_distance, from_height, dtp_from);
    return transitionGait(from, dtp_from, std::move(next), dtheta_plus);
  }

 private:
  const WalkSetup& s_;
  bool have_previous_ = false;
  double previous_distance_ = 0.0, previous_height_ = 0.0;
};

class LoadEstimateGaits final : public GaitPolicy {
 public:
  LoadEstimateGaits(const WalkSetup& s, std::pair<double, double> true_load)
      : s_(s), A_(s.config.adaptive), estimator_(s.description, s.config.rotor_inertia) {
    std::tie(mass_, position_) = A_.oracle ? true_load : designLoad(s.config, s.description.torso.com);
  }

  Gait stepGait(double t, double distance, const FootstepWindow& window, double& dtheta_plus) override {
    distance_ = distance;
    have_previous_ = false;  // no estimator interval across an impact
    update(t);
    on_heights_ = s_.height_grid && hasHeights(window);
    if (!on_heights_) return s_.grid->gaitFor(distance, mass_, position_, dtheta_plus);
    // Stones at different heights: the step-height grid's blend for the estimate, the transition from the
    // previous step's gait (its distance, height and estimate) when config.height_gaits.transition.
    height_ = window.height;
    Gait next = s_.height_grid->gaitFor(distance, height_, mass_, dtheta_plus);
    const bool transition = s_.config.height_gaits.transition && previous_step_.has_value();
    const std::optional<std::array<double, 3>> from_step = previous_step_;
    previous_step_ = std::array<double, 3>{distance, height_, mass_};
    if (!transition) return next;
    double dtp_from = 0.0;
    const Gait from = s_.height_grid->gaitFor((*from_step)[0], (*from_step)[1], (*from_step)[2], dtp_from);
    return transitionGait(from, dtp_from, std::move(next), dtheta_plus);
  }

  std::optional<Gait> atSample(double t, const Vec10& x, const Vec4* held, int steps_done) override {
    if (have_previous_ && t > t_previous_ && held) estimator_.addInterval(x_previous_, x, *held, t - t_previous_);
    have_previous_ = true;
    t_previous_ = t;
    x_previous_ = x;
    // Mid-step switch in the first step: the estimate's gait from the current phase on, started at the current
    // state, replaces the design load's.
    if (!A_.mid_step_switch || A_.oracle || switched_ || steps_done != 0 || t < A_.estimate_after) return std::nullopt;
    switched_ = true;
    update(t);
    double dp = 0.0;
    Gait g = on_heights_ ? s_.height_grid->gaitFor(distance_, height_, mass_, dp)
                         : s_.grid->gaitFor(distance_, mass_, position_, dp);
    if (on_heights_) (*previous_step_)[2] = mass_;  // the next step's transition starts from this gait
    const double theta = phaseAngle(g.phase, x.head<5>());
    if (!(theta > g.phase.theta_plus && theta < g.phase.theta_minus)) return std::nullopt;
    g = restrictGait(g, theta);
    if (!startGaitAt(g, x)) return std::nullopt;
    return g;
  }

  std::unique_ptr<Rabbit> controllerModel() const override {
    if (!A_.estimated_model) return nullptr;
    return std::make_unique<Rabbit>(s_.description, Options{mass_, position_, s_.config.rotor_inertia});
  }

  std::vector<LoadChoice> loadChoices() const override { return choices_; }

 private:
  // The estimate from the samples so far (none yet, or the oracle: unchanged), recorded as a choice at t.
  void update(double t) {
    if (!A_.oracle && estimator_.samples() > 0) {
      const LoadEstimate e = estimator_.estimate(A_.masses.front(), A_.masses.back());
      mass_ = e.mass;
      position_ = e.position;
    }
    choices_.push_back({t, mass_, position_, estimator_.samples()});
  }

  const WalkSetup& s_;
  const AdaptiveSettings& A_;
  LoadEstimator estimator_;
  double mass_ = 0.0, position_ = 0.0, distance_ = 0.0, height_ = 0.0;
  // The previous step's (distance, height, mass) on a terrain with heights (the grid's gait it tracked).
  std::optional<std::array<double, 3>> previous_step_;
  bool have_previous_ = false, switched_ = false, on_heights_ = false;
  double t_previous_ = 0.0;
  Vec10 x_previous_ = Vec10::Zero();
  std::vector<LoadChoice> choices_;
};

}  // namespace

std::unique_ptr<GaitPolicy> makeGaitPolicy(GaitPolicyKind kind, const WalkSetup& setup,
                                           std::pair<double, double> true_load) {
  if (kind == GaitPolicyKind::LoadEstimate) return std::make_unique<LoadEstimateGaits>(setup, true_load);
  return std::make_unique<LibraryGaits>(setup);
}

}  // namespace rcbf::walking

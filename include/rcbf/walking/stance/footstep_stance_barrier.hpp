#pragma once
// The footstep barriers h1, h2, h3 (footstep_barriers.hpp: O1, steep O2, shallow O3) as a StanceBarrier of
// RabbitControlModel: three rows h = gamma_b g + g' (eq. 20) for the current step's window, updated by the walker
// at every impact.
#include "rcbf/walking/stance/footstep_barriers.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

namespace rcbf::walking {

class FootstepStanceBarrier final : public StanceBarrier {
 public:
  // shape: circle radii and inset; gamma_b (1/s) of eq. (20). Throws std::invalid_argument if gamma_b <= 0.
  FootstepStanceBarrier(const FootstepBarrierShape& shape, double gamma_b);

  // The next stone's window measured from the stance foot (not yet inset; the inset is applied here).
  // Call between control steps (at an impact); throws std::invalid_argument on an empty window.
  void setStoneWindow(const FootstepWindow& stone);
  const FootstepWindow& window() const { return window_; }  // inset window in use

  int count() const override { return 3; }
  // "h1", "h2", "h3" (rows g1, g2, g3 of footstep_barriers.hpp).
  std::string name(int i) const override {
    static const char* const names[] = {"h1", "h2", "h3"};
    return i >= 0 && i < 3 ? names[i] : "h?";
  }
  void evaluate(const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h, Eigen::Ref<Eigen::VectorXd> Lfh,
                Eigen::Ref<Eigen::MatrixXd> Lgh) const override;

 private:
  FootstepBarrierShape shape_;
  double gamma_b_;
  FootstepWindow window_{0.40, 0.50};
  mutable BarrierRow row_;
};

}  // namespace rcbf::walking

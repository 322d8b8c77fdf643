#pragma once
// The footstep barriers h1, h2, h3 (footstep_barriers.hpp: O1, steep O2, shallow O3) as a StanceBarrier of
// RabbitControlModel: three rows h = gamma_b g + g' (eq. 20) for one step's window. Immutable: the walker builds a
// new barrier (and a new control model) for each step, with the next stone's window.
#include "rcbf/walking/stance/footstep_barriers.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

namespace rcbf::walking {

// The stone of a nominal 0.45 m step (5 cm wide), for a barrier that only sizes a model or a controller.
inline constexpr FootstepWindow kNominalStone{0.425, 0.475};

class FootstepStanceBarrier final : public StanceBarrier {
 public:
  // shape: circle radii and inset; gamma_b (1/s) of eq. (20); stone: the next stone's window measured from the
  // stance foot (not yet inset; the inset is applied here). Throws std::invalid_argument if gamma_b <= 0 or the
  // inset window is empty.
  FootstepStanceBarrier(const FootstepBarrierShape& shape, double gamma_b, const FootstepWindow& stone);

  const FootstepWindow& window() const { return window_; }  // inset window in use
  const FootstepBarrierShape& shape() const { return shape_; }
  double gammaB() const { return gamma_b_; }

  int count() const override { return 3; }
  // "h1", "h2", "h3" (rows g1, g2, g3 of footstep_barriers.hpp).
  std::string name(int i) const override {
    static const char* const names[] = {"h1", "h2", "h3"};
    return i >= 0 && i < 3 ? names[i] : "h?";
  }
  // Data: the eq. (20) row being written.
  struct Data final : StanceBarrierData {
    explicit Data(const FootstepStanceBarrier& b) : StanceBarrierData(b) {}
    BarrierRow row;
  };
  std::unique_ptr<StanceBarrierData> createData() const override { return std::make_unique<Data>(*this); }
  // `data` must come from this barrier's createData() (std::invalid_argument otherwise).
  void evaluate(StanceBarrierData& data, const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h,
                Eigen::Ref<Eigen::VectorXd> Lfh, Eigen::Ref<Eigen::MatrixXd> Lgh) const override;

 private:
  FootstepBarrierShape shape_;
  double gamma_b_;
  FootstepWindow window_;
};

}  // namespace rcbf::walking

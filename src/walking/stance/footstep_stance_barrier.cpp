// Footstep barriers plugged into the RABBIT control model.
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"

#include <stdexcept>
#include <string>

namespace rcbf::walking {

FootstepStanceBarrier::FootstepStanceBarrier(const FootstepBarrierShape& shape, double gamma_b)
    : shape_(shape), gamma_b_(gamma_b) {
  if (!(gamma_b > 0.0)) throw std::invalid_argument("footstep barrier: gamma_b must be > 0, got " + std::to_string(gamma_b));
  window_ = barrierWindow({0.425, 0.475}, shape_);
}

void FootstepStanceBarrier::setStoneWindow(const FootstepWindow& stone) { window_ = barrierWindow(stone, shape_); }

void FootstepStanceBarrier::evaluate(const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h,
                                     Eigen::Ref<Eigen::VectorXd> Lfh, Eigen::Ref<Eigen::MatrixXd> Lgh) const {
  const PositionBarrier g[3] = {footstepG1(window_, shape_, ctx.swing.r), footstepG2(window_, shape_, ctx.swing.r),
                                footstepG3(window_, shape_, ctx.swing.r)};
  for (int i = 0; i < 3; ++i) {
    relativeDegreeTwoRow(g[i], ctx.swing, gamma_b_, row_);  // eq. (20)
    h[i] = row_.h;
    Lfh[i] = row_.Lf_h;
    Lgh.row(i) = row_.Lg_h;
  }
}

}  // namespace rcbf::walking

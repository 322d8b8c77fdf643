// Footstep barriers plugged into the RABBIT control model.
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"

#include <stdexcept>
#include <string>

namespace rcbf::walking {

FootstepStanceBarrier::FootstepStanceBarrier(const FootstepBarrierShape& shape, double gamma_b,
                                             const FootstepWindow& stone)
    : shape_(shape), gamma_b_(gamma_b) {
  if (!(gamma_b > 0.0)) throw std::invalid_argument("footstep barrier: gamma_b must be > 0, got " + std::to_string(gamma_b));
  window_ = barrierWindow(stone, shape_);
}

void FootstepStanceBarrier::evaluate(StanceBarrierData& data, const StanceContext& ctx, Eigen::Ref<Eigen::VectorXd> h,
                                     Eigen::Ref<Eigen::VectorXd> Lfh, Eigen::Ref<Eigen::MatrixXd> Lgh) const {
  if (!data.createdBy(*this))
    throw std::invalid_argument("footstep barrier: evaluate: data was not created by this barrier (createData())");
  BarrierRow& row = static_cast<Data&>(data).row;
  const PositionBarrier g[3] = {footstepG1(window_, shape_, ctx.swing.r), footstepG2(window_, shape_, ctx.swing.r),
                                footstepG3(window_, shape_, ctx.swing.r)};
  for (int i = 0; i < 3; ++i) {
    relativeDegreeTwoRow(g[i], ctx.swing, gamma_b_, row);  // eq. (20)
    h[i] = row.h;
    Lfh[i] = row.Lf_h;
    Lgh.row(i) = row.Lg_h;
  }
}

}  // namespace rcbf::walking

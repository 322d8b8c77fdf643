#include "rcbf/control/io_linearization.hpp"

#include <stdexcept>
#include <string>

namespace rcbf::control {

IoLinearization::IoLinearization(int m) : lu(m), u_star(Eigen::VectorXd::Zero(m)), LgLfy_inv(Eigen::MatrixXd::Zero(m, m)) {}

void IoLinearization::compute(const Eigen::MatrixXd& LgLfy, const Eigen::VectorXd& Lf2y, double min_rcond) {
  lu.compute(LgLfy);
  rcond = lu.rcond();
  if (!(rcond >= min_rcond))
    throw std::runtime_error("I/O linearisation: L_g L_f y is singular (rcond " + std::to_string(rcond) +
                             " < " + std::to_string(min_rcond) + "), eq. (3) needs it invertible");
  LgLfy_inv.noalias() = lu.inverse();
  u_star.noalias() = -LgLfy_inv * Lf2y;  // eq. (4) / (22)
}

void IoLinearization::input(const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::VectorXd> u) const {
  u = u_star;
  u.noalias() += LgLfy_inv * mu;  // eq. (3)
}

}  // namespace rcbf::control

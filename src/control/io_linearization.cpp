#include "rcbf/control/io_linearization.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rcbf::control {

IoLinearization::IoLinearization(int m)
    : work(Eigen::MatrixXd::Zero(m, m)), u_star(Eigen::VectorXd::Zero(m)), LgLfy_inv(Eigen::MatrixXd::Zero(m, m)) {}

namespace {

// Induced 1-norm (largest absolute column sum), without temporaries.
double norm1(const Eigen::MatrixXd& A) {
  double best = 0.0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) best = std::max(best, A.col(j).lpNorm<1>());
  return best;
}

}  // namespace

void IoLinearization::compute(const Eigen::MatrixXd& LgLfy, const Eigen::VectorXd& Lf2y, double min_rcond) {
  // Gauss-Jordan elimination with partial pivoting on [work | inv], in place (no allocation).
  const Eigen::Index m = LgLfy.rows();
  work = LgLfy;
  LgLfy_inv.setIdentity();
  bool singular = false;
  for (Eigen::Index c = 0; c < m && !singular; ++c) {
    Eigen::Index piv = c;
    work.col(c).tail(m - c).cwiseAbs().maxCoeff(&piv);
    piv += c;
    if (work(piv, c) == 0.0) {
      singular = true;
      break;
    }
    if (piv != c) {
      work.row(c).swap(work.row(piv));
      LgLfy_inv.row(c).swap(LgLfy_inv.row(piv));
    }
    const double d = 1.0 / work(c, c);
    work.row(c) *= d;
    LgLfy_inv.row(c) *= d;
    for (Eigen::Index r = 0; r < m; ++r) {
      if (r == c || work(r, c) == 0.0) continue;
      const double f = work(r, c);
      work.row(r) -= f * work.row(c);
      LgLfy_inv.row(r) -= f * LgLfy_inv.row(c);
    }
  }
  // Exact 1-norm reciprocal condition number from the inverse (Eigen's estimator allocates).
  const double prod = norm1(LgLfy) * norm1(LgLfy_inv);
  rcond = (!singular && prod > 0.0 && std::isfinite(prod)) ? 1.0 / prod : 0.0;
  if (!(rcond >= min_rcond))
    throw std::runtime_error("I/O linearisation: L_g L_f y is singular (rcond " + std::to_string(rcond) +
                             " < " + std::to_string(min_rcond) + "), eq. (3) needs it invertible");
  u_star.noalias() = -LgLfy_inv * Lf2y;  // eq. (4) / (22)
}

void IoLinearization::input(const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::VectorXd> u) const {
  u = u_star;
  u.noalias() += LgLfy_inv * mu;  // eq. (3)
}

}  // namespace rcbf::control

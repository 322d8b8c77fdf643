#pragma once
// Input-output linearisation on the nominal model, eqs. (3-4) and (21-22):
//   u(x, mu) = u*(x) + (L_g L_f y)^-1 mu,   u*(x) = -(L_g L_f y)^-1 L_f^2 y,   so that (nominally) y'' = mu.
#include <Eigen/Dense>

namespace rcbf::control {

// Preallocated scratch for one system size m (no allocation in compute()).
struct IoLinearization {
  Eigen::MatrixXd work;                    // m x m scratch of the inversion (Gauss-Jordan, partial pivoting)
  Eigen::VectorXd u_star;                  // m, eq. (4) / (22)
  Eigen::MatrixXd LgLfy_inv;               // m x m
  double rcond = 0.0;                      // 1 / (|L_g L_f y|_1 |(L_g L_f y)^-1|_1), the exact 1-norm rcond

  explicit IoLinearization(int m = 0);
  // Factorises LgLfy and sets u_star, LgLfy_inv. Throws std::runtime_error("... L_g L_f y is singular ...") if
  // rcond < min_rcond (the decoupling matrix must be invertible, eq. 3).
  void compute(const Eigen::MatrixXd& LgLfy, const Eigen::VectorXd& Lf2y, double min_rcond = 1e-12);
  // u = u* + (L_g L_f y)^-1 mu, eq. (3). Writes into u (size m).
  void input(const Eigen::Ref<const Eigen::VectorXd>& mu, Eigen::Ref<Eigen::VectorXd> u) const;
};

}  // namespace rcbf::control

#pragma once
// Bezier polynomials in the normalised phase s in [0, 1]: the desired joint trajectories h_d(s) of the virtual
// constraints (Westervelt et al. 2007, sec. 6.3). One row of coefficients per output, degree M = columns - 1.
#include <Eigen/Dense>

namespace rcbf::walking {

inline constexpr int kMaxBezierDegree = 12;

// Value, first and second derivative in s of the Bezier polynomials with coefficients alpha (rows: outputs,
// columns: alpha_0..alpha_M) at s, written into b, db, ddb (each of length alpha.rows(); no allocation).
// s outside [0, 1] extrapolates the polynomial. Throws std::invalid_argument if the degree is outside
// 1..kMaxBezierDegree or an output's length differs from alpha.rows().
//   b(s)   = sum_k alpha_k C(M,k) s^k (1-s)^(M-k)
//   db(s)  = M sum_k (alpha_{k+1} - alpha_k) C(M-1,k) s^k (1-s)^(M-1-k)
//   ddb(s) = M (M-1) sum_k (alpha_{k+2} - 2 alpha_{k+1} + alpha_k) C(M-2,k) s^k (1-s)^(M-2-k)
void bezier(const Eigen::Ref<const Eigen::MatrixXd>& alpha, double s, Eigen::Ref<Eigen::VectorXd> b,
            Eigen::Ref<Eigen::VectorXd> db, Eigen::Ref<Eigen::VectorXd> ddb);

// Value only, for one row of coefficients (convenience for plotting and tests).
double bezierValue(const Eigen::RowVectorXd& alpha, double s);

}  // namespace rcbf::walking

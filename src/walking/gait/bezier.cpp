#include "rcbf/walking/gait/bezier.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace rcbf::walking {
namespace {

// Bernstein basis of degree n at s into out[0..n] (no allocation).
void bernstein(int n, double s, std::array<double, kMaxBezierDegree + 1>& out) {
  if (n < 0) return;
  std::array<double, kMaxBezierDegree + 1> sp{}, tp{};
  sp[0] = tp[0] = 1.0;
  for (int k = 1; k <= n; ++k) {
    sp[k] = sp[k - 1] * s;
    tp[k] = tp[k - 1] * (1.0 - s);
  }
  double binom = 1.0;  // C(n, k), updated incrementally
  for (int k = 0; k <= n; ++k) {
    out[k] = binom * sp[k] * tp[n - k];
    binom = binom * (n - k) / (k + 1);
  }
}

}  // namespace

void bezier(const Eigen::Ref<const Eigen::MatrixXd>& alpha, double s, Eigen::Ref<Eigen::VectorXd> b,
            Eigen::Ref<Eigen::VectorXd> db, Eigen::Ref<Eigen::VectorXd> ddb) {
  const int M = static_cast<int>(alpha.cols()) - 1;
  if (M < 1 || M > kMaxBezierDegree)
    throw std::invalid_argument("bezier: degree must be in 1.." + std::to_string(kMaxBezierDegree) + ", got " +
                                std::to_string(M));
  const auto n = alpha.rows();
  if (b.size() != n || db.size() != n || ddb.size() != n)
    throw std::invalid_argument("bezier: outputs must have length " + std::to_string(n) + " (rows of alpha)");
  b.setZero();
  db.setZero();
  ddb.setZero();
  std::array<double, kMaxBezierDegree + 1> basis{};
  bernstein(M, s, basis);
  for (int k = 0; k <= M; ++k) b += basis[k] * alpha.col(k);
  bernstein(M - 1, s, basis);
  for (int k = 0; k <= M - 1; ++k) db += (M * basis[k]) * (alpha.col(k + 1) - alpha.col(k));
  if (M >= 2) {
    bernstein(M - 2, s, basis);
    for (int k = 0; k <= M - 2; ++k)
      ddb += (M * (M - 1) * basis[k]) * (alpha.col(k + 2) - 2.0 * alpha.col(k + 1) + alpha.col(k));
  }
}

double bezierValue(const Eigen::RowVectorXd& alpha, double s) {
  Eigen::VectorXd b(1), db(1), ddb(1);
  bezier(alpha, s, b, db, ddb);
  return b(0);
}

}  // namespace rcbf::walking

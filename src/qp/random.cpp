#include "rcbf/qp/random.hpp"

#include <cmath>

namespace rcbf::qp {

double Lcg::normal() {
  const double u1 = 1.0 - uniform();  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

Problem randomBenchProblem(Lcg& rng, int n, int m) {
  Problem P;
  Eigen::MatrixXd M(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = rng.normal();
  P.H = M * M.transpose() / n;
  P.H.diagonal().array() += 0.1;
  P.g.resize(n);
  for (int i = 0; i < n; ++i) P.g[i] = 10.0 * rng.normal();
  P.A.resize(0, n);
  P.b.resize(0);
  P.C.resize(m, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) P.C(i, j) = rng.normal();
  Eigen::VectorXd xc(n);
  for (int i = 0; i < n; ++i) xc[i] = rng.normal();
  const Eigen::VectorXd cx = P.C * xc;
  P.l.resize(m);
  P.u.resize(m);
  for (int i = 0; i < m; ++i) {
    P.l[i] = cx[i] - rng.uniform(0.1, 1.0);
    P.u[i] = cx[i] + rng.uniform(0.1, 1.0);
  }
  return P;
}

}  // namespace rcbf::qp

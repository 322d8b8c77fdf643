#pragma once
// Seeded random control-affine terms for the controller tests.
#include "rcbf/control/system.hpp"

#include <random>

namespace rcbf::control::testing {

inline Dimensions randomDims(int m = 3, int nb = 2, int k = 3) { return Dimensions{2 * m, m, m, nb, k}; }

// Terms of a well-conditioned system: LgLfy = I + 0.3 N, barriers with h in [0.2, 1.2], constraint rows with
// bcu in [0.5, 3] so that u = 0 is strictly inside (the QP is feasible). Scale `spread` of the random entries.
inline AffineTerms randomTerms(const Dimensions& d, std::mt19937& rng, double spread = 1.0) {
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> un(0.0, 1.0);
  AffineTerms t(d);
  const int m = d.n_outputs;
  for (int i = 0; i < m; ++i) {
    t.y(i) = spread * n(rng);
    t.dy(i) = spread * n(rng);
    t.Lf2y(i) = spread * n(rng);
    for (int j = 0; j < m; ++j) t.LgLfy(i, j) = (i == j ? 1.0 : 0.0) + 0.3 * n(rng);
  }
  for (int j = 0; j < d.n_barriers; ++j) {
    t.h(j) = 0.2 + un(rng);
    t.Lfh(j) = spread * n(rng);
    for (int i = 0; i < m; ++i) t.Lgh(j, i) = n(rng);
  }
  for (int r = 0; r < d.n_constraints; ++r) {
    t.bcu(r) = 0.5 + 2.5 * un(rng);
    for (int i = 0; i < m; ++i) t.Acu(r, i) = n(rng);
  }
  return t;
}

// A "true" model near `nom`: every entry perturbed by `rel` (relative) and the drift by `abs_` (absolute);
// y, dy and h are kept (they are functions of the state).
inline AffineTerms perturbedTerms(const AffineTerms& nom, std::mt19937& rng, double rel, double abs_) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  AffineTerms t = nom;
  for (Eigen::Index i = 0; i < t.LgLfy.size(); ++i) t.LgLfy(i) *= 1.0 + rel * u(rng);
  for (Eigen::Index i = 0; i < t.Lf2y.size(); ++i) t.Lf2y(i) += abs_ * u(rng);
  for (Eigen::Index i = 0; i < t.Lgh.size(); ++i) t.Lgh(i) *= 1.0 + rel * u(rng);
  for (Eigen::Index i = 0; i < t.Lfh.size(); ++i) t.Lfh(i) += abs_ * u(rng);
  for (Eigen::Index i = 0; i < t.Acu.size(); ++i) t.Acu(i) *= 1.0 + rel * u(rng);
  for (Eigen::Index i = 0; i < t.bcu.size(); ++i) t.bcu(i) += abs_ * u(rng);
  return t;
}

}  // namespace rcbf::control::testing

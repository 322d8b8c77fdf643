#pragma once
// Test helpers for the QP layer: problems built from a known KKT point, infeasible problems with a known reason,
// and KKT / Farkas checks recomputed from the raw problem data (never from the solver's own residuals).
#include "rcbf/qp/problem.hpp"
#include "rcbf/qp/random.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <string>

namespace rcbf::qp::testing {

// A problem whose unique solution x_star is known by construction.
struct Constructed {
  Problem P;
  Eigen::VectorXd x_star;
  double cond = 1.0;      // condition number of H
  int strongly_active = 0;
  int weakly_active = 0;  // active at x_star with a zero multiplier (degenerate vertex when the total exceeds n)
};

inline Eigen::MatrixXd randomOrthogonal(Lcg& rng, int n) {
  Eigen::MatrixXd M(n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) M(i, j) = rng.normal();
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(M);
  return qr.householderQ();
}

// H with condition number 10^log10_cond: diagonal or rotated, eigenvalues log-spread around 1.
inline Eigen::MatrixXd randomSpd(Lcg& rng, int n, double log10_cond, bool diagonal) {
  Eigen::VectorXd lam(n);
  for (int i = 0; i < n; ++i) lam[i] = std::pow(10.0, log10_cond * (rng.uniform() - 0.5));
  lam[0] = std::pow(10.0, 0.5 * log10_cond);
  if (n > 1) lam[n - 1] = std::pow(10.0, -0.5 * log10_cond);
  if (diagonal) return lam.asDiagonal();
  const Eigen::MatrixXd Q = randomOrthogonal(rng, n);
  Eigen::MatrixXd H = Q * lam.asDiagonal() * Q.transpose();
  return 0.5 * (H + H.transpose());
}

// A random feasible QP built from its solution: pick x*, the active set (strongly active rows with nonzero
// multipliers, at most n - p of them; weakly active rows with zero multipliers, any number), the multipliers,
// then g = -(H x* + A'y + C'z + w). Rows: fresh, duplicated (scaled copies) and redundant (combinations of two
// earlier rows); two-sided, one-sided and l = u rows; bounds on about half of the problems; duplicated
// (dependent, consistent) equalities.
inline Constructed randomKkt(Lcg& rng, int n, int m, double max_log10_cond = 8.0) {
  Constructed out;
  Problem& P = out.P;
  const double log_cond = rng.uniform(0.0, max_log10_cond);
  out.cond = std::pow(10.0, log_cond);
  P.H = randomSpd(rng, n, log_cond, rng.uniform() < 0.3);
  Eigen::VectorXd xs(n);
  for (int i = 0; i < n; ++i) xs[i] = rng.normal();
  out.x_star = xs;
  const bool degenerate = rng.uniform() < 0.3;  // many weakly active constraints
  const double p_weak = degenerate ? 0.5 : 0.1;

  // Equalities, plus sometimes a duplicate of the first one (dependent but consistent).
  int p = rng.integer(0, std::min(n, 4));
  if (rng.uniform() < 0.5) p = 0;
  const bool dup_eq = p >= 1 && rng.uniform() < 0.25;
  P.A.resize(p + (dup_eq ? 1 : 0), n);
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < n; ++j) P.A(i, j) = rng.normal();
  if (dup_eq) P.A.row(p) = -2.0 * P.A.row(0);
  P.b = P.A * xs;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(P.A.rows());
  for (int i = 0; i < p; ++i) y[i] = rng.normal();
  int budget = n - p;  // strongly active constraints left (independent normals)

  // Sets bounds lo/hi of a constraint with value v = n'x*, returns its multiplier (Result sign convention).
  auto sides = [&](double v, double scale, bool can_strong, double& lo, double& hi) {
    const double gap1 = scale * rng.uniform(0.1, 3.0), gap2 = scale * rng.uniform(0.1, 3.0);
    const bool one_sided = rng.uniform() < 0.4;
    const double roll = rng.uniform();
    const bool strong = can_strong && budget > 0 && roll < 0.35;
    const bool weak = !strong && roll > 1.0 - p_weak;
    const bool upper = rng.uniform() < 0.5;
    lo = v - gap1;
    hi = v + gap2;
    if (strong || weak) (upper ? hi : lo) = v;
    if (one_sided) (upper ? lo : hi) = upper ? -kInf : kInf;
    if ((strong || weak) && rng.uniform() < 0.05) lo = hi = v;  // equality written as a row
    if (strong) {
      --budget;
      ++out.strongly_active;
      return (upper ? 1.0 : -1.0) * rng.uniform(0.1, 2.0);
    }
    if (weak) ++out.weakly_active;
    return 0.0;
  };

  P.C.resize(m, n);
  P.l.resize(m);
  P.u.resize(m);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    const double kind = rng.uniform();
    if (kind < 0.1 && i >= 1) {  // scaled duplicate of an earlier row, same feasible set
      const int k = rng.integer(0, i - 1);
      const double a = rng.uniform(0.5, 2.0);
      P.C.row(i) = a * P.C.row(k);
      P.l[i] = a * P.l[k];
      P.u[i] = a * P.u[k];
      if (P.l[i] == P.C.row(i).dot(xs) || P.u[i] == P.C.row(i).dot(xs)) ++out.weakly_active;
      continue;
    }
    const bool combo = kind < 0.2 && i >= 2;
    if (combo) {  // redundant: combination of two earlier rows
      const int a = rng.integer(0, i - 1), b = rng.integer(0, i - 1);
      P.C.row(i) = rng.uniform(0.2, 1.5) * P.C.row(a) + rng.uniform(-1.5, 1.5) * P.C.row(b);
    } else {
      const double s = std::pow(10.0, rng.uniform(-1.0, 1.0));
      for (int j = 0; j < n; ++j) P.C(i, j) = s * rng.normal();
    }
    const double v = P.C.row(i).dot(xs);
    z[i] = sides(v, P.C.row(i).norm(), !combo, P.l[i], P.u[i]);
  }
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  if (rng.uniform() < 0.5) {
    P.lb.resize(n);
    P.ub.resize(n);
    for (int j = 0; j < n; ++j) w[j] = sides(xs[j], 1.0, true, P.lb[j], P.ub[j]);
  }
  P.g = -(P.H * xs + P.A.transpose() * y + P.C.transpose() * z + w);
  return out;
}

// Infeasible problem kinds, each hidden among random feasible rows.
enum class Infeasible { OpposedRows, FarkasCombination, BoundVsRow, InconsistentEqualities, EqualityVsRow };

inline Problem randomInfeasible(Lcg& rng, int n, int m_pad, Infeasible kind) {
  Constructed base = randomKkt(rng, n, m_pad, 4.0);
  Problem P = base.P;
  const Eigen::VectorXd& xs = base.x_star;
  auto addRow = [&](const Eigen::RowVectorXd& c, double lo, double hi) {
    const int m = P.m();
    P.C.conservativeResize(m + 1, n);
    P.l.conservativeResize(m + 1);
    P.u.conservativeResize(m + 1);
    P.C.row(m) = c;
    P.l[m] = lo;
    P.u[m] = hi;
  };
  Eigen::RowVectorXd c(n);
  for (int j = 0; j < n; ++j) c[j] = rng.normal();
  const double v = c.dot(xs);
  switch (kind) {
    case Infeasible::OpposedRows: {  // c'x >= v + gap and 2c'x <= 2v
      const double gap = rng.uniform(1e-3, 1.0);
      addRow(c, v + gap, kInf);
      addRow(2.0 * c, -kInf, 2.0 * v);
      break;
    }
    case Infeasible::FarkasCombination: {  // c_k'x <= u_k (k = 1..K) and -(sum lambda_k c_k)'x <= -(sum lambda u) - gap
      const int K = rng.integer(1, n + 1);
      Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(n);
      double rhs = 0.0;
      for (int k = 0; k < K; ++k) {
        Eigen::RowVectorXd ck(n);
        for (int j = 0; j < n; ++j) ck[j] = rng.normal();
        const double uk = ck.dot(xs) + rng.uniform(0.0, 1.0);
        const double lam = rng.uniform(0.1, 2.0);
        addRow(ck, -kInf, uk);
        sum += lam * ck;
        rhs += lam * uk;
      }
      addRow(-sum, -kInf, -rhs - rng.uniform(1e-3, 1.0));
      break;
    }
    case Infeasible::BoundVsRow: {  // x_j >= lb_j and x_j <= lb_j - gap written as a row
      const int j = rng.integer(0, n - 1);
      if (P.lb.size() == 0) {
        P.lb = Eigen::VectorXd::Constant(n, -kInf);
        P.ub = Eigen::VectorXd::Constant(n, kInf);
      }
      P.lb[j] = xs[j] + rng.uniform(0.0, 1.0);
      P.ub[j] = std::max(P.ub[j], P.lb[j]);
      Eigen::RowVectorXd e = Eigen::RowVectorXd::Zero(n);
      e[j] = rng.uniform(0.5, 2.0);
      addRow(e, -kInf, e[j] * (P.lb[j] - rng.uniform(1e-3, 1.0)));
      break;
    }
    case Infeasible::InconsistentEqualities: {  // a3 = a1 + a2 with b3 = b1 + b2 + gap
      Eigen::MatrixXd A(P.p() + 3, n);
      A.topRows(P.p()) = P.A;
      Eigen::VectorXd b(P.p() + 3);
      b.head(P.p()) = P.b;
      for (int j = 0; j < n; ++j) A(P.p(), j) = rng.normal(), A(P.p() + 1, j) = rng.normal();
      A.row(P.p() + 2) = A.row(P.p()) + A.row(P.p() + 1);
      b[P.p()] = A.row(P.p()).dot(xs);
      b[P.p() + 1] = A.row(P.p() + 1).dot(xs);
      b[P.p() + 2] = b[P.p()] + b[P.p() + 1] + rng.uniform(1e-3, 1.0);
      P.A = A;
      P.b = b;
      break;
    }
    case Infeasible::EqualityVsRow: {  // c'x = v and c'x >= v + gap
      const int p0 = P.p();
      P.A.conservativeResize(p0 + 1, n);
      P.b.conservativeResize(p0 + 1);
      P.A.row(p0) = c;
      P.b[p0] = v;
      addRow(-c, -kInf, -v - rng.uniform(1e-3, 1.0));
      break;
    }
  }
  return P;
}

// Max over entries of |a| * |b| sums: the magnitude scale of a product M x, row by row.
inline Eigen::VectorXd absProduct(const Eigen::MatrixXd& M, const Eigen::VectorXd& x) {
  if (M.size() == 0) return Eigen::VectorXd::Zero(M.rows());
  return M.cwiseAbs() * x.cwiseAbs();
}

struct Kkt {
  double stationarity = 0, primal = 0, dual = 0, complementarity = 0;  // all relative, see kkt()
  double worst() const { return std::max({stationarity, primal, dual, complementarity}); }
  std::string str() const {
    return "stat " + std::to_string(stationarity) + " primal " + std::to_string(primal) + " dual " +
           std::to_string(dual) + " compl " + std::to_string(complementarity);
  }
};

// KKT conditions of (x, y, z, w) recomputed from the raw data, each relative to the magnitude of its terms:
// stationarity |Hx + g + A'y + C'z + w|_i / (1 + sum of |terms|_i); primal violation of row i / (1 + |c_i||x| + |bound|);
// dual feasibility (wrong-sign multiplier on an infinite side) / (1 + |z|max); complementarity
// |z_i| * slack_i / ((1 + |z|max) (1 + |c_i||x| + |bound|)).
inline Kkt kkt(const Problem& P, const Eigen::VectorXd& x, const Eigen::VectorXd& y, const Eigen::VectorXd& z,
               const Eigen::VectorXd& w) {
  Kkt k;
  const int n = P.n(), p = P.p(), m = P.m();
  Eigen::VectorXd st = P.H * x + P.g + w, sc = absProduct(P.H, x) + P.g.cwiseAbs() + w.cwiseAbs();
  if (p) st += P.A.transpose() * y, sc += absProduct(P.A.transpose(), y);
  if (m) st += P.C.transpose() * z, sc += absProduct(P.C.transpose(), z);
  for (int i = 0; i < n; ++i) k.stationarity = std::max(k.stationarity, std::abs(st[i]) / (1.0 + sc.maxCoeff()));
  const double mult = 1.0 + std::max({y.size() ? y.cwiseAbs().maxCoeff() : 0.0, z.size() ? z.cwiseAbs().maxCoeff() : 0.0,
                                      w.cwiseAbs().maxCoeff()});
  // One two-sided constraint lo <= v <= hi with magnitude s and multiplier t (> 0 upper, < 0 lower).
  auto check = [&](double v, double s, double lo, double hi, double t) {
    const double sl = 1.0 + s + (std::isfinite(lo) ? std::abs(lo) : 0.0);
    const double su = 1.0 + s + (std::isfinite(hi) ? std::abs(hi) : 0.0);
    k.primal = std::max({k.primal, (lo - v) / sl, (v - hi) / su});
    if (t > 0) {
      if (!std::isfinite(hi)) k.dual = std::max(k.dual, t / mult);
      else k.complementarity = std::max(k.complementarity, t * std::abs(hi - v) / (mult * su));
    } else if (t < 0) {
      if (!std::isfinite(lo)) k.dual = std::max(k.dual, -t / mult);
      else k.complementarity = std::max(k.complementarity, -t * std::abs(v - lo) / (mult * sl));
    }
  };
  const Eigen::VectorXd ax = p ? Eigen::VectorXd(P.A * x) : Eigen::VectorXd(), sa = absProduct(P.A, x);
  for (int i = 0; i < p; ++i) {
    const double s = 1.0 + sa[i] + std::abs(P.b[i]);
    k.primal = std::max(k.primal, std::abs(ax[i] - P.b[i]) / s);
  }
  const Eigen::VectorXd cx = m ? Eigen::VectorXd(P.C * x) : Eigen::VectorXd(), scx = absProduct(P.C, x);
  for (int i = 0; i < m; ++i) check(cx[i], scx[i], P.l[i], P.u[i], z[i]);
  for (int j = 0; j < n; ++j) {
    const double lo = P.lb.size() ? P.lb[j] : -kInf, hi = P.ub.size() ? P.ub[j] : kInf;
    check(x[j], std::abs(x[j]), lo, hi, w[j]);
  }
  return k;
}

inline Kkt kkt(const Problem& P, const Result& r) { return kkt(P, r.x, r.y, r.z, r.w); }

// Checks a Farkas certificate [y; z; w] from the raw data. Returns "" if valid, else what fails:
// A'y + C'z + w = 0 (relative to the magnitudes of the terms), no multiplier on an infinite side, and
// b'y + sum(z+ u - z- l) + sum(w+ ub - w- lb) < 0 clearly (relative to the magnitudes of its terms).
inline std::string checkCertificate(const Problem& P, const Eigen::VectorXd& cert, double tol = 1e-9) {
  const int n = P.n(), p = P.p(), m = P.m();
  if (cert.size() != p + m + n) return "certificate size " + std::to_string(cert.size());
  if (!cert.allFinite()) return "certificate not finite";
  const Eigen::VectorXd y = cert.head(p), z = cert.segment(p, m), w = cert.tail(n);
  Eigen::VectorXd st = w, sc = w.cwiseAbs();
  if (p) st += P.A.transpose() * y, sc += absProduct(P.A.transpose(), y);
  if (m) st += P.C.transpose() * z, sc += absProduct(P.C.transpose(), z);
  const double cmax = cert.cwiseAbs().maxCoeff();
  if (cmax == 0.0) return "certificate is zero";
  if (st.cwiseAbs().maxCoeff() > tol * (sc.maxCoeff() + 1e-300))
    return "A'y + C'z + w = " + std::to_string(st.cwiseAbs().maxCoeff()) + " not 0";
  double value = 0.0, mag = 0.0;
  auto side = [&](double t, double lo, double hi) -> bool {
    if (std::abs(t) <= 1e-14 * cmax) return true;  // numerically zero
    const double bnd = t > 0 ? hi : lo;
    if (!std::isfinite(bnd)) return false;
    value += t * bnd;
    mag += std::abs(t * bnd);
    return true;
  };
  for (int i = 0; i < p; ++i) value += y[i] * P.b[i], mag += std::abs(y[i] * P.b[i]);
  for (int i = 0; i < m; ++i)
    if (!side(z[i], P.l[i], P.u[i])) return "multiplier on an infinite side of row " + std::to_string(i);
  for (int j = 0; j < n; ++j)
    if (!side(w[j], P.lb.size() ? P.lb[j] : -kInf, P.ub.size() ? P.ub[j] : kInf))
      return "multiplier on an infinite bound " + std::to_string(j);
  if (!(value < -tol * (mag + cmax))) return "certificate value " + std::to_string(value) + " not < 0";
  return "";
}

}  // namespace rcbf::qp::testing

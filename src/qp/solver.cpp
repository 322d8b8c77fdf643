// Goldfarb-Idnani dual active-set method (Math. Programming 27, 1983), in the numerically stable form of
// Powell's QL / quadprog: J = L^-T Q, N = J [R; 0], Givens rotations on add and drop.
// Constraints are one-sided, n'x >= b:  equality j: (a_j, b_j);  row i lower: (c_i, l_i), upper: (-c_i, -u_i);
// bound k lower: (e_k, lb_k), upper: (-e_k, -ub_k). GI multipliers t >= 0 satisfy  H x + g = sum t_k n_k.
#include "rcbf/qp/solver.hpp"

#include "rcbf/qp/validate.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace rcbf::qp {

namespace {
constexpr int kInactive = 0;
constexpr int kExcluded = 2;  // found dependent after a full step: skipped for the rest of this solve
}  // namespace

struct Solver::Impl {
  // Capacity (setup sizes) and the leading dimension of the square workspaces.
  int nmax = 0, pmax = 0, mmax = 0;
  bool bounds = false;
  int ld = 0;
  // Sizes of the current problem.
  int n = 0, p = 0, m = 0;
  bool has_bounds = false;
  Eigen::MatrixXd L, J, R;      // ld x ld: Cholesky factor, J = L^-T Q, upper-triangular R
  Eigen::MatrixXd At;           // n x p: equality normals as contiguous columns
  const double* Cm = nullptr;   // the problem's C (m x n, column-major), read in place
  Eigen::VectorXd lo, hi;       // p + m + n: GI bounds per constraint id (equalities: lo = hi = b)
  Eigen::VectorXd scale;        // p + m + n: ||normal|| per constraint id
  Eigen::VectorXd tol_lo, tol_hi, inv_scale;  // p + m + n: violation thresholds per side, 1 / ||normal||
  Eigen::VectorXd x0, x, zdir, d, r, np, u, tmp, cx;
  std::vector<int> state;       // p + m + n: kInactive, +1 lower side active, -1 upper side active, kExcluded
  std::vector<int> act, side;   // active constraint ids and sides, in factor order (size <= n)
  std::vector<int> dep_eq;      // equalities found dependent on the earlier ones
  std::vector<int> warm, warm_side;  // previous solution's inequality active set
  int q = 0;                    // number of active constraints
  int last_n = -1, last_p = -1, last_m = -1;
  bool last_bounds = false;
  Result res;

  double* Jc(int k) { return J.data() + static_cast<Eigen::Index>(k) * ld; }
  double& Rij(int i, int j) { return R.data()[i + static_cast<Eigen::Index>(j) * ld]; }

  void allocate(int n_, int p_, int m_, bool bounds_);
  const char* factorize(const Problem& P, double zero_tol);
  void loadData(const Problem& P, double tol);
  double normal(int id, int s, double* out) const;
  double bound(int id, int s) const { return s > 0 ? lo[id] : -hi[id]; }
  void computeD(int id, int s);
  bool addToFactor(double dependency_tol);
  void dropFromFactor(int k);
  void subspaceSolve();
  int dependentEquality(const Problem& P, double tol);
  void certificate(int id, int s);
  void rowProducts();
  bool mostViolated(int& id, int& s, double& slack);
  void finish(const Problem& P, Status status);
};

void Solver::Impl::allocate(int n_, int p_, int m_, bool bounds_) {
  nmax = std::max(n_, 1);
  pmax = std::max(p_, 0);
  mmax = std::max(m_, 0);
  bounds = bounds_;
  ld = nmax;
  L.setZero(ld, ld);
  J.setZero(ld, ld);
  R.setZero(ld, ld);
  At.resize(nmax, pmax);
  const int nc = pmax + mmax + nmax;
  lo.resize(nc);
  hi.resize(nc);
  scale.resize(nc);
  tol_lo.resize(nc);
  tol_hi.resize(nc);
  inv_scale.resize(nc);
  cx.resize(std::max(mmax, 1));
  x0.resize(nmax);
  x.resize(nmax);
  zdir.resize(nmax);
  d.resize(nmax);
  r.resize(nmax + 1);
  np.resize(nmax);
  u.resize(nmax + 1);
  tmp.resize(nc);
  state.assign(nc, kInactive);
  act.assign(nmax + 1, 0);
  side.assign(nmax + 1, 0);
  dep_eq.assign(pmax, 0);
  warm.assign(nmax, -1);
  warm_side.assign(nmax, 0);
  res.active_set.reserve(nmax);
  res.x.setZero(nmax);
  res.y.setZero(pmax);
  res.z.setZero(mmax);
  res.w.setZero(nmax);
  res.certificate.setZero(pmax + mmax + nmax);
  last_n = -1;
}

// H = L L' (lower triangle of H), then J = L^-T (upper triangular) and x0 = -H^-1 g.
const char* Solver::Impl::factorize(const Problem& P, double zero_tol) {
  const double* H = P.H.data();
  double* Lm = L.data();
  double hmax = 0.0;
  for (int i = 0; i < n; ++i) hmax = std::max(hmax, std::abs(H[i + i * n]));
  const double pivot_min = zero_tol * std::max(hmax, 1e-300);
  bool diagonal = true;  // the controllers' H: skip the Cholesky, J = diag(1 / sqrt(H_ii)), x0 = -g ./ H_ii
  for (int j = 0; j < n && diagonal; ++j)
    for (int i = j + 1; i < n; ++i)
      if (H[i + j * n] != 0.0) {
        diagonal = false;
        break;
      }
  if (diagonal) {
    for (int j = 0; j < n; ++j) {
      const double h = H[j + j * n];
      if (!(h > pivot_min)) return "H: not positive definite (Cholesky pivot <= zero_tol * max|H_ii|)";
      double* Jj = Jc(j);
      for (int i = 0; i < n; ++i) Jj[i] = 0.0;
      Jj[j] = 1.0 / std::sqrt(h);
      x0[j] = -P.g[j] / h;
    }
    return nullptr;
  }
  for (int j = 0; j < n; ++j) {
    double* Lj = Lm + j * ld;
    for (int i = j; i < n; ++i) Lj[i] = H[i + j * n];
    for (int k = 0; k < j; ++k) {
      const double* Lk = Lm + k * ld;
      const double f = Lk[j];
      for (int i = j; i < n; ++i) Lj[i] -= f * Lk[i];
    }
    if (!(Lj[j] > pivot_min)) return "H: not positive definite (Cholesky pivot <= zero_tol * max|H_ii|)";
    const double s = std::sqrt(Lj[j]);
    Lj[j] = s;
    const double inv = 1.0 / s;
    for (int i = j + 1; i < n; ++i) Lj[i] *= inv;
  }
  // Solve L' J = I column by column (J upper triangular).
  for (int j = 0; j < n; ++j) {
    double* Jj = Jc(j);
    for (int i = j + 1; i < n; ++i) Jj[i] = 0.0;
    Jj[j] = 1.0 / Lm[j + j * ld];
    for (int i = j - 1; i >= 0; --i) {
      const double* Li = Lm + i * ld;
      double s = 0.0;
      for (int k = i + 1; k <= j; ++k) s += Li[k] * Jj[k];
      Jj[i] = -s / Li[i];
    }
  }
  // x0 = -J J' g.
  const double* g = P.g.data();
  for (int k = 0; k < n; ++k) {
    const double* Jk = Jc(k);
    double s = 0.0;
    for (int i = 0; i <= k; ++i) s += Jk[i] * g[i];
    d[k] = s;
  }
  for (int i = 0; i < n; ++i) x0[i] = 0.0;
  for (int k = 0; k < n; ++k) {
    const double* Jk = Jc(k);
    const double dk = d[k];
    for (int i = 0; i <= k; ++i) x0[i] -= Jk[i] * dk;
  }
  return nullptr;
}

// Copies the equality normals into contiguous columns and the bounds into one table indexed by id; the
// violation thresholds tol * (||n|| + |bound|) of both sides and 1 / ||n|| are tabulated once per solve.
void Solver::Impl::loadData(const Problem& P, double tol) {
  const double* A = P.A.data();
  const double* C = P.C.data();
  for (int j = 0; j < p; ++j) {
    double* a = At.data() + j * n;
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
      a[k] = A[j + k * p];
      s += a[k] * a[k];
    }
    lo[j] = hi[j] = P.b[j];
    scale[j] = std::sqrt(s);
  }
  Cm = C;
  double* sc = scale.data() + p;
  for (int i = 0; i < m; ++i) sc[i] = 0.0;
  for (int k = 0; k < n; ++k) {  // row norms column by column (contiguous, vectorises)
    const double* col = C + static_cast<Eigen::Index>(k) * m;
    for (int i = 0; i < m; ++i) sc[i] += col[i] * col[i];
  }
  for (int i = 0; i < m; ++i) {
    sc[i] = std::sqrt(sc[i]);
    lo[p + i] = P.l[i];
    hi[p + i] = P.u[i];
  }
  const int nb = has_bounds ? n : 0;
  for (int k = 0; k < nb; ++k) {
    lo[p + m + k] = P.lb.size() ? P.lb[k] : -kInf;
    hi[p + m + k] = P.ub.size() ? P.ub[k] : kInf;
    scale[p + m + k] = 1.0;
  }
  for (int id = 0; id < p + m + nb; ++id) {
    state[id] = kInactive;
    tol_lo[id] = tol * (scale[id] + std::abs(lo[id]));
    tol_hi[id] = tol * (scale[id] + std::abs(hi[id]));
    inv_scale[id] = 1.0 / std::max(scale[id], 1e-300);
  }
}

// The normal of constraint (id, side s) into `out`; returns its right-hand side.
double Solver::Impl::normal(int id, int s, double* out) const {
  if (id < p) {
    const double* a = At.data() + id * n;
    for (int k = 0; k < n; ++k) out[k] = s * a[k];
  } else if (id < p + m) {
    const double* c = Cm + (id - p);
    for (int k = 0; k < n; ++k) out[k] = s * c[static_cast<Eigen::Index>(k) * m];
  } else {
    for (int k = 0; k < n; ++k) out[k] = 0.0;
    out[id - p - m] = s;
  }
  return bound(id, s);
}

// d = J' n for constraint (id, s); np holds the normal afterwards.
void Solver::Impl::computeD(int id, int s) {
  if (id >= p + m) {  // bound: J' e_k is row k of J
    const int row = id - p - m;
    for (int k = 0; k < n; ++k) np[k] = 0.0;
    np[row] = s;
    const double* Jr = J.data() + row;
    for (int k = 0; k < n; ++k) d[k] = s * Jr[k * ld];
    return;
  }
  normal(id, s, np.data());
  const double* __restrict v = np.data();
  double* __restrict dv = d.data();
  for (int k = 0; k < n; ++k) {
    const double* __restrict Jk = Jc(k);
    double acc = 0.0;
    for (int i = 0; i < n; ++i) acc += Jk[i] * v[i];
    dv[k] = acc;
  }
}

// Appends d = J' n_new as column q of R: rotates d[q+1..n) into d[q], applying the rotations to J's columns.
// Returns false (nothing changed) when n_new is dependent on the active normals: ||d[q..n)|| <= tol ||d||.
bool Solver::Impl::addToFactor(double dependency_tol) {
  double dn2 = 0.0, zn = 0.0;
  for (int k = 0; k < q; ++k) dn2 += d[k] * d[k];
  for (int k = q; k < n; ++k) zn += d[k] * d[k];
  dn2 += zn;
  if (zn <= dependency_tol * dependency_tol * dn2) return false;
  for (int j = n - 1; j > q; --j) {
    double cc = d[j - 1], ss = d[j];
    const double h = std::sqrt(cc * cc + ss * ss);
    if (h == 0.0) continue;
    d[j] = 0.0;
    cc /= h;
    ss /= h;
    if (cc < 0.0) {
      cc = -cc;
      ss = -ss;
      d[j - 1] = -h;
    } else {
      d[j - 1] = h;
    }
    const double xny = ss / (1.0 + cc);
    double* __restrict J0 = Jc(j - 1);
    double* __restrict J1 = Jc(j);
    for (int k = 0; k < n; ++k) {
      const double t1 = J0[k], t2 = J1[k];
      J0[k] = t1 * cc + t2 * ss;
      J1[k] = xny * (t1 + J0[k]) - t2;
    }
  }
  for (int i = 0; i <= q; ++i) Rij(i, q) = d[i];
  ++q;
  return true;
}

// Removes active constraint k (factor position): shifts R's columns and the multipliers u (including the
// pending multiplier u[q]), then restores R to upper-triangular form with rotations applied to J and to
// d = J' n (so d stays valid for the constraint being added without recomputing it).
void Solver::Impl::dropFromFactor(int k) {
  state[act[k]] = kInactive;
  for (int i = k; i < q - 1; ++i) {
    act[i] = act[i + 1];
    side[i] = side[i + 1];
    u[i] = u[i + 1];
    for (int row = 0; row <= i + 1; ++row) Rij(row, i) = Rij(row, i + 1);
  }
  u[q - 1] = u[q];
  u[q] = 0.0;
  for (int row = 0; row < n; ++row) Rij(row, q - 1) = 0.0;
  --q;
  for (int j = k; j < q; ++j) {
    double cc = Rij(j, j), ss = Rij(j + 1, j);
    const double h = std::sqrt(cc * cc + ss * ss);
    if (h == 0.0) continue;
    cc /= h;
    ss /= h;
    Rij(j + 1, j) = 0.0;
    if (cc < 0.0) {
      Rij(j, j) = -h;
      cc = -cc;
      ss = -ss;
    } else {
      Rij(j, j) = h;
    }
    const double xny = ss / (1.0 + cc);
    for (int c = j + 1; c < q; ++c) {
      const double t1 = Rij(j, c), t2 = Rij(j + 1, c);
      Rij(j, c) = t1 * cc + t2 * ss;
      Rij(j + 1, c) = xny * (t1 + Rij(j, c)) - t2;
    }
    double* __restrict J0 = Jc(j);
    double* __restrict J1 = Jc(j + 1);
    for (int row = 0; row < n; ++row) {
      const double t1 = J0[row], t2 = J1[row];
      J0[row] = t1 * cc + t2 * ss;
      J1[row] = xny * (J0[row] + t1) - t2;
    }
    const double t1 = d[j], t2 = d[j + 1];
    d[j] = t1 * cc + t2 * ss;
    d[j + 1] = xny * (d[j] + t1) - t2;
  }
}

// The minimiser of the QP restricted to the active constraints held with equality, and its multipliers:
// v = R^-T (b_A - N' x0),  x = x0 + J1 v,  u = R^-1 v.
void Solver::Impl::subspaceSolve() {
  for (int k = 0; k < q; ++k) {
    const double b = normal(act[k], side[k], np.data());
    double s = b;
    for (int i = 0; i < n; ++i) s -= np[i] * x0[i];
    for (int i = 0; i < k; ++i) s -= Rij(i, k) * r[i];
    r[k] = s / Rij(k, k);
  }
  for (int i = 0; i < n; ++i) x[i] = x0[i];
  for (int k = 0; k < q; ++k) {
    const double* Jk = Jc(k);
    const double v = r[k];
    for (int i = 0; i < n; ++i) x[i] += Jk[i] * v;
  }
  for (int k = q - 1; k >= 0; --k) {
    double s = r[k];
    for (int c = k + 1; c < q; ++c) s -= Rij(k, c) * u[c];
    u[k] = s / Rij(k, k);
  }
  u[q] = 0.0;
}

// cx = C x, column by column (contiguous, vectorises).
void Solver::Impl::rowProducts() {
  double* __restrict v = cx.data();
  const double* __restrict xv = x.data();
  const double* __restrict C = Cm;
  const Eigen::Index ldc = m;
  int k = 0;
  if (n >= 2) {  // two columns per sweep: half the passes over v
    const double x0v = xv[0], x1v = xv[1];
    for (int i = 0; i < m; ++i) v[i] = C[i] * x0v + C[i + ldc] * x1v;
    k = 2;
  } else {
    const double x0v = xv[0];
    for (int i = 0; i < m; ++i) v[i] = C[i] * x0v;
    k = 1;
  }
  for (; k + 1 < n; k += 2) {
    const double* __restrict c0 = C + k * ldc;
    const double* __restrict c1 = c0 + ldc;
    const double xa = xv[k], xb = xv[k + 1];
    for (int i = 0; i < m; ++i) v[i] += c0[i] * xa + c1[i] * xb;
  }
  if (k < n) {
    const double* __restrict c0 = C + k * ldc;
    const double xa = xv[k];
    for (int i = 0; i < m; ++i) v[i] += c0[i] * xa;
  }
}

// Most violated inactive constraint (largest violation / ||normal||); false if none exceeds the tolerance.
bool Solver::Impl::mostViolated(int& id_out, int& s_out, double& slack_out) {
  rowProducts();
  double best = 0.0;
  int best_id = -1;
  bool best_lower = true;
  const double* __restrict lov = lo.data();
  const double* __restrict hiv = hi.data();
  const double* __restrict tl = tol_lo.data();
  const double* __restrict th = tol_hi.data();
  const double* __restrict isc = inv_scale.data();
  const int* __restrict st = state.data();
  // Violations of the two sides of constraint id at value v (at most one is positive since lo <= hi; an
  // infinite side gives -inf); keeps the largest violation / ||normal|| above its threshold.
  auto consider = [&](int id, double v) {
    double e = lov[id] - v, t = tl[id];
    bool lower = true;
    if (v - hiv[id] > e) {
      e = v - hiv[id];
      t = th[id];
      lower = false;
    }
    if (!(e > t) || st[id] != kInactive) return;
    const double measure = e * isc[id];
    if (measure > best) {
      best = measure;
      best_id = id;
      best_lower = lower;
    }
  };
  const double* __restrict v = cx.data();
  for (int i = 0; i < m; ++i) consider(p + i, v[i]);
  if (has_bounds) {
    const double* __restrict xv = x.data();
    for (int k = 0; k < n; ++k) consider(p + m + k, xv[k]);
  }
  if (best_id < 0) return false;
  id_out = best_id;
  s_out = best_lower ? 1 : -1;
  const double val = best_id < p + m ? v[best_id - p] : x[best_id - p - m];
  slack_out = best_lower ? val - lov[best_id] : hiv[best_id] - val;
  return true;
}

// Farkas certificate for the violated constraint (id, s) whose normal is N r with r_k <= 0 on inequalities:
// lambda = 1 on (id, s), -r_k on the active set; sum lambda n = 0 and sum lambda b > 0. Stored as [y; z; w]
// with the Result sign convention (multiplier = -side * lambda).
void Solver::Impl::certificate(int id, int s) {
  const int nc = p + m + n;
  for (int k = 0; k < nc; ++k) res.certificate[k] = 0.0;
  res.certificate[id] = -s * 1.0;
  for (int k = 0; k < q; ++k) res.certificate[act[k]] += side[k] * r[k];
}

// Equality phase check: every equality skipped as dependent must hold at the equality-constrained minimiser.
// Returns the index of an inconsistent one (and leaves r = R^-1 J1' a for its certificate), else -1.
int Solver::Impl::dependentEquality(const Problem& P, double tol) {
  subspaceSolve();
  for (int t = 0; t < static_cast<int>(dep_eq.size()); ++t) {
    const int j = dep_eq[t];
    if (j < 0) break;
    const double* a = At.data() + j * n;
    double v = 0.0;
    for (int k = 0; k < n; ++k) v += a[k] * x[k];
    const double res_j = v - lo[j];
    if (std::abs(res_j) <= tol * (scale[j] + std::abs(lo[j]))) continue;
    const int s = res_j > 0 ? -1 : 1;  // the side that x violates: s a'x >= s b fails
    computeD(j, s);
    for (int k = q - 1; k >= 0; --k) {
      double acc = d[k];
      for (int c = k + 1; c < q; ++c) acc -= Rij(k, c) * r[c];
      r[k] = acc / Rij(k, k);
    }
    return (j << 1) | (s > 0 ? 0 : 1);
  }
  return -1;
}

// Fills the multipliers, the active set and the residuals recomputed from the raw data.
void Solver::Impl::finish(const Problem& P, Status status) {
  res.status = status;
  res.message = "";
  for (int k = 0; k < n; ++k) res.x[k] = x[k];
  res.y.setZero();
  res.z.setZero();
  res.w.setZero();
  res.active_set.clear();
  for (int k = 0; k < q; ++k) {
    const int id = act[k];
    const double t = id >= p ? std::max(u[k], 0.0) : u[k];
    const double mult = -side[k] * t;
    if (id < p) {
      res.y[id] = mult;
    } else if (id < p + m) {
      res.z[id - p] = mult;
      res.active_set.push_back(id - p);
    } else {
      res.w[id - p - m] = mult;
      res.active_set.push_back(id - p);
    }
  }
  // Residuals and objective.
  const double* H = P.H.data();
  double* hx = tmp.data();
  for (int i = 0; i < n; ++i) hx[i] = 0.0;
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    for (int i = 0; i < n; ++i) hx[i] += H[i + j * n] * xj;
  }
  double obj = 0.0, dual = 0.0;
  for (int i = 0; i < n; ++i) obj += x[i] * (0.5 * hx[i] + P.g[i]);
  // Stationarity H x + g + A'y + C'z + w; z is zero off the active set, so only active rows contribute.
  double* st = np.data();
  for (int i = 0; i < n; ++i) st[i] = hx[i] + P.g[i] + res.w[i];
  for (int j = 0; j < p; ++j) {
    const double* a = At.data() + j * n;
    const double yj = res.y[j];
    for (int i = 0; i < n; ++i) st[i] += a[i] * yj;
  }
  for (int k = 0; k < q; ++k) {
    const int i_row = act[k] - p;
    if (i_row < 0 || i_row >= m) continue;
    const double zi = res.z[i_row];
    const double* c = Cm + i_row;
    for (int i = 0; i < n; ++i) st[i] += c[static_cast<Eigen::Index>(i) * m] * zi;
  }
  for (int i = 0; i < n; ++i) dual = std::max(dual, std::abs(st[i]));
  double primal = 0.0;
  for (int j = 0; j < p; ++j) {
    const double* a = At.data() + j * n;
    double v = 0.0;
    for (int k = 0; k < n; ++k) v += a[k] * x[k];
    primal = std::max(primal, std::abs(v - lo[j]));
  }
  rowProducts();
  for (int i = 0; i < m; ++i) primal = std::max({primal, lo[p + i] - cx[i], cx[i] - hi[p + i]});
  const int nb = has_bounds ? n : 0;
  for (int k = 0; k < nb; ++k) primal = std::max({primal, lo[p + m + k] - x[k], x[k] - hi[p + m + k]});
  res.objective = obj;
  res.primal_residual = primal;
  res.dual_residual = dual;
}

Solver::Solver() : impl_(new Impl) {}
Solver::~Solver() { delete impl_; }
Solver::Solver(Solver&& o) noexcept : impl_(std::exchange(o.impl_, nullptr)) {}
Solver& Solver::operator=(Solver&& o) noexcept {
  std::swap(impl_, o.impl_);
  return *this;
}

void Solver::setup(int n, int p, int m, bool bounds) { impl_->allocate(n, p, m, bounds); }

const Result& Solver::result() const { return impl_->res; }

const Result& Solver::solve(const Problem& P, const Settings& S) {
  Impl& w = *impl_;
  Result& res = w.res;
  res.iterations = 0;
  res.active_set.clear();
  if (const char* msg = validate(P)) {
    res.status = Status::InvalidInput;
    res.message = msg;
    w.last_n = -1;
    return res;
  }
  const int n = P.n(), p = P.p(), m = P.m();
  const bool has_bounds = P.lb.size() > 0 || P.ub.size() > 0;
  if (n > w.nmax || p > w.pmax || m > w.mmax || (has_bounds && !w.bounds))
    w.allocate(std::max(n, w.nmax), std::max(p, w.pmax), std::max(m, w.mmax), has_bounds || w.bounds);
  const bool same = n == w.last_n && p == w.last_p && m == w.last_m && has_bounds == w.last_bounds;
  const bool warm = S.warm_start && same;
  const int n_warm = warm ? static_cast<int>(std::count_if(w.warm.begin(), w.warm.end(), [](int v) { return v >= 0; }))
                          : 0;
  w.n = n;
  w.p = p;
  w.m = m;
  w.has_bounds = has_bounds;
  w.last_n = -1;  // invalid until this solve succeeds
  if (res.x.size() != n) res.x.setZero(n);
  if (res.y.size() != p) res.y.setZero(p);
  if (res.z.size() != m) res.z.setZero(m);
  if (res.w.size() != n) res.w.setZero(n);
  if (res.certificate.size() != p + m + n) res.certificate.setZero(p + m + n);

  if (const char* msg = w.factorize(P, S.zero_tol)) {
    res.status = Status::NonConvex;
    res.message = msg;
    return res;
  }
  w.loadData(P, S.feasibility_tol);
  w.q = 0;
  for (int k = 0; k <= n; ++k) w.u[k] = 0.0;

  // Equalities first; a dependent one must be consistent with the others.
  int ndep = 0;
  for (int j = 0; j < p; ++j) {
    w.computeD(j, 1);
    if (w.addToFactor(S.dependency_tol)) {
      w.act[w.q - 1] = j;
      w.side[w.q - 1] = 1;
      w.state[j] = 1;
    } else {
      w.dep_eq[ndep++] = j;
    }
  }
  if (ndep > 0) {
    if (ndep < p) w.dep_eq[ndep] = -1;
    const int bad = w.dependentEquality(P, S.feasibility_tol);
    if (bad >= 0) {
      w.certificate(bad >> 1, (bad & 1) ? -1 : 1);
      w.finish(P, Status::PrimalInfeasible);
      return res;
    }
  }
  const int q_eq = w.q;

  // Warm start: re-add the previous active inequalities, then drop those with negative multipliers.
  for (int t = 0; t < n_warm; ++t) {
    const int id = w.warm[t], s = w.warm_side[t];
    if (w.state[id] != kInactive || w.q >= n || !std::isfinite(w.bound(id, s))) continue;
    w.computeD(id, s);
    if (!w.addToFactor(S.dependency_tol)) continue;
    w.act[w.q - 1] = id;
    w.side[w.q - 1] = s;
    w.state[id] = s;
  }
  for (;;) {
    w.subspaceSolve();
    int worst = -1;
    double worst_u = 0.0;
    for (int k = q_eq; k < w.q; ++k)
      if (w.u[k] < worst_u) {
        worst_u = w.u[k];
        worst = k;
      }
    if (worst < 0) break;
    w.dropFromFactor(worst);
  }

  // Main loop (GI steps 1-3).
  Status status = Status::Solved;
  double* x = w.x.data();
  double* u = w.u.data();
  double* r = w.r.data();
  double* z = w.zdir.data();
  double* d = w.d.data();
  int id = 0, s = 1;
  double slack = 0.0;
  while (w.mostViolated(id, s, slack)) {
    u[w.q] = 0.0;
    w.computeD(id, s);  // d = J' n; kept current through drops by dropFromFactor
    bool added = false;
    while (!added) {
      if (res.iterations >= S.max_iterations) {
        status = Status::MaxIterations;
        break;
      }
      ++res.iterations;
      const int q = w.q;
      // Primal direction z = J2 d2 and dual direction r = R^-1 d1.
      double dn2 = 0.0, zn = 0.0;
      for (int k = 0; k < q; ++k) dn2 += d[k] * d[k];
      for (int k = q; k < n; ++k) zn += d[k] * d[k];
      dn2 += zn;
      {
        double* __restrict zz = z;
        for (int i = 0; i < n; ++i) zz[i] = 0.0;
        for (int k = q; k < n; ++k) {
          const double* __restrict Jk = w.Jc(k);
          const double dk = d[k];
          for (int i = 0; i < n; ++i) zz[i] += Jk[i] * dk;
        }
      }
      // Column-oriented back substitution (contiguous columns of R).
      for (int k = 0; k < q; ++k) r[k] = d[k];
      for (int c = q - 1; c >= 0; --c) {
        const double* __restrict Rc = w.R.data() + static_cast<Eigen::Index>(c) * w.ld;
        const double rc = r[c] /= Rc[c];
        for (int i = 0; i < c; ++i) r[i] -= Rc[i] * rc;
      }
      // Step lengths: t1 keeps the active inequality multipliers >= 0, t2 makes the new constraint active.
      double t1 = kInf;
      int drop = -1;
      for (int k = q_eq; k < q; ++k)
        if (r[k] > 0.0 && u[k] / r[k] < t1) {
          t1 = u[k] / r[k];
          drop = k;
        }
      const bool dependent = zn <= S.dependency_tol * S.dependency_tol * dn2;
      const double t2 = dependent ? kInf : -slack / zn;
      const double t = std::min(t1, t2);
      if (t == kInf) {
        w.certificate(id, s);
        status = Status::PrimalInfeasible;
        break;
      }
      for (int k = 0; k < q; ++k) u[k] -= t * r[k];
      u[q] += t;
      if (!dependent)
        for (int i = 0; i < n; ++i) x[i] += t * z[i];
      if (t2 <= t1) {
        // Full step: constraint (id, s) joins the active set.
        if (w.addToFactor(S.dependency_tol)) {
          w.act[w.q - 1] = id;
          w.side[w.q - 1] = s;
          w.state[id] = s;
        } else {
          w.state[id] = kExcluded;
        }
        added = true;
      } else {
        // Partial step: a blocking inequality leaves; the new constraint is still violated.
        w.dropFromFactor(drop);
        const double b = w.bound(id, s);
        double v = 0.0;
        for (int i = 0; i < n; ++i) v += w.np[i] * x[i];
        slack = v - b;
      }
    }
    if (status != Status::Solved) break;
  }
  if (status == Status::Solved) w.subspaceSolve();  // removes the drift of the incremental updates
  w.finish(P, status);
  if (status == Status::Solved) {
    int k = 0;
    for (int a = q_eq; a < w.q; ++a, ++k) {
      w.warm[k] = w.act[a];
      w.warm_side[k] = w.side[a];
    }
    for (; k < static_cast<int>(w.warm.size()); ++k) w.warm[k] = -1;
    w.last_n = n;
    w.last_p = p;
    w.last_m = m;
    w.last_bounds = has_bounds;
  }
  return res;
}

Result solve(const Problem& problem, const Settings& settings) {
  Solver solver;
  solver.setup(problem.n(), problem.p(), problem.m(), problem.lb.size() > 0 || problem.ub.size() > 0);
  return solver.solve(problem, settings);
}

}  // namespace rcbf::qp

// The Goldfarb-Idnani engine of rcbf::qp::Solver (the method: solver.cpp). Included twice by solver.cpp, into
// rcbf::qp::generic and, compiled for AVX2 + FMA, into rcbf::qp::avx2: everything here exists once per
// instruction set.
namespace {
constexpr int kInactive = 0;
constexpr int kExcluded = 2;  // dependent, no blocking multiplier, but satisfied at the refreshed iterate

// Four doubles: one register in the AVX2 + FMA build (a GCC vector type), two SSE2 registers in the generic one (a
// pair of two-double vector types: GCC lowers a 32-byte vector type without AVX through the stack, which made the
// generic build 10-30 % slower, measured). Loads and stores go through memcpy, so no alignment is assumed (the
// workspace is 64-byte aligned and its padded columns start on multiples of four, so they do not straddle cache
// lines). Lane l of an accumulator is the partial sum s_l of a four-way unrolled scalar loop.
#if RCBF_QP_ENGINE_NATIVE_V4
typedef double V4 __attribute__((vector_size(32)));
[[gnu::always_inline]] inline V4 ld4(const double* p) {
  V4 r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
[[gnu::always_inline]] inline void st4(double* p, V4 x) { std::memcpy(p, &x, sizeof x); }
#else
typedef double V2 __attribute__((vector_size(16)));
struct V4 {
  V2 lo, hi;
  double operator[](int i) const { return i < 2 ? lo[i] : hi[i - 2]; }
};
[[gnu::always_inline]] inline V4 operator+(V4 x, V4 y) { return {x.lo + y.lo, x.hi + y.hi}; }
[[gnu::always_inline]] inline V4 operator-(V4 x, V4 y) { return {x.lo - y.lo, x.hi - y.hi}; }
[[gnu::always_inline]] inline V4 operator*(V4 x, V4 y) { return {x.lo * y.lo, x.hi * y.hi}; }
[[gnu::always_inline]] inline V4 operator*(V4 x, double a) { return {x.lo * a, x.hi * a}; }
[[gnu::always_inline]] inline V4 operator*(double a, V4 x) { return {a * x.lo, a * x.hi}; }
[[gnu::always_inline]] inline V4& operator+=(V4& x, V4 y) { return x = x + y; }
// One copy per half: a copy of the whole struct went through the stack.
[[gnu::always_inline]] inline V4 ld4(const double* p) {
  V4 r;
  std::memcpy(&r.lo, p, sizeof r.lo);
  std::memcpy(&r.hi, p + 2, sizeof r.hi);
  return r;
}
[[gnu::always_inline]] inline void st4(double* p, V4 x) {
  std::memcpy(p, &x.lo, sizeof x.lo);
  std::memcpy(p + 2, &x.hi, sizeof x.hi);
}
#endif
[[gnu::always_inline]] inline double hsum(V4 s) { return (s[0] + s[2]) + (s[1] + s[3]); }

// y = A x for a column-major rows x cols matrix A with leading dimension lda; up to four columns per sweep.
void matVec(const double* __restrict A, int rows, Eigen::Index lda, int cols, const double* __restrict x,
            double* __restrict y) {
  for (int i = 0; i < rows; ++i) y[i] = 0.0;
  int k = 0;
  for (; k + 3 < cols; k += 4) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double* __restrict c2 = c1 + lda;
    const double* __restrict c3 = c2 + lda;
    const double xa = x[k], xb = x[k + 1], xc = x[k + 2], xd = x[k + 3];
    for (int i = 0; i < rows; ++i) y[i] += (c0[i] * xa + c1[i] * xb) + (c2[i] * xc + c3[i] * xd);
  }
  if (k + 1 < cols) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double xa = x[k], xb = x[k + 1];
    for (int i = 0; i < rows; ++i) y[i] += c0[i] * xa + c1[i] * xb;
    k += 2;
  }
  if (k < cols) {
    const double* __restrict c0 = A + k * lda;
    const double xa = x[k];
    for (int i = 0; i < rows; ++i) y[i] += c0[i] * xa;
  }
}

// matVec for rows a multiple of 4 (and the columns' starts a multiple of 4 apart): whole blocks of four rows,
// no remainder loops.
void matVec4(const double* __restrict A, int rows, Eigen::Index lda, int cols, const double* __restrict x,
             double* __restrict y) {
  for (int i = 0; i < rows; ++i) y[i] = 0.0;
  int k = 0;
  for (; k + 3 < cols; k += 4) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double* __restrict c2 = c1 + lda;
    const double* __restrict c3 = c2 + lda;
    const double xa = x[k], xb = x[k + 1], xc = x[k + 2], xd = x[k + 3];
    for (int i = 0; i < rows; i += 4)
      st4(y + i, ld4(y + i) + ((ld4(c0 + i) * xa + ld4(c1 + i) * xb) + (ld4(c2 + i) * xc + ld4(c3 + i) * xd)));
  }
  for (; k + 1 < cols; k += 2) {
    const double* __restrict c0 = A + k * lda;
    const double* __restrict c1 = c0 + lda;
    const double xa = x[k], xb = x[k + 1];
    for (int i = 0; i < rows; i += 4) st4(y + i, ld4(y + i) + (ld4(c0 + i) * xa + ld4(c1 + i) * xb));
  }
  if (k < cols) {
    const double* __restrict c0 = A + k * lda;
    const double xa = x[k];
    for (int i = 0; i < rows; i += 4) st4(y + i, ld4(y + i) + ld4(c0 + i) * xa);
  }
}

// Dot products keep four independent partial sums (the compiler may not reassociate one running sum).
// Padded kernels: the v-space vectors (Q's columns, m, mp, v) have nn = n rounded up to a multiple of 4 entries,
// zero beyond n, so these loops need no remainder handling (four lanes per step, two SSE2 operations).
inline double dotP(const double* __restrict a, const double* __restrict b, int nn) {
  V4 s = {};
  for (int i = 0; i < nn; i += 4) s += ld4(a + i) * ld4(b + i);
  return hsum(s);
}

// a'b for unpadded vectors (four partial sums and a remainder).
inline double dot(const double* __restrict a, const double* __restrict b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 3 < n; i += 4) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
    s2 += a[i + 2] * b[i + 2];
    s3 += a[i + 3] * b[i + 3];
  }
  for (; i < n; ++i) s0 += a[i] * b[i];
  return (s0 + s2) + (s1 + s3);
}

// y += a x (padded).
inline void axpyP(double* __restrict y, double a, const double* __restrict x, int nn) {
  for (int i = 0; i < nn; i += 4) st4(y + i, ld4(y + i) + a * ld4(x + i));
}

// c_k = Q_k'a for k < q (columns of Q with leading dimension ld), two columns per sweep over a.
void dotColumns(const double* __restrict Q, Eigen::Index ld, int nn, int q, const double* __restrict a,
                double* __restrict c) {
  int k = 0;
  for (; k + 1 < q; k += 2) {
    const double* __restrict q0 = Q + k * ld;
    const double* __restrict q1 = q0 + ld;
    V4 s = {}, t = {};
    for (int i = 0; i < nn; i += 4) {
      const V4 ai = ld4(a + i);
      s += ld4(q0 + i) * ai;
      t += ld4(q1 + i) * ai;
    }
    c[k] = hsum(s);
    c[k + 1] = hsum(t);
  }
  if (k < q) c[k] = dotP(Q + k * ld, a, nn);
}
}  // namespace

struct Engine final : detail::SolverEngine {
  // Capacity (setup sizes) and the leading dimension of the square workspaces.
  int nmax = 0, pmax = 0, mmax = 0;
  bool bounds = false;
  int ld = 0;
  // Sizes of the current problem; mt = m + (bounds ? n : 0) rows and bounds (the scan), mt4 = mt rounded up to
  // a multiple of 4 (the scan's product runs over whole blocks of four; the padding rows of Mt are zero),
  // p4 = p rounded up to a multiple of 4 (the equality rows of Mt, zero-padded), ldm = p4 + mt4: every column of
  // Mt and its scan block start on a multiple of four entries.
  int n = 0, p = 0, m = 0, mt = 0, mt4 = 0, p4 = 0, ldm = 0;
  int nn = 0;                   // n rounded up to a multiple of 4: length of the padded v-space vectors
  bool has_bounds = false;
  bool diagonal = false;        // H diagonal: L = diag(sqrt(H_ii)), no Cholesky
  // The workspace arrays are 64-byte aligned (detail::AlignedArray, solver.cpp).
  using Array = detail::AlignedArray;
  Array L;                      // ld x ld: Cholesky factor of H (lower triangle)
  Array dinv;                   // n: 1 / L_jj
  // ldm x n column-major: the v-space normals [A; C; I] L^-T, equality j in row j, row or bound i (id p + i) in
  // row p4 + i; the rows p..p4-1 and the scan block's rows p4 + mt..ldm-1 are zero.
  Array Mt;
  Array Q;                      // ld x ld: columns 0..q-1 orthonormal basis of the active v-space normals
  Array R;                      // ld x ld: upper triangular, M_A = Q1 R
  // n + 1: 1 / R_kk, exact reciprocals of R's diagonal for the back substitutions of the final recomputation and
  // the refinement (multiplications: a division's latency is ~4x). Ri's diagonal holds the same values only up to
  // the round-off its reflections accumulate, so it does not replace this.
  Array rinv;
  // ld x ld: R^-1, upper triangular, zero outside the leading q x q block, updated with R. The dual direction
  // R^-1 d is then a matrix-vector product (independent, vectorised operations) instead of a back substitution
  // (a chain of dependent ones).
  Array Ri;
  Array At;                     // n x p: equality normals as contiguous columns
  const double* Cm = nullptr;   // the problem's C (m x n, column-major), read in place
  Array lo, hi;                 // p + m + n: raw bounds per constraint id (equalities: lo = hi = b)
  Array slo, shi;               // p + m + n: v-space bounds lo - n'x0, hi - n'x0
  // m + n: the scan's thresholds slo - tol_lo, shi + tol_hi of the rows and bounds; -inf / +inf while active.
  Array elo, ehi;
  Array scale;                  // p + m + n: ||normal|| (x space) per constraint id
  Array tol_lo, tol_hi, inv_scale;  // p + m + n: violation thresholds per side, 1 / ||normal||
  Array x0, x, v, mq, mp, d, r, u, tmp, sv;
  double dn2 = 0.0, zn = 0.0;   // candidate: ||m||^2 and ||m_perp||^2
  std::vector<int> state;       // p + m + n: kInactive, +1 lower / -1 upper side active, kExcluded
  std::vector<int> act, side;   // active constraint ids and sides, in factor order (size <= n)
  std::vector<int> dep_eq;      // equalities found dependent on the earlier ones
  std::vector<int> warm, warm_side;  // previous solution's inequality active set
  int q = 0;                    // number of active constraints
  int last_n = -1, last_p = -1, last_m = -1;
  bool last_bounds = false;
  Result res;

  double* Qc(int k) { return Q.data() + static_cast<Eigen::Index>(k) * ld; }
  double* Rc(int k) { return R.data() + static_cast<Eigen::Index>(k) * ld; }
  double& Rij(int i, int j) { return R.data()[i + static_cast<Eigen::Index>(j) * ld]; }

  void setup(int n_, int p_, int m_, bool bounds_) override { allocate(n_, p_, m_, bounds_); }
  const Result& solve(const Problem& P, const Settings& S) override;
  const Result& result() const override { return res; }
  Kernel kernel() const override { return kEngineKernel; }

  void allocate(int n_, int p_, int m_, bool bounds_);
  const char* factorize(const Problem& P, double zero_tol);
  void loadData(const Problem& P, double tol);
  // v-space right-hand side of constraint (id, side s).
  double bound(int id, int s) const { return s > 0 ? slo[id] : -shi[id]; }
  void lsolve(double* v) const;
  void ltsolve(double* v) const;
  void prepare(int id, int s);
  void project(const double* a, const double* c);
  void direction();
  bool dependent(double dependency_tol) const { return q >= n || zn <= dependency_tol * dependency_tol * dn2; }
  void append(bool r_current);
  double* Ric(int k) { return Ri.data() + static_cast<Eigen::Index>(k) * ld; }
  // Marks constraint id active on side s (rows and bounds leave the scan) / inactive again.
  void activate(int id, int s) {
    state[id] = s;
    if (id >= p) elo[id - p] = -kInf, ehi[id - p] = kInf;
  }
  void exclude(int id) {
    state[id] = kExcluded;
    elo[id - p] = -kInf, ehi[id - p] = kInf;
  }
  void deactivate(int id) {
    state[id] = kInactive;
    if (id >= p) elo[id - p] = slo[id] - tol_lo[id], ehi[id - p] = shi[id] + tol_hi[id];
  }
  void dropFromFactor(int k, bool candidate);
  void subspaceSolve(double uc = 0.0);
  void primal();
  void refine(const Problem& P);
  // n'x - b of constraint (id, s) from the raw data at x.
  double rawSlack(int id, int s) const {
    double nx = 0.0;
    if (id < p) {
      for (int i = 0; i < n; ++i) nx += At.data()[static_cast<Eigen::Index>(id) * n + i] * x[i];
    } else if (id < p + m) {
      for (int i = 0; i < n; ++i) nx += Cm[(id - p) + static_cast<Eigen::Index>(i) * m] * x[i];
    } else {
      nx = x[id - p - m];
    }
    return s > 0 ? nx - lo[id] : hi[id] - nx;
  }
  int dependentEquality(double tol);
  void certificate(int id, int s);
  bool mostViolated(int& id, int& s, double& slack);
  void finish(const Problem& P, Status status);
};

void Engine::allocate(int n_, int p_, int m_, bool bounds_) {
  nmax = std::max(n_, 1);
  pmax = std::max(p_, 0);
  mmax = std::max(m_, 0);
  bounds = bounds_;
  ld = (nmax + 3) & ~3;
  L.setZero(ld, ld);
  dinv.resize(nmax);
  Mt.resize(static_cast<Eigen::Index>(pmax + 3 + mmax + nmax + 3) * nmax);
  Q.setZero(ld, ld);
  R.setZero(ld, ld);
  rinv.setZero(nmax + 1);
  Ri.setZero(ld, ld);
  q = 0;
  At.resize(nmax, pmax);
  const int nc = pmax + mmax + nmax;
  lo.resize(nc);
  hi.resize(nc);
  slo.resize(nc);
  shi.resize(nc);
  elo.resize(mmax + nmax);
  ehi.resize(mmax + nmax);
  scale.resize(nc);
  tol_lo.resize(nc);
  tol_hi.resize(nc);
  inv_scale.resize(nc);
  sv.resize(mmax + nmax + 3);
  x0.resize(nmax);
  x.resize(nmax);
  v.setZero(ld);
  mq.setZero(ld);
  mp.setZero(ld);
  d.setZero(nmax + 1);
  r.setZero(ld);  // R^-1 d is written up to q rounded up to 4
  u.resize(nmax + 1);
  tmp.resize(std::max({nc, mmax + nmax, ld}));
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

// H = L L' (lower triangle of H) and x0 = -H^-1 g. A diagonal H skips the Cholesky (the controllers' QPs are dense:
// none of the 12 352 recorded walking QPs has a diagonal H).
const char* Engine::factorize(const Problem& P, double zero_tol) {
  const double* H = P.H.data();
  double* Lm = L.data();
  double hmax = 0.0;
  for (int i = 0; i < n; ++i) hmax = std::max(hmax, std::abs(H[i + i * n]));
  const double pivot_min = zero_tol * std::max(hmax, 1e-300);
  diagonal = true;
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
      dinv[j] = 1.0 / std::sqrt(h);
      x0[j] = -P.g[j] / h;
    }
    return nullptr;
  }
  for (int j = 0; j < n; ++j) {
    double* Lj = Lm + j * ld;
    for (int i = j; i < n; ++i) Lj[i] = H[i + j * n];
    int k = 0;
    for (; k + 1 < j; k += 2) {  // two previous columns per sweep over column j
      const double* __restrict L0 = Lm + k * ld;
      const double* __restrict L1 = L0 + ld;
      const double f0 = L0[j], f1 = L1[j];
      for (int i = j; i < n; ++i) Lj[i] -= f0 * L0[i] + f1 * L1[i];
    }
    if (k < j) {
      const double* __restrict L0 = Lm + k * ld;
      const double f0 = L0[j];
      for (int i = j; i < n; ++i) Lj[i] -= f0 * L0[i];
    }
    if (!(Lj[j] > pivot_min)) return "H: not positive definite (Cholesky pivot <= zero_tol * max|H_ii|)";
    const double s = std::sqrt(Lj[j]);
    Lj[j] = s;
    const double inv = 1.0 / s;
    dinv[j] = inv;
    for (int i = j + 1; i < n; ++i) Lj[i] *= inv;
  }
  for (int i = 0; i < n; ++i) x0[i] = -P.g[i];
  lsolve(x0.data());
  ltsolve(x0.data());
  return nullptr;
}

// v <- L^-1 v (forward substitution, column by column).
void Engine::lsolve(double* __restrict w) const {
  const double* __restrict di = dinv.data();
  if (diagonal) {
    for (int i = 0; i < n; ++i) w[i] *= di[i];
    return;
  }
  for (int k = 0; k < n; ++k) {
    const double* __restrict Lk = L.data() + static_cast<Eigen::Index>(k) * ld;
    const double wk = w[k] *= di[k];
    for (int i = k + 1; i < n; ++i) w[i] -= Lk[i] * wk;
  }
}

// v <- L^-T v (back substitution with the columns of L).
void Engine::ltsolve(double* __restrict w) const {
  const double* __restrict di = dinv.data();
  if (diagonal) {
    for (int i = 0; i < n; ++i) w[i] *= di[i];
    return;
  }
  for (int j = n - 1; j >= 0; --j) {
    const double* __restrict Lj = L.data() + static_cast<Eigen::Index>(j) * ld;
    double s = w[j];
    for (int k = j + 1; k < n; ++k) s -= Lj[k] * w[k];
    w[j] = s * di[j];
  }
}

// Equality normals into contiguous columns, raw and v-space bounds into tables indexed by id, the violation
// thresholds tol * (||n|| + |bound|) of both sides and 1 / ||n||, and Mt = [A; C; I] L^-T (Mt L' = [A; C; I],
// solved column by column: contiguous axpys of length ldm).
void Engine::loadData(const Problem& P, double tol) {
  const double* A = P.A.data();
  const double* C = P.C.data();
  for (int j = 0; j < p; ++j) {
    double* a = At.data() + j * n;
    for (int k = 0; k < n; ++k) a[k] = A[j + k * p];
    lo[j] = hi[j] = P.b[j];
    slo[j] = shi[j] = P.b[j] - dot(a, x0.data(), n);
    scale[j] = std::sqrt(dot(a, a, n));
  }
  Cm = C;
  const int nb = has_bounds ? n : 0;
  mt = m + nb;
  mt4 = (mt + 3) & ~3;
  p4 = (p + 3) & ~3;
  ldm = p4 + mt4;
  double* __restrict Mv = Mt.data();
  double* __restrict sc = scale.data() + p;
  for (int i = 0; i < m; ++i) sc[i] = 0.0;
  for (int k = 0; k < n; ++k) {  // copy [A; C; I] column by column; row norms of C on the way
    double* __restrict col = Mv + static_cast<Eigen::Index>(k) * ldm;
    const double* __restrict ak = A + static_cast<Eigen::Index>(k) * p;
    const double* __restrict ck = C + static_cast<Eigen::Index>(k) * m;
    for (int i = 0; i < p; ++i) col[i] = ak[i];
    for (int i = p; i < p4; ++i) col[i] = 0.0;
    for (int i = 0; i < m; ++i) {
      col[p4 + i] = ck[i];
      sc[i] += ck[i] * ck[i];
    }
    for (int j = 0; j < mt4 - m; ++j) col[p4 + m + j] = 0.0;  // bounds and padding
    if (nb) col[p4 + m + k] = 1.0;
  }
  if (diagonal) {
    for (int k = 0; k < n; ++k) {
      double* __restrict col = Mv + static_cast<Eigen::Index>(k) * ldm;
      const double f = dinv[k];
      for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) * f);
    }
  } else {
    const double* Lm = L.data();
    for (int k = 0; k < n; ++k) {  // column k of Mt L' = [A; C; I]: col_k = (B_k - sum_j<k L_kj col_j) / L_kk
      double* __restrict col = Mv + static_cast<Eigen::Index>(k) * ldm;
      int j = 0;
      for (; j + 3 < k; j += 4) {
        const double* Lr = Lm + k;
        const double f0 = Lr[j * ld], f1 = Lr[(j + 1) * ld], f2 = Lr[(j + 2) * ld], f3 = Lr[(j + 3) * ld];
        const double* __restrict c0 = Mv + static_cast<Eigen::Index>(j) * ldm;
        const double* __restrict c1 = c0 + ldm;
        const double* __restrict c2 = c1 + ldm;
        const double* __restrict c3 = c2 + ldm;
        for (int i = 0; i < ldm; i += 4)
          st4(col + i, ld4(col + i) - ((f0 * ld4(c0 + i) + f1 * ld4(c1 + i)) + (f2 * ld4(c2 + i) + f3 * ld4(c3 + i))));
      }
      for (; j + 1 < k; j += 2) {
        const double f0 = Lm[k + static_cast<Eigen::Index>(j) * ld], f1 = Lm[k + static_cast<Eigen::Index>(j + 1) * ld];
        const double* __restrict c0 = Mv + static_cast<Eigen::Index>(j) * ldm;
        const double* __restrict c1 = c0 + ldm;
        for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) - (f0 * ld4(c0 + i) + f1 * ld4(c1 + i)));
      }
      if (j < k) {
        const double f0 = Lm[k + static_cast<Eigen::Index>(j) * ld];
        const double* __restrict c0 = Mv + static_cast<Eigen::Index>(j) * ldm;
        for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) - f0 * ld4(c0 + i));
      }
      const double f = dinv[k];
      for (int i = 0; i < ldm; i += 4) st4(col + i, ld4(col + i) * f);
    }
  }
  double* __restrict cx0 = tmp.data();
  if (m) matVec(C, m, m, n, x0.data(), cx0);
  // Per-constraint tables in plain loops over restrict pointers (vectorised: sqrt and division four at a time).
  double* __restrict lo_ = lo.data();
  double* __restrict hi_ = hi.data();
  double* __restrict slo_ = slo.data();
  double* __restrict shi_ = shi.data();
  const double* __restrict pl = P.l.data();
  const double* __restrict pu = P.u.data();
  for (int i = 0; i < m; ++i) {
    sc[i] = std::sqrt(sc[i]);
    lo_[p + i] = pl[i];
    hi_[p + i] = pu[i];
    slo_[p + i] = pl[i] - cx0[i];
    shi_[p + i] = pu[i] - cx0[i];
  }
  if (nb) {
    const double* __restrict x0_ = x0.data();
    for (int k = 0; k < n; ++k) {
      const int id = p + m + k;
      lo_[id] = P.lb.size() ? P.lb[k] : -kInf;
      hi_[id] = P.ub.size() ? P.ub[k] : kInf;
      slo_[id] = lo_[id] - x0_[k];
      shi_[id] = hi_[id] - x0_[k];
      sc[m + k] = 1.0;
    }
  }
  const int nc = p + mt;
  std::fill(state.begin(), state.begin() + nc, kInactive);
  const double* __restrict scl = scale.data();
  double* __restrict tl = tol_lo.data();
  double* __restrict th = tol_hi.data();
  double* __restrict isc = inv_scale.data();
  for (int id = 0; id < nc; ++id) {
    tl[id] = tol * (scl[id] + std::abs(lo_[id]));
    th[id] = tol * (scl[id] + std::abs(hi_[id]));
    isc[id] = 1.0 / std::max(scl[id], 1e-300);
  }
  double* __restrict el = elo.data();
  double* __restrict eh = ehi.data();
  for (int i = 0; i < mt; ++i) {
    el[i] = slo_[p + i] - tl[p + i];
    eh[i] = shi_[p + i] + th[p + i];
  }
}

// Candidate (id, s): mq = its v-space normal m, dn2 = ||m||^2, d = Q1'm and mp = m - Q1 d (its part outside
// the active span), zn = ||mp||^2. Classical Gram-Schmidt, repeated once when less than 1 % of ||m||^2 lies
// outside the span (cancellation: the first pass leaves mp off orthogonal by ~eps ||m|| / ||mp||).
void Engine::prepare(int id, int s) {
  double* __restrict m_ = mq.data();
  const double* row = Mt.data() + (id < p ? id : p4 + (id - p));
  double s2 = 0.0;
  for (int k = 0; k < n; ++k) {
    m_[k] = s * row[static_cast<Eigen::Index>(k) * ldm];
    s2 += m_[k] * m_[k];
  }
  for (int k = n; k < nn; ++k) m_[k] = 0.0;
  dn2 = s2;
  double* __restrict dv = d.data();
  double* __restrict w = mp.data();
  dotColumns(Q.data(), ld, nn, q, m_, dv);
  if (q >= n) {  // Q1 spans the whole space: m is dependent, mp = 0 (no projection, no re-orthogonalisation)
    for (int i = 0; i < nn; ++i) w[i] = 0.0;
    zn = 0.0;
    return;
  }
  project(m_, dv);
  if (q > 0 && zn <= 1e-2 * dn2) {
    double* __restrict c = r.data();  // scratch: r is recomputed by direction()
    dotColumns(Q.data(), ld, nn, q, w, c);
    project(w, c);
    for (int k = 0; k < q; ++k) dv[k] += c[k];
  }
}

// mp = a - Q1 c and zn = ||mp||^2 (a may alias mp).
void Engine::project(const double* a, const double* c) {
  double* __restrict w = mp.data();
  if (a != w)
    for (int i = 0; i < nn; ++i) w[i] = a[i];
  int k = 0;
  for (; k + 1 < q; k += 2) {
    const double* __restrict Q0 = Qc(k);
    const double* __restrict Q1 = Q0 + ld;
    const double c0 = c[k], c1 = c[k + 1];
    for (int i = 0; i < nn; i += 4) st4(w + i, ld4(w + i) - (ld4(Q0 + i) * c0 + ld4(Q1 + i) * c1));
  }
  if (k < q) axpyP(w, -c[k], Qc(k), nn);
  zn = dotP(w, w, nn);
}

// Dual direction r = R^-1 d (rows up to q rounded up to 4, zero beyond q).
void Engine::direction() { matVec4(Ri.data(), (q + 3) & ~3, ld, q, d.data(), r.data()); }

// The candidate joins the active set: column q of R is [d; ||mp||], column q of Q is mp / ||mp||, and
// R^-1 gains the column [-R^-1 d / h; 1 / h]. r = R^-1 d is computed unless it is current.
void Engine::append(bool r_current) {
  if (!r_current) direction();
  const double h = std::sqrt(zn), inv = 1.0 / h;
  double* Rq = Rc(q);
  for (int i = 0; i < q; ++i) Rq[i] = d[i];
  Rq[q] = h;
  rinv[q] = inv;
  double* Riq = Ric(q);
  for (int i = 0; i < q; ++i) Riq[i] = -r[i] * inv;
  Riq[q] = inv;
  double* Qq = Qc(q);
  for (int i = 0; i < nn; i += 4) st4(Qq + i, ld4(mp.data() + i) * inv);
  ++q;
}

// Removes active constraint k (factor position): shifts R's columns and the multipliers u (including the
// pending multiplier u[q]), then restores R to upper-triangular form with Givens rotations, applied to the
// columns of Q and to d = Q1'm. With a pending candidate, the column rotated out of the span joins its part
// outside the span: mp += d[q] Q_q (exact: Q1 d is unchanged by the rotations).
void Engine::dropFromFactor(int k, bool candidate) {
  deactivate(act[k]);
  for (int i = k; i < q - 1; ++i) {
    act[i] = act[i + 1];
    side[i] = side[i + 1];
    u[i] = u[i + 1];
  }
  // Columns k+1..q-1 of R move left by one: one contiguous block (zeros below the subdiagonal move along).
  if (k < q - 1) std::memmove(Rc(k), Rc(k + 1), sizeof(double) * static_cast<size_t>(q - 1 - k) * ld);
  // R_new = G (R without column k) with the reflections G_j below, so R_new^-1 = (R^-1 without row k) G_k G_k+1 ...
  // without its last column: row k of R^-1 leaves (columns k+1.. move up by one row), the same reflections act on
  // its columns j, j+1, and column q-1 is cleared at the end.
  for (int c = k + 1; c < q; ++c) {
    double* col = Ric(c);
    for (int i = k; i < c; ++i) col[i] = col[i + 1];
    col[c] = 0.0;
  }
  Ric(k)[k] = 0.0;  // column k keeps rows 0..k-1 only
  u[q - 1] = u[q];
  u[q] = 0.0;
  std::memset(Rc(q - 1), 0, sizeof(double) * ld);
  --q;
  for (int j = k; j < q; ++j) {
    double cc = Rij(j, j), ss = Rij(j + 1, j);
    const double h = std::sqrt(cc * cc + ss * ss);
    if (h == 0.0) {
      rinv[j] = kInf;
      continue;
    }
    // The reflection [c s; s -c] takes (R_jj, R_j+1,j) to (h, 0), h > 0 (one division, none per entry).
    const double inv = 1.0 / h;
    cc *= inv;
    ss *= inv;
    Rij(j + 1, j) = 0.0;
    Rij(j, j) = h;
    rinv[j] = inv;
    for (int c = j + 1; c < q; ++c) {
      const double t1 = Rij(j, c), t2 = Rij(j + 1, c);
      Rij(j, c) = t1 * cc + t2 * ss;
      Rij(j + 1, c) = t1 * ss - t2 * cc;
    }
    double* __restrict Q0 = Qc(j);
    double* __restrict Q1 = Qc(j + 1);
    for (int row = 0; row < nn; row += 4) {
      const V4 t1 = ld4(Q0 + row), t2 = ld4(Q1 + row);
      st4(Q0 + row, t1 * cc + t2 * ss);
      st4(Q1 + row, t1 * ss - t2 * cc);
    }
    double* __restrict I0 = Ric(j);
    double* __restrict I1 = Ric(j + 1);
    for (int row = 0; row <= j; ++row) {  // columns j, j+1 of R^-1 without row k: nonzero in rows 0..j
      const double t1 = I0[row], t2 = I1[row];
      I0[row] = t1 * cc + t2 * ss;
      I1[row] = t1 * ss - t2 * cc;
    }
    const double t1 = d[j], t2 = d[j + 1];
    d[j] = t1 * cc + t2 * ss;
    d[j + 1] = t1 * ss - t2 * cc;
  }
  std::memset(Ric(q), 0, sizeof(double) * ld);  // the last column belongs to the removed dimension
  if (!candidate) return;
  const double* __restrict Qq = Qc(q);
  double* __restrict w = mp.data();
  axpyP(w, d[q], Qq, nn);
  zn = dotP(w, w, nn);
}

// The minimiser of the QP restricted to the active constraints held with equality, and its multipliers, with
// the candidate's multiplier held at uc (GI's partial steps): M_A'v = b'_A with v = M_A u + uc m and
// M_A'm = R'd:  w = R^-T b'_A - uc d,  u = R^-1 w,  v = Q1 w + uc m.
void Engine::subspaceSolve(double uc) {
  for (int k = 0; k < q; ++k) r[k] = (bound(act[k], side[k]) - dot(Rc(k), r.data(), k)) * rinv[k];
  if (uc != 0.0)
    for (int k = 0; k < q; ++k) r[k] -= uc * d[k];
  for (int k = 0; k < q; ++k) u[k] = r[k];
  for (int c = q - 1; c >= 0; --c) {  // u = R^-1 r, column-oriented (contiguous columns of R)
    const double* __restrict Rk = Rc(c);
    const double uc_ = u[c] *= rinv[c];
    for (int i = 0; i < c; ++i) u[i] -= Rk[i] * uc_;
  }
  u[q] = uc;
  for (int i = 0; i < nn; ++i) v[i] = 0.0;
  for (int k = 0; k < q; ++k) axpyP(v.data(), r[k], Qc(k), nn);
  if (uc != 0.0) axpyP(v.data(), uc, mq.data(), nn);
}

// x = x0 + L^-T v.
void Engine::primal() {
  for (int i = 0; i < n; ++i) x[i] = v[i];
  ltsolve(x.data());
  for (int i = 0; i < n; ++i) x[i] += x0[i];
}

// One step of iterative refinement of (x, u) for the active set, from the residuals of the raw data (the
// v-space bounds b' = b - n'x0 lose the digits of |n'x0| when x0 is large, i.e. for ill-conditioned H):
// e = L^-1 (H x + g - N u), r_p = b - N'x;  w = R^-T r_p + Q1'e,  u += R^-1 w,  v += Q1 w - e;  x = x0 + L^-T v.
void Engine::refine(const Problem& P) {
  primal();
  const double* H = P.H.data();
  const double* g = P.g.data();
  double* __restrict e = tmp.data();
  double* __restrict nk = sv.data();  // scratch (the scan recomputes sv)
  double* __restrict rp = r.data();
  for (int i = 0; i < n; ++i) e[i] = g[i];
  for (int j = 0; j < n; ++j) {  // e += H x from the lower triangle
    const double* Hj = H + static_cast<Eigen::Index>(j) * n;
    const double xj = x[j];
    double acc = Hj[j] * xj;
    for (int i = j + 1; i < n; ++i) {
      e[i] += Hj[i] * xj;
      acc += Hj[i] * x[i];
    }
    e[j] += acc;
  }
  for (int k = 0; k < q; ++k) {
    const int id = act[k], s = side[k];
    double nx;
    if (id < p + m) {
      const double* a = id < p ? At.data() + static_cast<Eigen::Index>(id) * n : Cm + (id - p);
      const Eigen::Index stride = id < p ? 1 : m;
      nx = 0.0;
      for (int i = 0; i < n; ++i) {
        nk[i] = s * a[i * stride];
        nx += nk[i] * x[i];
      }
      for (int i = 0; i < n; ++i) e[i] -= u[k] * nk[i];
    } else {
      const int j = id - p - m;
      nx = s * x[j];
      e[j] -= u[k] * s;
    }
    rp[k] = (s > 0 ? lo[id] : -hi[id]) - nx;
  }
  for (int i = n; i < nn; ++i) e[i] = 0.0;
  lsolve(e);
  for (int k = 0; k < q; ++k) {  // rp <- R^-T rp
    double acc = rp[k];
    for (int i = 0; i < k; ++i) acc -= Rij(i, k) * rp[i];
    rp[k] = acc / Rij(k, k);
  }
  for (int k = 0; k < q; ++k) rp[k] += dotP(Qc(k), e, nn);
  for (int i = 0; i < nn; ++i) v[i] -= e[i];
  for (int k = 0; k < q; ++k) axpyP(v.data(), rp[k], Qc(k), nn);
  for (int k = q - 1; k >= 0; --k) {  // u += R^-1 w
    double acc = rp[k];
    for (int c2 = k + 1; c2 < q; ++c2) acc -= Rij(k, c2) * rp[c2];
    rp[k] = acc / Rij(k, k);
    u[k] += rp[k];
  }
  primal();
}

// Most violated inactive constraint: the largest (violation - threshold) / ||normal|| > 0, where the violation
// of row i is l_i - c_i'x or c_i'x - u_i and the threshold tol * (||c_i|| + |bound|); false if there is none.
// The values n'x - n'x0 of all rows and bounds are Mt v. Branch-free: one pass of max operations.
bool Engine::mostViolated(int& id_out, int& s_out, double& slack_out) {
  matVec4(Mt.data() + p4, mt4, ldm, n, v.data(), sv.data());
  const double* __restrict lov = elo.data();
  const double* __restrict hiv = ehi.data();
  const double* __restrict isc = inv_scale.data() + p;
  const double* __restrict val = sv.data();
  double best = 0.0;
  int best_id = -1;
  for (int i = 0; i < mt; ++i) {
    const double measure = std::max(lov[i] - val[i], val[i] - hiv[i]) * isc[i];  // -inf for active rows
    best_id = measure > best ? i : best_id;
    best = std::max(measure, best);
  }
  if (best_id < 0) return false;
  const bool lower = lov[best_id] - val[best_id] >= val[best_id] - hiv[best_id];
  id_out = p + best_id;
  s_out = lower ? 1 : -1;
  // The side is data-dependent, so a branch on it is hard to predict: both slacks, one picked by index (-2 to -3 %
  // at n = 6, measured).
  const double slacks[2] = {shi[id_out] - val[best_id], val[best_id] - slo[id_out]};
  slack_out = slacks[lower];
  return true;
}

// Farkas certificate for the violated constraint (id, s) whose normal is N r with r_k <= 0 on inequalities:
// lambda = 1 on (id, s), -r_k on the active set; sum lambda n = 0 and sum lambda b > 0. Stored as [y; z; w]
// with the Result sign convention (multiplier = -side * lambda).
void Engine::certificate(int id, int s) {
  const int nc = p + m + n;
  for (int k = 0; k < nc; ++k) res.certificate[k] = 0.0;
  res.certificate[id] = -s * 1.0;
  for (int k = 0; k < q; ++k) res.certificate[act[k]] += side[k] * r[k];
}

// Equality phase check: every equality skipped as dependent must hold at the equality-constrained minimiser.
// Returns the index of an inconsistent one (and leaves r = R^-1 Q1'm for its certificate), else -1.
int Engine::dependentEquality(double tol) {
  subspaceSolve();
  for (int t = 0; t < static_cast<int>(dep_eq.size()); ++t) {
    const int j = dep_eq[t];
    if (j < 0) break;
    prepare(j, 1);
    double val = 0.0;
    for (int k = 0; k < n; ++k) val += mq[k] * v[k];
    const double res_j = val - slo[j];  // = a'x - b
    if (std::abs(res_j) <= tol * (scale[j] + std::abs(lo[j]))) continue;
    const int s = res_j > 0 ? -1 : 1;  // the side that x violates: s a'x >= s b fails
    if (s < 0)
      for (int k = 0; k < q; ++k) d[k] = -d[k];
    direction();
    return (j << 1) | (s > 0 ? 0 : 1);
  }
  return -1;
}

// Fills the multipliers, the active set and the residuals recomputed from the raw data.
void Engine::finish(const Problem& P, Status status) {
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
  double* st = mp.data();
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
    primal = std::max(primal, std::abs(dot(a, x.data(), n) - lo[j]));
  }
  double* cx = sv.data();
  if (m) matVec(Cm, m, m, n, x.data(), cx);
  for (int i = 0; i < m; ++i) primal = std::max({primal, lo[p + i] - cx[i], cx[i] - hi[p + i]});
  const int nb = has_bounds ? n : 0;
  for (int k = 0; k < nb; ++k) primal = std::max({primal, lo[p + m + k] - x[k], x[k] - hi[p + m + k]});
  res.objective = obj;
  res.primal_residual = primal;
  res.dual_residual = dual;
}

const Result& Engine::solve(const Problem& P, const Settings& S) {
  Engine& w = *this;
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
  w.nn = (n + 3) & ~3;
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
  for (int k = 0; k < w.q; ++k) std::memset(w.Ric(k), 0, sizeof(double) * w.ld);  // Ri of the previous solve
  w.q = 0;
  for (int k = 0; k <= n; ++k) w.u[k] = 0.0;
  for (int k = 0; k < w.nn; ++k) w.v[k] = 0.0;

  // Equalities first; a dependent one must be consistent with the others.
  int ndep = 0;
  for (int j = 0; j < p; ++j) {
    w.prepare(j, 1);
    if (!w.dependent(S.dependency_tol)) {
      w.append(false);
      w.act[w.q - 1] = j;
      w.side[w.q - 1] = 1;
      w.activate(j, 1);
    } else {
      w.dep_eq[ndep++] = j;
    }
  }
  if (ndep > 0) {
    if (ndep < p) w.dep_eq[ndep] = -1;
    const int bad = w.dependentEquality(S.feasibility_tol);
    if (bad >= 0) {
      w.certificate(bad >> 1, (bad & 1) ? -1 : 1);
      w.primal();
      w.finish(P, Status::PrimalInfeasible);
      return res;
    }
  }
  const int q_eq = w.q;

  // Warm start: re-add the previous active inequalities, then drop those with negative multipliers.
  for (int t = 0; t < n_warm; ++t) {
    const int id = w.warm[t], s = w.warm_side[t];
    if (w.state[id] != kInactive || w.q >= n || !std::isfinite(w.bound(id, s))) continue;
    w.prepare(id, s);
    if (w.dependent(S.dependency_tol)) continue;
    w.append(false);
    w.act[w.q - 1] = id;
    w.side[w.q - 1] = s;
    w.activate(id, s);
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
    w.dropFromFactor(worst, false);
  }

  // Main loop (GI steps 1-3).
  Status status = Status::Solved;
  double* v = w.v.data();
  double* u = w.u.data();
  double* r = w.r.data();
  const double* z = w.mp.data();
  int id = 0, s = 1;
  double slack = 0.0;
  for (int cleanup = 0;; ++cleanup) {
  while (w.mostViolated(id, s, slack)) {
    u[w.q] = 0.0;
    w.prepare(id, s);  // d = Q1'm and mp; kept current through drops by dropFromFactor
    bool added = false;
    while (!added) {
      if (res.iterations >= S.max_iterations) {
        status = Status::MaxIterations;
        break;
      }
      ++res.iterations;
      const int q = w.q;
      // Dual direction r = R^-1 d; the primal direction (in v) is z = mp.
      w.direction();
      const bool dependent = w.dependent(S.dependency_tol);
      const double threshold = s > 0 ? w.tol_lo[id] : w.tol_hi[id];
      if (dependent && u[q] == 0.0 && -slack <= 1e4 * threshold) {
        // A dependent candidate is stepped onto only through the multipliers of the active set. A violation
        // within 1e4 thresholds may be the drift of the incremental steps: refresh and refine the iterate
        // from the active set first; if the candidate then holds to the tolerance, set it aside.
        w.subspaceSolve();
        w.refine(P);
        for (int k = q_eq; k < q; ++k) u[k] = std::max(u[k], 0.0);
        if (w.rawSlack(id, s) >= -threshold) {
          w.exclude(id);
          break;
        }
        slack = dotP(w.mq.data(), v, w.nn) - w.bound(id, s);
        w.direction();
      }
      // Step lengths: t1 keeps the active inequality multipliers >= 0, t2 makes the new constraint active.
      // t1 = min u_k / r_k over r_k > 0, compared as u_k rb < ub r_k (no division per row; GCC still compiles the
      // comparison to a branch, and the branch-free forms measured were slower at some size, docs/qp.md).
      double ub = kInf, rb = 1.0;
      int drop = -1;
      for (int k = q_eq; k < q; ++k) {
        const bool smaller = (r[k] > 0.0) & (u[k] * rb < ub * r[k]);
        ub = smaller ? u[k] : ub;
        rb = smaller ? r[k] : rb;
        drop = smaller ? k : drop;
      }
      const double t1 = ub / rb;
      const double t2 = dependent ? kInf : -slack / w.zn;
      const double t = std::min(t1, t2);
      if (t == kInf) {  // dependent with no blocking multiplier: n = N r with r <= 0 on the inequalities
        w.certificate(id, s);
        status = Status::PrimalInfeasible;
        break;
      }
      for (int k = 0; k < q; ++k) u[k] -= t * r[k];
      u[q] += t;
      if (!dependent)
        axpyP(v, t, z, w.nn);
      if (t2 <= t1) {
        // Full step (t2 finite, so the candidate is independent): constraint (id, s) joins the active set.
        w.append(true);
        w.act[w.q - 1] = id;
        w.side[w.q - 1] = s;
        w.activate(id, s);
        added = true;
      } else {
        // Partial step: a blocking inequality leaves; the new constraint is still violated.
        w.dropFromFactor(drop, true);
        slack = dotP(w.mq.data(), v, w.nn) - w.bound(id, s);
      }
    }
    if (status != Status::Solved) break;
  }
  if (status != Status::Solved) break;
  // Recompute (v, u) from the active set (removes the drift of the incremental updates). On a degenerate
  // vertex the recomputed multiplier of a weakly active constraint can come out negative: drop the most
  // negative one and scan again (at most n times).
  w.subspaceSolve();
  int worst = -1;
  double worst_u = 0.0;
  for (int k = q_eq; k < w.q; ++k)
    if (u[k] < worst_u) worst_u = u[k], worst = k;
  if (worst < 0 || cleanup >= n) break;
  w.dropFromFactor(worst, false);
  w.subspaceSolve();
  }
  // Refinement from the raw data pays when x0 = -H^-1 g is much larger than x (ill-conditioned H): the
  // v-space bounds b - n'x0 then lost about log10(|x0| / |x|) digits.
  w.primal();
  if (status == Status::Solved) {
    double x0max = 0.0, xmax = 0.0;
    for (int i = 0; i < n; ++i) x0max = std::max(x0max, std::abs(w.x0[i])), xmax = std::max(xmax, std::abs(w.x[i]));
    if (x0max > 100.0 * (1.0 + xmax)) w.refine(P);
  }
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

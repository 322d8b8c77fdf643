// Part 2 of the engine (solver_engine.inc): class Engine, its workspace and the steps of solve(). The public part is
// detail::SolverEngine's interface; the state is private. Where each member function is defined:
//   engine_setup.inc      allocate, factorize (H = L L', x0), lsolve / ltsolve, loadData (Mt, bounds, thresholds)
//   engine_factor.inc     the active set's factorisation M_A = Q1 R and R^-1: prepare / project (Gram-Schmidt of a
//                         candidate), direction (r = R^-1 d), append (add), dropFromFactor (reflections)
//   engine_recompute.inc  subspaceSolve ((v, u) from the active set), primal (x from v), refine (from the raw data)
//   engine_solve.inc      solve() and its steps: the scan, the step lengths, the certificate, finish
namespace {
constexpr int kInactive = 0;
constexpr int kExcluded = 2;  // dependent, no blocking multiplier, but satisfied at the refreshed iterate
// Status::Inaccurate's message for a result that is not finite (finish, solveEquilibrated).
constexpr const char* kNotFinite = "x or a multiplier is not finite: the data are too large for double precision";
}  // namespace

class Engine final : public detail::SolverEngine {
 public:
  void setup(int n_, int p_, int m_, bool bounds_) override { allocate(n_, p_, m_, bounds_); }
  const Result& solve(const Problem& P, const Settings& S) override;
  const Result& result() const override { return res; }
  Kernel kernel() const override { return kEngineKernel; }

 private:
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
  // v-space vectors (padded to nn): x0 = -H^-1 g, x, the iterate v, the candidate's normal mq and its part mp
  // outside the active span; d = Q1'mq, r = R^-1 d (the dual direction), u the multipliers in factor order (u[q]:
  // the candidate's), tmp and sv scratch (sv: the scan's values Mt v).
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

  // Column k of Q, R, R^-1 and the entry R_ij.
  double* Qc(int k) { return Q.data() + static_cast<Eigen::Index>(k) * ld; }
  double* Rc(int k) { return R.data() + static_cast<Eigen::Index>(k) * ld; }
  double& Rij(int i, int j) { return R.data()[i + static_cast<Eigen::Index>(j) * ld]; }
  double* Ric(int k) { return Ri.data() + static_cast<Eigen::Index>(k) * ld; }

  // engine_setup.inc: the workspace and the per-solve data.
  void allocate(int n_, int p_, int m_, bool bounds_);
  const char* factorize(const Problem& P, double zero_tol);
  void lsolve(double* v) const;
  void ltsolve(double* v) const;
  void loadData(const Problem& P, double tol);

  // engine_factor.inc: the factorisation of the active set.
  void prepare(int id, int s);
  void project(const double* a, const double* c);
  void direction();
  void append(bool r_current);
  void dropFromFactor(int k, bool candidate);

  // engine_recompute.inc: iterates recomputed from the active set.
  void subspaceSolve(double uc = 0.0);
  void primal();
  void refine(const Problem& P);

  // engine_solve.inc: the steps of solve(), in the order it takes them. Each runs once per solve or once per
  // iteration and is always inlined, so solve() compiles to one function as before the split (out of line, GCC
  // inlined none of them: n = 6 0-2 % slower, measured in one process).
  [[gnu::always_inline]] inline const Result& reject(Status status, const char* msg);
  [[gnu::always_inline]] inline int beginSolve(const Problem& P, bool warm_start);
  [[gnu::always_inline]] inline void clearActiveSet();
  [[gnu::always_inline]] inline int addEqualities(const Settings& S);
  int dependentEquality();
  [[gnu::always_inline]] inline void addWarmStart(int n_warm, double dependency_tol);
  [[gnu::always_inline]] inline void dropNegativeMultipliers(int q_eq);
  [[gnu::always_inline]] inline int mostNegativeMultiplier(int q_eq) const;
  [[gnu::always_inline]] inline Status activeSetLoop(const Problem& P, const Settings& S, int q_eq);
  bool mostViolated(int& id, int& s, double& slack);
  [[gnu::always_inline]] inline Status addViolated(int id, int s, double slack, const Problem& P, const Settings& S,
                                                   int q_eq);
  [[gnu::always_inline]] inline bool holdsAfterRefresh(const Problem& P, int id, int s, double threshold, int q_eq);
  struct Step {
    double t1, t2;  // the largest dual step keeping the multipliers >= 0, the step making the candidate active
    int drop;       // factor position of the blocking multiplier (t1 < inf)
  };
  [[gnu::always_inline]] inline Step stepLength(bool dependent, double slack, int q_eq) const;
  [[gnu::always_inline]] inline void takeStep(double t, bool dependent);
  void certificate(int id, int s);
  [[gnu::always_inline]] inline void recoverPrimal(const Problem& P, Status status);
  // Fills the result; returns why it fails the solver's own check (not finite, not stationary), or nullptr.
  const char* finish(const Problem& P, Status status);
  [[gnu::always_inline]] inline void rememberActiveSet(int q_eq);
  // A badly scaled problem (a row norm or max|H_ii| outside [2^-128, 2^128]) is solved as an equilibrated copy:
  // H, g and each such row with its sides multiplied by a power of two. The squared norms of GI's steps would
  // otherwise overflow or underflow (fuzz_qp: an infeasible problem with an equality row of 1e300 entries was
  // reported Solved). Powers of two scale exactly, so x is that of the problem given; the multipliers, the
  // certificate and the residuals are mapped back. Only this path allocates (the copy).
  bool badlyScaled() const { return !(scale_min >= 0x1p-128 && scale_max <= 0x1p128); }
  int equilibrate(const Problem& P);
  const Result& solveEquilibrated(const Problem& P, const Settings& S);
  Problem eq_problem;           // the equilibrated copy
  std::vector<int> eq_e;        // p + m: row j of A and C was multiplied by 2^eq_e[j]
  int eq_ec = 0;                // H and g were multiplied by 2^eq_ec
  bool equilibrating = false;   // solve() runs on eq_problem
  double h_max = 0.0;           // max|H_ii| (factorize)
  double scale_min = 0.0, scale_max = 0.0;  // the range of max|H_ii| and every norm in scale (loadData)

  // The active set's bookkeeping: constraint (id, s) joins as factor column q (after append) / is set aside.
  void addToActiveSet(int id, int s, bool r_current) {
    append(r_current);
    act[q - 1] = id;
    side[q - 1] = s;
    activate(id, s);
  }
  // Marks constraint id active on side s (rows and bounds leave the scan) / set aside / inactive again.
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
  // v-space right-hand side of constraint (id, side s).
  double bound(int id, int s) const { return s > 0 ? slo[id] : -shi[id]; }
  // The candidate lies (numerically) in the active span: ||m_perp|| <= tol ||m||, or q = n.
  bool dependent(double dependency_tol) const { return q >= n || zn <= dependency_tol * dependency_tol * dn2; }
  // m'v - b' of the candidate (id, s) at the current v.
  double candidateSlack(int id, int s) const { return dotP(mq.data(), v.data(), nn) - bound(id, s); }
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
};

// Fuzz target: the QP solver (qp::validate, qp::solve, a warm-started qp::Solver, both kernels), bytes -> problem.
// Decoding: 4 header bytes (n = 1..6, p = 0..min(n, 3), m = 0..8; flags: bounds, H = L L' from the data or raw,
// one field given a wrong size), then one value a byte: (b - 128) / 16 for b < 240, else a special (a raw double
// from the next 8 bytes, +-inf, NaN, +-1e300, 1e-300, +-1e-8); 0 once the bytes run out.
// Oracle (docs/reliability.md): the status is InvalidInput iff validate() refuses the problem; a problem reported
// Solved has a finite x and satisfies the KKT conditions recomputed here from the raw data (stationarity, dual
// feasibility and complementarity relative to the magnitude of their own terms; the violation of a row or bound
// normwise, relative to ||row||_1 max(1, ||x||, ||H^-1 g||) + |bound|) within max(1e-6, 100 eps cond(H)).
#include "fuzz_common.hpp"
#include "rcbf/qp/problem.hpp"
#include "rcbf/qp/solver.hpp"
#include "rcbf/qp/validate.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>

namespace {

using namespace rcbf::qp;

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint8_t byte() { return i_ < n_ ? d_[i_++] : 0; }
  double value() {
    if (i_ >= n_) return 0.0;
    const std::uint8_t b = byte();
    if (b < 240) return (static_cast<int>(b) - 128) / 16.0;
    switch (b) {
      case 240: {
        std::uint64_t bits = 0;
        for (int k = 0; k < 8; ++k) bits = bits << 8 | byte();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
      }
      case 241: return kInf;
      case 242: return -kInf;
      case 243: return std::numeric_limits<double>::quiet_NaN();
      case 244: return 1e300;
      case 245: return -1e300;
      case 246: return 1e-300;
      case 247: return 1e-8;
      case 248: return -1e-8;
      default: return (static_cast<int>(b) - 248) * 1e3;
    }
  }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

double maxAbs(const Eigen::VectorXd& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// The worst relative KKT residual of (x, y, z, w), from the raw data only (the solver's residuals are not used).
// Multipliers: L = f + y'(Ax - b) + z'(Cx - clamp) + w'(x - clamp), z_i > 0 on an active upper side, < 0 lower.
double kktResidual(const Problem& P, const Result& r) {
  const int n = P.n(), p = P.p(), m = P.m();
  const Eigen::MatrixXd H = P.H.selfadjointView<Eigen::Lower>();  // the solver reads the lower triangle only
  const Eigen::VectorXd& x = r.x;
  Eigen::VectorXd st = H * x + P.g + r.w;
  Eigen::VectorXd sc = H.cwiseAbs() * x.cwiseAbs() + P.g.cwiseAbs() + r.w.cwiseAbs();
  if (p) st += P.A.transpose() * r.y, sc += P.A.transpose().cwiseAbs() * r.y.cwiseAbs();
  if (m) st += P.C.transpose() * r.z, sc += P.C.transpose().cwiseAbs() * r.z.cwiseAbs();
  double worst = maxAbs(st) / (1.0 + maxAbs(sc));
  const double mult = 1.0 + std::max({maxAbs(r.y), maxAbs(r.z), maxAbs(r.w)});
  auto side = [&](double v, double s, double lo, double hi, double t) {
    const double sl = 1.0 + s + (std::isfinite(lo) ? std::abs(lo) : 0.0);
    const double su = 1.0 + s + (std::isfinite(hi) ? std::abs(hi) : 0.0);
    worst = std::max({worst, (lo - v) / sl, (v - hi) / su});
    if (t > 0) worst = std::max(worst, std::isfinite(hi) ? t * std::abs(hi - v) / (mult * su) : t / mult);
    if (t < 0) worst = std::max(worst, std::isfinite(lo) ? -t * std::abs(v - lo) / (mult * sl) : -t / mult);
  };
  // Rows and bounds: the violation relative to ||row||_1 X + |bound|, X = max(1, ||x||_inf, ||x0||_inf) with
  // x0 = -H^-1 g the unconstrained minimiser: normwise, on the problem's own scale, as a backward-stable method
  // is accurate (x to about eps ||x0|| absolute: GI starts from x0). Relative to the componentwise |row| |x|, a
  // row [1, 1e234] with l = u = 0 would ask for x_2 to 1e-234 absolute (fuzz: x_2 = 3.8e-15 at ||x|| = 0.027,
  // corpus/qp/row-1e234-normwise-residual); relative to ||row|| ||x|| alone, x = 1e-17 on 0 <= x <= 0 would have
  // to satisfy a row of 1e300 entries with b = -8 to 1e-17 (corpus/qp/row-1e300-x-at-round-off), and g = 1e300
  // with 0 <= x <= 0 would ask for x to 1e-10 where x0 = 1e302 (x = 3e284: corpus/qp/g-1e300-bounds-zero).
  const Eigen::VectorXd x0 = -H.ldlt().solve(P.g);
  const double xmax = std::max({1.0, maxAbs(x), x0.allFinite() ? maxAbs(x0) : 0.0});
  for (int i = 0; i < p; ++i) {
    const double ax = P.A.row(i).dot(x), s = P.A.row(i).cwiseAbs().sum() * xmax;
    worst = std::max(worst, std::abs(ax - P.b[i]) / (1.0 + s + std::abs(P.b[i])));
  }
  for (int i = 0; i < m; ++i) side(P.C.row(i).dot(x), P.C.row(i).cwiseAbs().sum() * xmax, P.l[i], P.u[i], r.z[i]);
  for (int j = 0; j < n; ++j)
    side(x[j], xmax, P.lb.size() ? P.lb[j] : -kInf, P.ub.size() ? P.ub[j] : kInf, r.w[j]);
  return worst;
}

// The problem and the result, printed before an oracle failure (so that a finding can be read without a decoder).
std::string describe(const Problem& P, const Result& r) {
  std::ostringstream o;
  const Eigen::IOFormat f(17, Eigen::DontAlignCols, ", ", "; ", "", "", "[", "]");
  o << "H = " << P.H.format(f) << "\ng = " << P.g.transpose().format(f) << "\nA = " << P.A.format(f)
    << "\nb = " << P.b.transpose().format(f) << "\nC = " << P.C.format(f) << "\nl = " << P.l.transpose().format(f)
    << "\nu = " << P.u.transpose().format(f) << "\nlb = " << P.lb.transpose().format(f)
    << "\nub = " << P.ub.transpose().format(f) << "\nstatus " << toString(r.status) << ", x = "
    << r.x.transpose().format(f) << ", y = " << r.y.transpose().format(f) << ", z = " << r.z.transpose().format(f)
    << ", w = " << r.w.transpose().format(f) << "\n";
  return o.str();
}

void check(const Problem& P, const Result& r, const char* what) {
  const char* refused = validate(P);
  if ((r.status == Status::InvalidInput) != (refused != nullptr))
    rcbf::fuzz::fail(std::string(what) + ": status " + toString(r.status) + " but validate() says " +
                     (refused ? refused : "valid"));
  if (r.status != Status::Solved) return;
  if (!r.x.allFinite()) rcbf::fuzz::fail(std::string(what) + ": Solved with a non-finite x");
  // The tolerance, scaled to the data: 1e-6, or 100 eps cond(H) when that is larger (cond(H) > 4.5e7), the
  // accuracy double precision allows on a nearly singular H: its active-set decisions and multipliers are good to
  // a modest multiple of eps cond(H), and beyond cond(H) ~ 1e13 (the Cholesky pivot threshold zero_tol = 1e-13
  // still accepts such H) to nothing. Found by fuzzing, as multiples of eps cond(H): 5e-6 at cond(H) = 6.3e15
  // (0.004), 3.9e-4 at 2.1e14 (0.01), 1.3e-4 at 3.2e11 (1.9, a degenerate vertex) and 0.43 at 5.4e13 (36)
  // (corpus/qp/cond*).
  const Eigen::MatrixXd H = P.H.selfadjointView<Eigen::Lower>();
  const Eigen::VectorXd lam = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H, Eigen::EigenvaluesOnly).eigenvalues();
  const double cond = lam.minCoeff() > 0 ? lam.maxCoeff() / lam.minCoeff() : kInf;
  const double tol = std::max(1e-6, 100.0 * std::numeric_limits<double>::epsilon() * cond);
  const double k = kktResidual(P, r);
  if (!(k <= tol))
    rcbf::fuzz::fail(describe(P, r) + what + ": Solved but the KKT residual is " + std::to_string(k) + " (tolerance " +
                     std::to_string(tol) + ", cond(H) " + std::to_string(cond) + ")");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const int n = 1 + in.byte() % 6;
  const int p = std::min<int>(in.byte() % 4, n);
  const int m = in.byte() % 9;
  const std::uint8_t flags = in.byte();
  const bool bounds = flags & 1, factor = flags & 2, missize = flags & 4;
  const int which = (flags >> 3) % 9;
  auto fill = [&](Eigen::MatrixXd& M, int rows, int cols) {
    M.resize(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) M(i, j) = in.value();
  };
  auto fillv = [&](Eigen::VectorXd& v, int k) {
    v.resize(k);
    for (int i = 0; i < k; ++i) v[i] = in.value();
  };
  Problem P;
  Eigen::MatrixXd L;
  fill(L, n, n);
  if (factor) {
    L = L.triangularView<Eigen::Lower>();
    P.H = L * L.transpose();
  } else {
    P.H = L;
  }
  fillv(P.g, n);
  fill(P.A, p, n);
  fillv(P.b, p);
  fill(P.C, m, n);
  fillv(P.l, m);
  fillv(P.u, m);
  for (int i = 0; i < m; ++i)  // mostly well-ordered rows: l <= u unless the data says NaN
    if (P.l[i] > P.u[i] && !(flags & 128)) std::swap(P.l[i], P.u[i]);
  if (bounds) {
    fillv(P.lb, n);
    fillv(P.ub, n);
    for (int j = 0; j < n; ++j)
      if (P.lb[j] > P.ub[j] && !(flags & 128)) std::swap(P.lb[j], P.ub[j]);
  }
  if (missize) {
    switch (which) {
      case 0: P.H.conservativeResize(n, n + 1); P.H.col(n).setZero(); break;
      case 1: P.A.conservativeResize(p, n + 1); P.A.col(n).setZero(); break;
      case 2: P.b.conservativeResize(p + 1); P.b[p] = 0.0; break;
      case 3: P.C.conservativeResize(m, n + 1); P.C.col(n).setZero(); break;
      case 4: P.l.conservativeResize(m + 1); P.l[m] = 0.0; break;
      case 5: P.u.conservativeResize(m + 1); P.u[m] = 0.0; break;
      case 6: P.lb.conservativeResize(n + 1); P.lb.setZero(); break;
      case 7: P.ub.conservativeResize(n > 1 ? n - 1 : 2); P.ub.setZero(); break;
      default: P.g.conservativeResize(0); break;
    }
  }
  check(P, solve(P), "solve");
  for (const Kernel k : {Kernel::Generic, Kernel::Avx2Fma}) {
    if (!kernelAvailable(k)) continue;
    Solver s(k);
    s.setup(std::max(1, P.n()), P.p(), P.m(), P.lb.size() > 0);
    const Result cold = s.solve(P);
    check(P, cold, toString(k));
    check(P, s.solve(P), "warm start");  // the same problem again, from the previous active set
  }
  return 0;
}

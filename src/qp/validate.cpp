#include "rcbf/qp/validate.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace rcbf::qp {
namespace {

// a * 0 is 0 for finite a and NaN for +-inf and NaN, so the sums stay 0 exactly when every entry is finite
// (branch-free, two two-double accumulators: SSE2 in every x86-64 build). Takes a pointer so that a VectorXd
// argument is not copied into a temporary MatrixXd (which heap-allocated on every solve).
bool allFinite(const double* a, Eigen::Index size) {
  typedef double V2 __attribute__((vector_size(16)));
  V2 s0 = {}, s1 = {};
  Eigen::Index k = 0;
  for (; k + 3 < size; k += 4) {
    V2 a0, a1;
    std::memcpy(&a0, a + k, sizeof a0);
    std::memcpy(&a1, a + k + 2, sizeof a1);
    s0 += a0 * 0.0;
    s1 += a1 * 0.0;
  }
  double s = (s0[0] + s0[1]) + (s1[0] + s1[1]);
  for (; k < size; ++k) s += a[k] * 0.0;
  return s == 0.0;
}

// hi - lo >= 0 holds exactly when lo <= hi, lo < +inf and hi > -inf (inf - inf and NaN fail it); with one side
// given, lo < +inf or hi > -inf (both fail for NaN). One comparison per entry, no branch: the usual, valid case.
bool sidesOrdered(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  bool ok = true;
  if (lo.size() == hi.size()) {
    for (Eigen::Index k = 0; k < lo.size(); ++k) ok &= hi[k] - lo[k] >= 0.0;
  } else {
    for (Eigen::Index k = 0; k < lo.size(); ++k) ok &= lo[k] < kInf;
    for (Eigen::Index k = 0; k < hi.size(); ++k) ok &= hi[k] > -kInf;
  }
  return ok;
}

bool anyNan(const Eigen::VectorXd& v) {
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (std::isnan(v[k])) return true;
  return false;
}

// Lower bounds must be < +inf, upper bounds > -inf, lo <= hi (an empty vector means no bound).
bool sidesOk(const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  for (Eigen::Index k = 0; k < lo.size(); ++k)
    if (lo[k] == kInf) return false;
  for (Eigen::Index k = 0; k < hi.size(); ++k)
    if (hi[k] == -kInf) return false;
  if (lo.size() == hi.size())
    for (Eigen::Index k = 0; k < lo.size(); ++k)
      if (lo[k] > hi[k]) return false;
  return true;
}

}  // namespace

const char* validate(const Problem& P) {
  const Eigen::Index n = P.g.size(), p = P.b.size(), m = P.l.size();
  if (n < 1) return "g: expected at least one variable (size n >= 1)";
  if (P.H.rows() != n || P.H.cols() != n) return "H: expected n x n with n = g.size()";
  if (!(P.A.rows() == p && P.A.cols() == n) && !(p == 0 && P.A.size() == 0))
    return "A: expected p x n with p = b.size(), n = g.size()";
  if (!(P.C.rows() == m && P.C.cols() == n) && !(m == 0 && P.C.size() == 0))
    return "C: expected m x n with m = l.size(), n = g.size()";
  if (P.u.size() != m) return "u: expected size m = l.size()";
  if (P.lb.size() != 0 && P.lb.size() != n) return "lb: expected size n or empty";
  if (P.ub.size() != 0 && P.ub.size() != n) return "ub: expected size n or empty";
  // Every solve comes here: the usual case in branch-free passes, the field-by-field checks below (with their
  // early exits) only to name what is wrong.
  if (allFinite(P.H.data(), P.H.size()) & allFinite(P.g.data(), n) & allFinite(P.A.data(), P.A.size()) &
      allFinite(P.b.data(), p) & allFinite(P.C.data(), P.C.size()) & sidesOrdered(P.l, P.u) &
      sidesOrdered(P.lb, P.ub))
    return nullptr;
  if (!allFinite(P.H.data(), P.H.size())) return "H: expected finite entries";
  if (!allFinite(P.g.data(), P.g.size())) return "g: expected finite entries";
  if (!allFinite(P.A.data(), P.A.size())) return "A: expected finite entries";
  if (!allFinite(P.b.data(), P.b.size())) return "b: expected finite entries";
  if (!allFinite(P.C.data(), P.C.size())) return "C: expected finite entries";
  if (anyNan(P.l) || anyNan(P.u)) return "l, u: expected no NaN";
  if (anyNan(P.lb) || anyNan(P.ub)) return "lb, ub: expected no NaN";
  if (!sidesOk(P.l, P.u)) return "l, u: expected l <= u, l < +inf, u > -inf";
  if (!sidesOk(P.lb, P.ub)) return "lb, ub: expected lb <= ub, lb < +inf, ub > -inf";
  return nullptr;
}

void requireValid(const Problem& problem) {
  if (const char* msg = validate(problem)) throw std::invalid_argument(std::string("qp::Problem: ") + msg);
}

}  // namespace rcbf::qp

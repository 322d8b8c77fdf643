#include "rcbf/qp/validate.hpp"

#include <cmath>
#include <stdexcept>

namespace rcbf::qp {
namespace {

bool allFinite(const Eigen::MatrixXd& M) {
  const double* a = M.data();
  for (Eigen::Index k = 0; k < M.size(); ++k)
    if (!std::isfinite(a[k])) return false;
  return true;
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
  if (!allFinite(P.H)) return "H: expected finite entries";
  if (!allFinite(P.g)) return "g: expected finite entries";
  if (!allFinite(P.A)) return "A: expected finite entries";
  if (!allFinite(P.b)) return "b: expected finite entries";
  if (!allFinite(P.C)) return "C: expected finite entries";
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

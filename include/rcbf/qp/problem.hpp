#pragma once
// Dense convex QP:  minimise 1/2 x'Hx + g'x  s.t.  A x = b,  l <= C x <= u,  lb <= x <= ub.
// Problem, settings and result are separate types (as in ProxQP / OSQP).
#include <Eigen/Dense>

#include <limits>
#include <vector>

namespace rcbf::qp {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// The data of one QP. Sizes: n variables, p equalities (A is p x n), m general rows (C is m x n).
// Use -kInf / +kInf in l, u, lb, ub for one-sided rows; lb, ub may be empty (no bounds).
struct Problem {
  Eigen::MatrixXd H;  // n x n, symmetric positive definite (only the lower triangle is read)
  Eigen::VectorXd g;  // n
  Eigen::MatrixXd A;  // p x n
  Eigen::VectorXd b;  // p
  Eigen::MatrixXd C;  // m x n
  Eigen::VectorXd l;  // m
  Eigen::VectorXd u;  // m
  Eigen::VectorXd lb; // n or empty
  Eigen::VectorXd ub; // n or empty

  int n() const { return static_cast<int>(g.size()); }
  int p() const { return static_cast<int>(b.size()); }
  int m() const { return static_cast<int>(l.size()); }
};

enum class Status {
  Solved,            // KKT conditions hold to the tolerances
  PrimalInfeasible,  // no x satisfies the constraints; Result::certificate holds a Farkas certificate
  NonConvex,         // a Cholesky pivot of H is <= zero_tol * max|H_ii| (indefinite or semidefinite): x untouched
  InvalidInput,      // wrong sizes, non-finite data or l > u: rejected, x untouched
  MaxIterations,     // iteration limit reached: x is the last iterate
  Inaccurate,        // the solver's own check failed: x or a multiplier not finite (data too large for double
                     // precision), or |Hx + g + A'y + C'z + w| above 1e-6 of a normwise bound of its terms (H too
                     // ill-conditioned), or a side out of reach once its row is scaled (1e300 on a row of 1e-300);
                     // x is the last iterate (untouched in the last case)
};

const char* toString(Status s);

// The instruction set a Solver runs on. Both builds run the same algorithm and agree to round-off (FMA rounds once
// where the generic build rounds twice). Auto is the process-wide default (qp::setDefaultKernel, solver.hpp):
// Avx2Fma where the build (GCC, x86-64) and the CPU allow it, unless a program chose another.
enum class Kernel { Auto, Generic, Avx2Fma };

struct Settings {
  // Auto: the solver keeps the kernel it was constructed with (Solver(), Solver(Kernel)). Generic or Avx2Fma: the
  // solver runs on that one, switching its engine at this solve if it ran on the other (the warm start and the
  // workspace are lost once; std::invalid_argument if the kernel is not available, kernelAvailable).
  Kernel kernel = Kernel::Auto;
  int max_iterations = 1000;
  double feasibility_tol = 1e-10;  // row i counts as violated when its violation > tol * (||c_i|| + |bound_i|)
  double zero_tol = 1e-13;         // Cholesky pivot threshold, relative to max|H_ii|
  // A constraint is linearly dependent on the active set when the part of its normal outside the active span
  // (in the H^-1 metric) is below dependency_tol times its whole H^-1 norm.
  double dependency_tol = 1e-10;
  bool warm_start = true;          // start from the previous solve's active set when sizes match
};

// Multipliers follow the convention of the Lagrangian  L = f(x) + y'(Ax - b) + z'(Cx - clamp) + w'(x - clamp):
//   z_i > 0 when the upper side u_i is active, z_i < 0 when the lower side l_i is active, 0 when inactive.
// Stationarity:  H x + g + A'y + C'z + w = 0.
struct Result {
  Eigen::VectorXd x;
  Eigen::VectorXd y;  // p, equality multipliers
  Eigen::VectorXd z;  // m, general-row multipliers (signed, see above)
  Eigen::VectorXd w;  // n, bound multipliers (signed), zeros if no bounds
  Status status = Status::InvalidInput;
  int iterations = 0;
  // Active set at the solution: general row i is encoded as i, bound j as m + j; equalities are always active.
  std::vector<int> active_set;
  double primal_residual = 0.0;  // max violation of A x = b, l <= C x <= u, lb <= x <= ub
  double dual_residual = 0.0;    // max |H x + g + A'y + C'z + w|
  double objective = 0.0;
  // PrimalInfeasible: a Farkas certificate [y; z; w] (size p + m + n, same sign convention as the multipliers)
  // with  A'y + C'z + w = 0  and  b'y + sum_i (z_i+ u_i - z_i- l_i) + sum_j (w_j+ ub_j - w_j- lb_j) < 0,
  // where z+ = max(z, 0), z- = max(-z, 0); a nonzero z_i+ only on rows with finite u_i (likewise l, lb, ub).
  Eigen::VectorXd certificate;
  const char* message = "";  // InvalidInput / NonConvex: which field is wrong (static string)
};

}  // namespace rcbf::qp

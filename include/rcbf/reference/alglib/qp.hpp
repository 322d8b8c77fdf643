#pragma once
// ALGLIB minqp behind the rcbf::qp Problem / Result types: the independent reference for tests and benchmarks.
#include "rcbf/qp/problem.hpp"

namespace rcbf::reference {

enum class AlglibMethod {
  Bleic,     // active-set BLEIC-QP: no multipliers (y, z, w are zero); measured slow and often inexact here
  DenseIpm,  // Vanderbei's dense interior point: x and multipliers, to about `eps` (the default reference)
};

struct AlglibSettings {
  AlglibMethod method = AlglibMethod::DenseIpm;
  double eps = 1e-12;  // BLEIC: step-length criterion epsx; DENSE-IPM: primal/dual/gap criterion
  int max_iterations = 0;  // BLEIC only; 0 = ALGLIB's default (no limit)
  bool autoscale = true;  // variable scales from diag(H) (minqpsetscaleautodiag) instead of unit scales
};

// Solves `problem` with ALGLIB minqp. Result: x, status (ALGLIB completion code mapped to
// Solved / PrimalInfeasible (-3, -2; no certificate) / NonConvex (-4, -9) / MaxIterations (5) / InvalidInput),
// iterations (ALGLIB inner iterations), objective and the residuals recomputed from the data with the returned
// multipliers (the dual residual is only meaningful for DenseIpm).
qp::Result solveAlglib(const qp::Problem& problem, const AlglibSettings& settings = {});

}  // namespace rcbf::reference

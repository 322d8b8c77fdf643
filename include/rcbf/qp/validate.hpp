#pragma once
// Input checks shared by the solver and the ALGLIB reference adapter.
#include "rcbf/qp/problem.hpp"

namespace rcbf::qp {

// nullptr when `problem` is well formed, else a static message naming the bad field and what was expected:
// H n x n, A p x n, b p, C m x n, l and u m, lb and ub n or empty (A, C may be empty when p, m are 0); H, g, A, b, C
// finite; l, u, lb, ub not NaN, l < +inf, u > -inf, l <= u, lb <= ub; n >= 1.
const char* validate(const Problem& problem);

// Throws std::invalid_argument with validate()'s message when the problem is malformed.
void requireValid(const Problem& problem);

}  // namespace rcbf::qp

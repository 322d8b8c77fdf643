#pragma once
// Dense dual active-set QP solver (Goldfarb-Idnani family) for the small QPs of the control loop.
#include "rcbf/qp/problem.hpp"

namespace rcbf::qp {

// A reusable solver: setup() allocates for the sizes, solve() does no heap allocation after that.
// Warm start: when Settings::warm_start is set and the sizes did not change, solve() starts from the
// previous solution's active set.
class Solver {
 public:
  Solver();
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  void setup(int n, int p, int m, bool bounds);
  const Result& solve(const Problem& problem, const Settings& settings = {});
  const Result& result() const;

 private:
  struct Impl;
  Impl* impl_;
};

// One-shot convenience: setup + solve.
Result solve(const Problem& problem, const Settings& settings = {});

}  // namespace rcbf::qp

#pragma once
// Seeded random QPs for benchmarks (DAQP's method: a fixed linear congruential generator, fresh data per solve).
#include "rcbf/qp/problem.hpp"

#include <cstdint>

namespace rcbf::qp {

// 64-bit linear congruential generator (Knuth's MMIX constants): the same stream on every platform.
class Lcg {
 public:
  explicit Lcg(std::uint64_t seed) : state_(seed * 2862933555777941757ULL + 3037000493ULL) {}
  std::uint64_t next() { return state_ = state_ * 6364136223846793005ULL + 1442695040888963407ULL; }
  // Uniform in [0, 1) from the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  // Standard normal (Box-Muller; one draw per call).
  double normal();
  // Uniform integer in [a, b].
  int integer(int a, int b) { return a + static_cast<int>(uniform() * (b - a + 1)); }

 private:
  std::uint64_t state_;
};

// A random feasible control-like QP with n variables and m two-sided rows (no equalities, no bounds):
// H = M M'/n + 0.1 I with M standard normal, g ~ 10 N(0,1), C ~ N(0,1), and l < C x_c < u around a random
// feasible point x_c with slacks in (0.1, 1), so that the unconstrained minimiser violates several rows.
Problem randomBenchProblem(Lcg& rng, int n, int m);

}  // namespace rcbf::qp

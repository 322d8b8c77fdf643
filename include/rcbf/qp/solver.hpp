#pragma once
// Dense dual active-set QP solver (Goldfarb-Idnani, 1983) for the small QPs of the control loop.
// H = L L' once per solve; GI runs in the whitened variables v = L'(x - x0), where all rows and bounds have the
// normals [A; C; I] L^-T (formed once per solve). The active normals are kept as Q1 R (orthonormal Q1, n x q):
// a constraint enters by Gram-Schmidt against Q1, one leaves by plane reflections. Equalities enter first and
// never leave; two-sided rows and bounds are one-sided constraints on whichever side is violated.
#include "rcbf/qp/problem.hpp"

#include <optional>
#include <string>

namespace rcbf::qp {

namespace detail {
struct SolverEngine;  // the workspace and algorithm, one build per instruction set (src/qp/solver.cpp)
}

// The instruction sets (qp::Kernel, problem.hpp). The library reads no environment variable: a program that lets
// its user choose (the CLI and the Python module read RCBF_QP_KERNEL) calls setDefaultKernel once, before any
// solver is made; result files record autoKernel().
const char* toString(Kernel kernel);  // "auto", "generic", "avx2-fma"
// "auto", "generic" or "avx2-fma" (toString's names); nothing for any other text.
std::optional<Kernel> parseKernel(const std::string& name);
bool kernelAvailable(Kernel kernel);   // Generic and Auto always; Avx2Fma if this build and CPU have it
Kernel autoKernel();                    // what Auto resolves to in this process (recorded in result files)
// Sets what Auto resolves to (Auto: back to the best this build and CPU have). Throws std::invalid_argument for a
// kernel that is not available. Thread-safe; solvers already made keep their kernel.
void setDefaultKernel(Kernel kernel);

// A reusable solver. setup() allocates the workspace for at most n variables, p equalities, m rows (and bounds
// if `bounds`); solve() then does no heap allocation as long as the problem fits and its sizes equal the
// previous solve's (the Result vectors keep their size). A larger problem makes solve() grow the workspace.
// Warm start: when Settings::warm_start is set and the sizes did not change, solve() re-adds the previous
// solution's active set (skipping rows that became linearly dependent and dropping negative multipliers).
class Solver {
 public:
  Solver();  // Kernel::Auto: autoKernel()
  // Throws std::invalid_argument for a kernel that is not available (kernelAvailable).
  explicit Solver(Kernel kernel);
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  // Allocates for the given maximum sizes and forgets the warm-start active set.
  void setup(int n, int p, int m, bool bounds);
  // Solves `problem` (on settings.kernel unless Auto: see Settings); the returned reference stays valid until the
  // next solve() or setup().
  const Result& solve(const Problem& problem, const Settings& settings = {});
  const Result& result() const;
  Kernel kernel() const;  // the one it runs on: Generic or Avx2Fma

 private:
  detail::SolverEngine* impl_;
};

// One-shot convenience: setup + solve (allocates).
Result solve(const Problem& problem, const Settings& settings = {});

}  // namespace rcbf::qp

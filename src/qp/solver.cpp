// Goldfarb-Idnani dual active-set method (Math. Programming 27, 1983), run in the whitened variables
// v = L'(x - x0), x0 = -H^-1 g, H = L L', where the objective is 1/2 ||v||^2 + const. A constraint n'x >= b reads
// m'v >= b' with m = L^-1 n, b' = b - n'x0. The v-space normals of all rows and bounds, Mt = [C; I] L^-T, are
// formed once per solve. The active normals M_A = Q1 R are kept as an orthonormal Q1 (n x q) and an
// upper-triangular R (Powell's stable form of GI with J = Q): a constraint enters by Gram-Schmidt against Q1
// (re-orthogonalised when the new part is small), one leaves by plane reflections on R and Q1. The primal step
// direction is the part of the entering normal outside span(Q1), the dual one r = R^-1 Q1'm, with R^-1 kept
// explicitly (updated with R) so that r is a product, not a back substitution. docs/qp.md has the details.
// Constraints are one-sided, n'x >= b:  equality j: (a_j, b_j);  row i lower: (c_i, l_i), upper: (-c_i, -u_i);
// bound k lower: (e_k, lb_k), upper: (-e_k, -ub_k). GI multipliers t >= 0 satisfy  H x + g = sum t_k n_k.
#include "rcbf/qp/solver.hpp"

#include "rcbf/qp/validate.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// Run-time dispatch to an AVX2 + FMA build of the engine: GCC on x86-64 (#pragma GCC target). The pragma applies
// to the functions defined after it only, so the Eigen and standard-library templates (defined above) keep the
// default target when they are emitted out of line, and the two builds share no symbol.
#if !defined(RCBF_QP_AVX2)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define RCBF_QP_AVX2 1
#else
#define RCBF_QP_AVX2 0
#endif
#endif

namespace rcbf::qp {
// The solver behind one interface: one engine per instruction set (solver_engine.inc).
struct detail::SolverEngine {
  virtual ~SolverEngine() = default;
  virtual void setup(int n, int p, int m, bool bounds) = 0;
  virtual const Result& solve(const Problem& problem, const Settings& settings) = 0;
  virtual const Result& result() const = 0;
  virtual Kernel kernel() const = 0;
};

namespace detail {
// The engines' workspace: an array of doubles aligned to a cache line (64 bytes). An Eigen vector is only 16-byte
// aligned in this build, and where the allocator happened to place the arrays moved the n = 6 solve time by 4-5 %
// (measured: the same engine constructed first or second); with whole-line alignment the four-double loads of the
// padded columns never straddle a line. resize() keeps the capacity (no allocation when shrinking); the contents
// are uninitialised unless setZero() is used.
class AlignedArray {
 public:
  AlignedArray() = default;
  ~AlignedArray() { std::free(p_); }
  AlignedArray(const AlignedArray&) = delete;
  AlignedArray& operator=(const AlignedArray&) = delete;
  void resize(Eigen::Index n) {
    if (n > cap_) {
      std::free(p_);
      p_ = nullptr;
      const Eigen::Index cap = (std::max<Eigen::Index>(n, 1) + 7) & ~Eigen::Index(7);  // whole lines
      p_ = static_cast<double*>(std::aligned_alloc(64, static_cast<size_t>(cap) * sizeof(double)));
      if (!p_) {
        cap_ = 0;
        throw std::bad_alloc();
      }
      cap_ = cap;
    }
  }
  void resize(Eigen::Index rows, Eigen::Index cols) { resize(rows * cols); }
  void setZero(Eigen::Index n) {
    resize(n);
    std::memset(p_, 0, static_cast<size_t>(n) * sizeof(double));
  }
  void setZero(Eigen::Index rows, Eigen::Index cols) { setZero(rows * cols); }
  double* data() { return p_; }
  const double* data() const { return p_; }
  double& operator[](Eigen::Index i) { return p_[i]; }
  double operator[](Eigen::Index i) const { return p_[i]; }

 private:
  double* p_ = nullptr;
  Eigen::Index cap_ = 0;
};
}  // namespace detail
}  // namespace rcbf::qp

// The engine's four-double vector type is passed by value only between always-inlined helpers, so GCC's note that
// such a signature would change the ABI without AVX (-Wpsabi, in the generic build) does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace rcbf::qp::generic {
constexpr Kernel kEngineKernel = Kernel::Generic;
#define RCBF_QP_ENGINE_NATIVE_V4 0
#include "solver_engine.inc"
#undef RCBF_QP_ENGINE_NATIVE_V4
}  // namespace rcbf::qp::generic

#if RCBF_QP_AVX2
#pragma GCC push_options
#pragma GCC target("avx2,fma")
namespace rcbf::qp::avx2 {
constexpr Kernel kEngineKernel = Kernel::Avx2Fma;
#define RCBF_QP_ENGINE_NATIVE_V4 1
#include "solver_engine.inc"
#undef RCBF_QP_ENGINE_NATIVE_V4
}  // namespace rcbf::qp::avx2
#pragma GCC pop_options
#endif

namespace rcbf::qp {
namespace {
bool cpuHasAvx2Fma() {
#if RCBF_QP_AVX2
  static const bool has = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  }();
  return has;
#else
  return false;
#endif
}

// What Auto resolves to: set by setDefaultKernel, else (Auto) the best this build and CPU have.
std::atomic<Kernel>& defaultKernel() {
  static std::atomic<Kernel> kernel{Kernel::Auto};
  return kernel;
}

Kernel resolve(Kernel kernel) {
  if (kernel != Kernel::Auto) return kernel;
  const Kernel chosen = defaultKernel().load(std::memory_order_relaxed);
  if (chosen != Kernel::Auto) return chosen;
  return cpuHasAvx2Fma() ? Kernel::Avx2Fma : Kernel::Generic;
}

detail::SolverEngine* newEngine(Kernel kernel) {
  if (!kernelAvailable(kernel))
    throw std::invalid_argument(std::string("qp::Solver: kernel ") + toString(kernel) +
                                " is not available (this build or CPU lacks AVX2 + FMA); use generic or auto");
#if RCBF_QP_AVX2
  if (resolve(kernel) == Kernel::Avx2Fma) return new avx2::Engine;
#endif
  return new generic::Engine;
}
}  // namespace

const char* toString(Kernel kernel) {
  switch (kernel) {
    case Kernel::Auto: return "auto";
    case Kernel::Generic: return "generic";
    case Kernel::Avx2Fma: return "avx2-fma";
  }
  return "unknown";
}

bool kernelAvailable(Kernel kernel) { return kernel != Kernel::Avx2Fma || cpuHasAvx2Fma(); }

Kernel autoKernel() { return resolve(Kernel::Auto); }

std::optional<Kernel> parseKernel(const std::string& name) {
  for (const Kernel k : {Kernel::Auto, Kernel::Generic, Kernel::Avx2Fma})
    if (name == toString(k)) return k;
  return std::nullopt;
}

void setDefaultKernel(Kernel kernel) {
  if (!kernelAvailable(kernel))
    throw std::invalid_argument(std::string("qp::setDefaultKernel: kernel ") + toString(kernel) +
                                " is not available (this build or CPU lacks AVX2 + FMA); use generic or auto");
  defaultKernel().store(kernel, std::memory_order_relaxed);
}

Solver::Solver() : impl_(newEngine(Kernel::Auto)) {}
Solver::Solver(Kernel kernel) : impl_(newEngine(kernel)) {}
Solver::~Solver() { delete impl_; }
Solver::Solver(Solver&& o) noexcept : impl_(std::exchange(o.impl_, nullptr)) {}
Solver& Solver::operator=(Solver&& o) noexcept {
  std::swap(impl_, o.impl_);
  return *this;
}

void Solver::setup(int n, int p, int m, bool bounds) { impl_->setup(n, p, m, bounds); }

const Result& Solver::result() const { return impl_->result(); }

Kernel Solver::kernel() const { return impl_->kernel(); }

const Result& Solver::solve(const Problem& problem, const Settings& settings) {
  if (settings.kernel != Kernel::Auto && settings.kernel != impl_->kernel()) {
    detail::SolverEngine* engine = newEngine(settings.kernel);
    delete impl_;
    impl_ = engine;
    impl_->setup(problem.n(), problem.p(), problem.m(), problem.lb.size() > 0 || problem.ub.size() > 0);
  }
  return impl_->solve(problem, settings);
}

Result solve(const Problem& problem, const Settings& settings) {
  Solver solver(settings.kernel);
  solver.setup(problem.n(), problem.p(), problem.m(), problem.lb.size() > 0 || problem.ub.size() > 0);
  return solver.solve(problem, settings);
}

}  // namespace rcbf::qp

// The two builds of the solver engine (generic and AVX2 + FMA): each meets KKT on its own, and they agree with
// each other to round-off, on feasible and infeasible problems and in warm-started sequences.
#include "qp_testing.hpp"
#include "rcbf/qp/solver.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <stdexcept>
#include <string>

namespace rcbf::qp {
namespace {

using testing::Constructed;
using testing::kkt;
using testing::randomKkt;

TEST(QpKernels, NamesAndChoice) {
  EXPECT_STREQ(toString(Kernel::Auto), "auto");
  EXPECT_STREQ(toString(Kernel::Generic), "generic");
  EXPECT_STREQ(toString(Kernel::Avx2Fma), "avx2-fma");
  EXPECT_TRUE(kernelAvailable(Kernel::Auto));
  EXPECT_TRUE(kernelAvailable(Kernel::Generic));
  EXPECT_EQ(Solver(Kernel::Generic).kernel(), Kernel::Generic);
  const Kernel chosen = Solver().kernel();
  EXPECT_NE(chosen, Kernel::Auto);
  if (kernelAvailable(Kernel::Avx2Fma)) {
    EXPECT_EQ(Solver(Kernel::Avx2Fma).kernel(), Kernel::Avx2Fma);
  } else {
    EXPECT_EQ(chosen, Kernel::Generic);
    try {
      Solver s(Kernel::Avx2Fma);
      ADD_FAILURE() << "an unavailable kernel was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("avx2-fma"), std::string::npos) << e.what();
    }
  }
}

// The process-wide default (what the CLI sets from RCBF_QP_KERNEL) and Settings::kernel, which wins over the
// kernel a solver was made with; the same solution either way.
TEST(QpKernels, DefaultKernelAndSettingsKernel) {
  EXPECT_EQ(parseKernel("generic"), Kernel::Generic);
  EXPECT_EQ(parseKernel("avx2-fma"), Kernel::Avx2Fma);
  EXPECT_EQ(parseKernel("auto"), Kernel::Auto);
  EXPECT_FALSE(parseKernel("sse").has_value());
  const Kernel best = autoKernel();
  setDefaultKernel(Kernel::Generic);
  EXPECT_EQ(autoKernel(), Kernel::Generic);
  EXPECT_EQ(Solver().kernel(), Kernel::Generic);
  setDefaultKernel(Kernel::Auto);
  EXPECT_EQ(autoKernel(), best);
  EXPECT_EQ(Solver().kernel(), best);

  Lcg rng(7);
  const Constructed c = randomKkt(rng, 8, 16, 3.0);
  Solver solver(Kernel::Generic);
  const Eigen::VectorXd x_generic = solver.solve(c.P).x;
  EXPECT_EQ(solver.kernel(), Kernel::Generic);
  Settings s;
  s.kernel = Kernel::Generic;
  EXPECT_EQ(qp::solve(c.P, s).x, x_generic);  // the one-shot solve on the settings' kernel: bit for bit
  if (!kernelAvailable(Kernel::Avx2Fma)) {
    s.kernel = Kernel::Avx2Fma;
    EXPECT_THROW(solver.solve(c.P, s), std::invalid_argument);
    EXPECT_THROW(setDefaultKernel(Kernel::Avx2Fma), std::invalid_argument);
    return;
  }
  s.kernel = Kernel::Avx2Fma;
  const Result& a = solver.solve(c.P, s);
  EXPECT_EQ(solver.kernel(), Kernel::Avx2Fma);
  ASSERT_EQ(a.status, Status::Solved);
  EXPECT_LT((a.x - x_generic).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, x_generic.cwiseAbs().maxCoeff()));
  EXPECT_EQ(a.x, Solver(Kernel::Avx2Fma).solve(c.P).x);  // switched engine = a fresh one of that kernel
  s.kernel = Kernel::Auto;  // Auto keeps the one it runs on
  solver.solve(c.P, s);
  EXPECT_EQ(solver.kernel(), Kernel::Avx2Fma);
}

TEST(QpKernels, GenericAndAvx2AgreeOnRandomProblems) {
  if (!kernelAvailable(Kernel::Avx2Fma)) GTEST_SKIP() << "no AVX2 + FMA on this CPU or build";
  Lcg rng(4242);
  Solver generic(Kernel::Generic), avx2(Kernel::Avx2Fma);
  double worst_kkt_g = 0, worst_kkt_a = 0, worst_diff = 0;
  for (int t = 0; t < 5000; ++t) {
    const int n = rng.integer(1, 30), m = rng.integer(0, 60);
    const Constructed c = randomKkt(rng, n, m);
    const Result& g = generic.solve(c.P);
    const Result& a = avx2.solve(c.P);
    ASSERT_EQ(g.status, Status::Solved) << "generic, problem " << t;
    ASSERT_EQ(a.status, Status::Solved) << "avx2-fma, problem " << t;
    const double kg = kkt(c.P, g).worst(), ka = kkt(c.P, a).worst();
    EXPECT_LT(kg, 1e-9) << "generic, problem " << t << " cond " << c.cond;
    EXPECT_LT(ka, 1e-9) << "avx2-fma, problem " << t << " cond " << c.cond;
    // Both are within ~eps cond(H) of x*; so they are of each other.
    const double diff = (g.x - a.x).cwiseAbs().maxCoeff() / std::max(1.0, c.x_star.cwiseAbs().maxCoeff());
    EXPECT_LT(diff, 1e-6) << "problem " << t << " cond " << c.cond;
    worst_kkt_g = std::max(worst_kkt_g, kg);
    worst_kkt_a = std::max(worst_kkt_a, ka);
    worst_diff = std::max(worst_diff, diff);
  }
  std::cout << "[ qp ] 5000 problems: worst KKT generic " << worst_kkt_g << ", avx2-fma " << worst_kkt_a
            << "; worst |x_generic - x_avx2| " << worst_diff << "\n";
}

TEST(QpKernels, GenericAndAvx2AgreeOnInfeasibleAndWarmStarts) {
  if (!kernelAvailable(Kernel::Avx2Fma)) GTEST_SKIP() << "no AVX2 + FMA on this CPU or build";
  using testing::Infeasible;
  Lcg rng(99);
  for (const Kernel kernel : {Kernel::Generic, Kernel::Avx2Fma}) {
    Solver solver(kernel);
    for (Infeasible kind : {Infeasible::OpposedRows, Infeasible::FarkasCombination, Infeasible::BoundVsRow,
                            Infeasible::InconsistentEqualities, Infeasible::EqualityVsRow})
      for (int t = 0; t < 60; ++t) {
        const Problem P = testing::randomInfeasible(rng, rng.integer(1, 20), rng.integer(0, 30), kind);
        const Result& r = solver.solve(P);
        ASSERT_EQ(r.status, Status::PrimalInfeasible) << toString(kernel) << " kind " << static_cast<int>(kind);
        EXPECT_EQ(testing::checkCertificate(P, r.certificate), "") << toString(kernel) << " t " << t;
      }
  }
  // A drifting sequence, warm-started: the same solutions from both builds.
  Solver generic(Kernel::Generic), avx2(Kernel::Avx2Fma);
  Settings warm;
  warm.warm_start = true;
  Constructed c = randomKkt(rng, 12, 24, 3.0);
  for (int step = 0; step < 100; ++step) {
    for (int i = 0; i < c.P.n(); ++i) c.P.g[i] += 0.05 * rng.normal();
    const Result& g = generic.solve(c.P, warm);
    const Result& a = avx2.solve(c.P, warm);
    ASSERT_EQ(g.status, a.status) << "step " << step;
    if (g.status != Status::Solved) continue;
    EXPECT_LT(kkt(c.P, g).worst(), 1e-9) << "step " << step;
    EXPECT_LT(kkt(c.P, a).worst(), 1e-9) << "step " << step;
    EXPECT_LT((g.x - a.x).cwiseAbs().maxCoeff(), 1e-8 * std::max(1.0, g.x.cwiseAbs().maxCoeff())) << step;
  }
}

}  // namespace
}  // namespace rcbf::qp

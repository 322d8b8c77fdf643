// Integration accuracy of the simulator against analytic solutions, as a function of the tolerance, for both
// integrators, without and with the 1 kHz restarts of the zero-order hold.
#include <gtest/gtest.h>

#include <cstdio>

#include "rcbf/hybrid/simulator.hpp"
#include "../common/hybrid_systems.hpp"

namespace rcbf::hybrid {
namespace {

using testing::HarmonicOscillator;

struct Case {
  Method method;
  Iteration iteration;
  const char* name;
};
const Case kCases[] = {{Method::DormandPrince, Iteration::FixedPoint, "dormand-prince"},
                       {Method::Adams, Iteration::FixedPoint, "cvode adams/fp"},
                       {Method::Adams, Iteration::Newton, "cvode adams/newton"},
                       {Method::Bdf, Iteration::Newton, "cvode bdf/newton"}};

double runError(const Case& c, double tol, double period, double t_final, double* rhs_per_sample = nullptr) {
  HarmonicOscillator sys(2.0 * M_PI);
  const Eigen::Vector2d x0(1.0, 0.5);
  ZeroController zero(0);
  SimulationSettings st;
  st.t_final = t_final;
  st.control_period = period;
  st.rtol = st.atol = tol;
  st.method = c.method;
  st.iteration = c.iteration;
  const SimulationResult r = simulate(sys, 0.0, x0, zero, st);
  EXPECT_EQ(r.reason, StopReason::FinalTime);
  EXPECT_DOUBLE_EQ(r.t_end, t_final);
  if (rhs_per_sample) *rhs_per_sample = double(r.rhs_evaluations) / double(r.samples);
  return (r.x_end - sys.exact(t_final, x0)).lpNorm<Eigen::Infinity>();
}

// One hold over 5 periods of a 1 Hz oscillator: the integrator chooses its own steps; the global error follows
// the tolerance (within a factor 100 for the one-step method, 1000 for the multistep ones).
TEST(HybridAccuracy, ErrorFollowsTolerance) {
  for (const Case& c : kCases)
    for (double tol : {1e-6, 1e-8, 1e-10}) {
      const double err = runError(c, tol, 5.0, 5.0);
      std::printf("[accuracy] %-18s tol %.0e, one hold of 5 s: error %.2e (%.2g x tol)\n", c.name, tol, err, err / tol);
      EXPECT_LT(err, (c.method == Method::DormandPrince ? 100.0 : 1000.0) * tol) << c.name << " tol " << tol;
    }
}

// The 1 kHz zero-order hold restarts the integrator 1000 times a second. The one-step method does not care
// (one 1 ms step is far inside the tolerance); CVODE restarts at order 1 each time, so its error grows with
// the number of restarts and it needs a much tighter tolerance for the same accuracy.
TEST(HybridAccuracy, OneKilohertzRestarts) {
  double rhs = 0.0;
  const double dp = runError(kCases[0], 1e-10, 1e-3, 1.0, &rhs);
  std::printf("[accuracy] dormand-prince tol 1e-10 at 1 kHz, 1 s: error %.2e, %.1f RHS/sample\n", dp, rhs);
  EXPECT_LT(dp, 1e-12);
  EXPECT_LE(rhs, 7.0);  // one step a sample: 1 + 5 stages + 1 (FSAL point)
  for (double tol : {1e-10, 1e-13}) {
    const double ad = runError(kCases[1], tol, 1e-3, 1.0, &rhs);
    const double ad_free = runError(kCases[1], tol, 1.0, 1.0);
    std::printf("[accuracy] cvode adams tol %.0e, 1 s: error %.2e at 1 kHz (%.1f RHS/sample) vs %.2e in one hold\n",
                tol, ad, rhs, ad_free);
    if (tol == 1e-13) {
      EXPECT_LT(ad, 1e-10);
    }
  }
}

}  // namespace
}  // namespace rcbf::hybrid

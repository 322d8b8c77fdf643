// Footstep barriers on stones at different heights (footstep_barriers.hpp): the circles pass through the target's
// top corners and the stance stone's front edge, the faces and corners are forbidden, the landing on the target's
// top is allowed exactly inside the window, and the derivatives match finite differences.
#include "rcbf/walking/stance/footstep_barriers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rcbf::walking;

namespace {

const FootstepBarrierShape kShape{0.5, 0.02, 75.0 * M_PI / 180.0, 0.0};

FootstepWindow window(double dh) {
  FootstepWindow w{0.40, 0.45};
  w.height = dh;
  w.stance_front = 0.025;  // a 5 cm stone, stance foot at its centre
  return w;
}

double gmin(const FootstepWindow& w, const Eigen::Vector2d& r) {
  return std::min({footstepG1(w, kShape, r).g, footstepG2(w, kShape, r).g, footstepG3(w, kShape, r).g});
}

}  // namespace

TEST(FootstepBarriersHeights, CirclesPassThroughTheCornersTheyGuard) {
  for (double dh : {-0.2, -0.1, -0.03, 0.03, 0.1, 0.2}) {
    const FootstepWindow w = window(dh);
    // O1's wall meets the target's top at l_max; O2 passes through (l_min, dh), its apex `clearance` above it.
    EXPECT_NEAR(footstepG1(w, kShape, Eigen::Vector2d(w.l_max, dh)).g, 0.0, 1e-15) << dh;
    EXPECT_NEAR(footstepG2(w, kShape, Eigen::Vector2d(w.l_min, dh)).g, 0.0, 1e-15) << dh;
    const Circle o2 = footstepCircle2(w, kShape);
    EXPECT_NEAR(o2.center.y() + o2.radius, dh + kShape.clearance, 1e-15) << dh;
    // O3 runs from the corner the foot must pass (the stance foot; the stance stone's front edge stepping down) to
    // O2's centre abscissa at the target height, with sagitta `clearance`.
    const double p0 = dh < 0 ? w.stance_front : 0.0;
    EXPECT_EQ(footstepCorner(w), p0);
    const Circle o3 = footstepCircle3(w, kShape);
    const Eigen::Vector2d p(p0, 0.0), q(o2.center.x(), dh);
    EXPECT_NEAR((p - o3.center).norm(), o3.radius, 1e-12) << dh;
    EXPECT_NEAR((q - o3.center).norm(), o3.radius, 1e-12) << dh;
    const Eigen::Vector2d mid = 0.5 * (p + q);
    EXPECT_NEAR(o3.radius - (mid - o3.center).norm(), kShape.clearance, 1e-12) << dh;
    EXPECT_LT(o3.center.y(), mid.y()) << dh;  // centred below the chord: the forbidden side is under the arc
  }
}

TEST(FootstepBarriersHeights, LandingOnTheTargetTopIsAllowedExactlyInsideTheWindow) {
  for (double dh : {-0.15, -0.05, 0.05, 0.15}) {
    const FootstepWindow w = window(dh);
    for (double l = 0.30; l <= 0.55; l += 0.001) {
      const bool inside = l >= w.l_min + 1e-9 && l <= w.l_max - 1e-9;
      // Beyond the far edge always; short of the near edge only stepping down (stepping up, (l, dh) short of the
      // stone is in the air above the gap, above the ramp O3: the foot is not on anything there).
      const bool outside = (dh < 0 && l < w.l_min - 1e-9) || l > w.l_max + 1e-9;
      const double g = gmin(w, Eigen::Vector2d(l, dh));
      if (inside) EXPECT_GE(g, 0.0) << "dh " << dh << " l " << l;
      if (outside) EXPECT_LT(g, 0.0) << "dh " << dh << " l " << l;
    }
  }
}

TEST(FootstepBarriersHeights, StepUpForbidsTheHigherStonesFaceAndStepDownTheStanceStonesFrontEdge) {
  // Stepping up 0.1 m: the foot cannot reach the target's near face: under the ramp O3 up to O2's centre abscissa
  // x_c2, and inside O2 between x_c2 and the edge just below the top (below O2 lies a pocket of the safe set that
  // only these two regions lead to).
  const FootstepWindow up = window(0.10);
  const double x_c2 = footstepCircle2(up, kShape).center.x();
  for (double z : {0.0, 0.05, 0.09, 0.098}) EXPECT_LT(gmin(up, Eigen::Vector2d(x_c2 - 0.002, z)), 0.0) << z;
  for (double z : {0.09, 0.095, 0.099}) EXPECT_LT(gmin(up, Eigen::Vector2d(up.l_min - 0.002, z)), 0.0) << z;
  EXPECT_LT(gmin(up, Eigen::Vector2d(0.2, 0.02)), 0.0);  // under the ramp to the corner
  EXPECT_GT(gmin(up, Eigen::Vector2d(0.2, 0.12)), 0.0);  // above it
  EXPECT_GT(gmin(up, Eigen::Vector2d(-0.3, -0.1)), 0.0);  // the trailing foot on a lower stone behind
  // Stepping down 0.1 m: just past the stance stone's front edge, below its top, and under the arc down from it.
  const FootstepWindow down = window(-0.10);
  for (double z : {-0.002, -0.01, -0.05}) EXPECT_LT(gmin(down, Eigen::Vector2d(0.03, z)), 0.0) << z;
  EXPECT_GT(gmin(down, Eigen::Vector2d(0.03, 0.01)), 0.0);   // above the edge
  EXPECT_GT(gmin(down, Eigen::Vector2d(0.0, 0.02)), 0.0);    // over the stance stone, behind its edge
  EXPECT_GT(gmin(down, Eigen::Vector2d(-0.4, 0.1)), 0.0);    // the trailing foot on a higher stone behind
  EXPECT_GT(gmin(down, Eigen::Vector2d(0.3, -0.05)), 0.0);   // descending towards the target, above the arc
}

TEST(FootstepBarriersHeights, GradientAndHessianMatchFiniteDifferences) {
  const double e = 1e-6;
  for (double dh : {-0.12, 0.12}) {
    const FootstepWindow w = window(dh);
    for (const Eigen::Vector2d& r : {Eigen::Vector2d(0.1, 0.08), Eigen::Vector2d(0.25, dh + 0.06),
                                     Eigen::Vector2d(0.42, dh + 0.03), Eigen::Vector2d(-0.2, 0.05)}) {
      for (auto f : {&footstepG1, &footstepG2, &footstepG3}) {
        const PositionBarrier b = f(w, kShape, r);
        for (int i = 0; i < 2; ++i) {
          Eigen::Vector2d rp = r, rm = r;
          rp[i] += e;
          rm[i] -= e;
          const PositionBarrier bp = f(w, kShape, rp), bm = f(w, kShape, rm);
          EXPECT_NEAR(b.dg[i], (bp.g - bm.g) / (2 * e), 1e-8);
          for (int j = 0; j < 2; ++j) EXPECT_NEAR(b.d2g(j, i), (bp.dg[j] - bm.dg[j]) / (2 * e), 1e-5);
        }
      }
    }
  }
}

TEST(FootstepBarriersHeights, FlatWindowIsUnchangedBitForBit) {
  // stance_front infinite: the flat formulas, whatever the height field says is never read.
  FootstepWindow flat{0.40, 0.45};
  const FootstepWindow inset = barrierWindow(flat, kShape);
  EXPECT_FALSE(hasHeights(inset));
  EXPECT_EQ(footstepCorner(inset), 0.0);
  const Circle o3 = footstepCircle3(inset, kShape);
  const double a = 0.5 * footstepCircle2(inset, kShape).center.x(), c = kShape.clearance;
  EXPECT_EQ(o3.center.x(), a);
  EXPECT_EQ(o3.center.y(), -(a * a - c * c) / (2.0 * c));
  // barrierWindow keeps the height and the corner of the stone it insets.
  const FootstepWindow h = barrierWindow(window(0.1), FootstepBarrierShape{0.5, 0.02, 1.0, 0.005});
  EXPECT_EQ(h.height, 0.1);
  EXPECT_EQ(h.stance_front, 0.025);
  EXPECT_EQ(h.l_min, 0.405);
}

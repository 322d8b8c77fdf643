// Gait libraries and the load grid (gait_library.hpp): the restriction of a gait equals it on its interval, the
// step-length blend is the linear one, the grid reproduces a cell exactly at its design load and blends bilinearly
// in between.
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/gait/gait_library.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace rcbf::walking;

GaitFile libraryGait(const char* name) { return loadGait(rcbf::resolveDataPath(std::string("gaits/library/") + name)); }

Vec4 hd(const Gait& g, double theta) { return surfacePoint(g, theta).q.head<4>(); }

TEST(GaitLibrary, RestrictionEqualsTheGaitOnItsInterval) {
  const Gait g = libraryGait("rabbit_0.45.yaml").gait;
  for (double s0 : {0.1, 0.37, 0.8}) {
    const double from = g.phase.theta_plus + s0 * g.phase.range();
    const Gait r = restrictGait(g, from);
    EXPECT_EQ(r.phase.theta_plus, from);
    EXPECT_EQ(r.phase.theta_minus, g.phase.theta_minus);
    for (double s : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const double theta = from + s * (g.phase.theta_minus - from);
      EXPECT_LT((hd(r, theta) - hd(g, theta)).norm(), 1e-13) << s0 << " " << s;
      // and the rates in theta (chain rule: the restricted s runs faster by 1 / (1 - s0))
      EXPECT_LT((surfacePoint(r, theta).dq_dtheta - surfacePoint(g, theta).dq_dtheta).norm(), 1e-11);
    }
  }
  EXPECT_THROW(restrictGait(g, g.phase.theta_plus), std::invalid_argument);
  EXPECT_THROW(restrictGait(g, g.phase.theta_minus), std::invalid_argument);
}

TEST(GaitLibrary, StepLengthBlendIsLinearAndExactAtTheGaits) {
  std::vector<GaitFile> files{libraryGait("rabbit_0.50.yaml"), libraryGait("rabbit_0.40.yaml"),
                              libraryGait("rabbit_0.45.yaml")};
  const GaitLibrary lib(files);
  ASSERT_EQ(lib.gaits().size(), 3u);
  EXPECT_NEAR(lib.gaits()[0].properties.step_length, 0.40, 1e-12);  // sorted
  double dp = 0.0;
  const Gait at = lib.gaitFor(0.45, dp);
  EXPECT_EQ((at.alpha - files[2].gait.alpha).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(dp, files[2].properties.dtheta_plus);
  const Gait mid = lib.gaitFor(0.425, dp);
  EXPECT_LT((mid.alpha - 0.5 * (files[1].gait.alpha + files[2].gait.alpha)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(dp, 0.5 * (files[1].properties.dtheta_plus + files[2].properties.dtheta_plus), 1e-15);
  // Outside the range: the closest gait.
  lib.gaitFor(0.7, dp);
  EXPECT_EQ(lib.closest(0.7), 2);
  EXPECT_EQ(dp, files[0].properties.dtheta_plus);
}

TEST(GaitGrid, CellsAtTheirDesignLoadAndBilinearBetween) {
  // The committed grid (config key adaptive.grid and its default axes).
  const std::string folder = rcbf::resolveDataPath("gaits/grid");
  const GaitGrid grid = GaitGrid::load(folder, {0.0, 5.0, 10.0, 15.0, 20.0}, {0.0, 0.21, 0.42, 0.63});
  ASSERT_EQ(grid.masses().size(), 5u);
  ASSERT_EQ(grid.positions().size(), 4u);
  double dp = 0.0, dc = 0.0;
  // Exactly a cell at its design load.
  const Gait g = grid.gaitFor(0.45, 15.0, 0.42, dp);
  const Gait cell = grid.cell(3, 2).gaitFor(0.45, dc);
  EXPECT_EQ((g.alpha - cell.alpha).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(dp, dc);
  EXPECT_EQ(grid.cell(3, 2).gaits()[3].load_mass, 15.0);
  EXPECT_NEAR(*grid.cell(3, 2).gaits()[3].load_position, 0.42, 1e-15);
  // The unloaded cell whatever the position; the mass-0 row is one library.
  EXPECT_EQ(GaitGrid::cellName(0.0, 0.42), "m0");
  EXPECT_EQ(GaitGrid::cellName(12.5, 0.21), "m12.5_d0.21");
  // Halfway in mass and a third in position: the bilinear weights of the four corners.
  const Gait b = grid.gaitFor(0.45, 12.5, 0.28, dp);
  double d00, d01, d10, d11;
  const Gait c00 = grid.cell(2, 1).gaitFor(0.45, d00), c01 = grid.cell(2, 2).gaitFor(0.45, d01);
  const Gait c10 = grid.cell(3, 1).gaitFor(0.45, d10), c11 = grid.cell(3, 2).gaitFor(0.45, d11);
  const double tp = (0.28 - 0.21) / 0.21;
  const auto expected = 0.5 * (1 - tp) * (c00.alpha + c10.alpha) + 0.5 * tp * (c01.alpha + c11.alpha);
  EXPECT_LT((b.alpha - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(dp, 0.5 * (1 - tp) * (d00 + d10) + 0.5 * tp * (d01 + d11), 1e-14);
  // Clamped outside the grid.
  const Gait over = grid.gaitFor(0.45, 30.0, 0.9, dp);
  const Gait corner = grid.cell(4, 3).gaitFor(0.45, dc);
  EXPECT_EQ((over.alpha - corner.alpha).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(GaitGrid::load(folder, {0.0, 7.0}, {0.0}), std::invalid_argument);
}

}  // namespace

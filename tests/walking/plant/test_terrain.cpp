// Terrain: portable draws, step lengths in range, windows measured from the stance foot.
#include "rcbf/walking/plant/terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace rcbf::walking;

TEST(Terrain, Uniform01UsesTheStandardMt19937_64Sequence) {
  // [rand.predef]: the 10000th invocation of a default-constructed mt19937_64 yields 9981545732273789042.
  std::mt19937_64 rng;
  rng.discard(9999);
  const double u = uniform01(rng);
  EXPECT_EQ(u, static_cast<double>(9981545732273789042ull >> 11) / 9007199254740992.0);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
}

TEST(Terrain, Uniform01MomentsMatchTheUniformDistribution) {
  std::mt19937_64 rng(42);
  const int n = 200000;
  double m1 = 0, m2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = uniform01(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    m1 += u;
    m2 += u * u;
  }
  m1 /= n;
  m2 /= n;
  EXPECT_NEAR(m1, 0.5, 4 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(m2 - m1 * m1, 1.0 / 12.0, 2e-3);
}

TEST(Terrain, DeriveSeedSeparatesStreams) {
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(1, 1));
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(2, 0));
  EXPECT_EQ(deriveSeed(7, 3), deriveSeed(7, 3));
  // SplitMix64 reference: the first output of the generator seeded with 0 is 0xE220A8397B1DCDAF.
  EXPECT_EQ(deriveSeed(0, 0), 0xE220A8397B1DCDAFull);
}

TEST(Terrain, StonesFollowTheDrawnStepLengths) {
  TerrainSettings s;
  const Terrain t = makeTerrain(s, 3);
  ASSERT_EQ(t.steps(), 10);
  EXPECT_EQ(t.stones[0].center, 0.0);
  std::mt19937_64 rng(3);
  for (int k = 1; k <= 10; ++k) {
    const double L = t.stones[k].center - t.stones[k - 1].center;
    EXPECT_NEAR(L, 0.35 + 0.2 * uniform01(rng), 1e-12);
    EXPECT_GE(L, 0.35);
    EXPECT_LE(L, 0.55);
    EXPECT_EQ(t.stones[k].width, 0.05);
  }
  EXPECT_NEAR(t.meanStepLength(), t.stones[10].center / 10.0, 1e-15);
}

TEST(Terrain, SameSeedSameTerrainOtherSeedOtherTerrain) {
  TerrainSettings s;
  const Terrain a = makeTerrain(s, 11), b = makeTerrain(s, 11), c = makeTerrain(s, 12);
  for (int k = 0; k <= 10; ++k) EXPECT_EQ(a.stones[k].center, b.stones[k].center);
  EXPECT_NE(a.stones[10].center, c.stones[10].center);
}

TEST(Terrain, StepLengthsCoverTheRangeOverManySeeds) {
  TerrainSettings s;
  double lo = 1, hi = 0, sum = 0;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const Terrain t = makeTerrain(s, seed);
    for (int k = 1; k <= 10; ++k, ++n) {
      const double L = t.stones[k].center - t.stones[k - 1].center;
      lo = std::min(lo, L);
      hi = std::max(hi, L);
      sum += L;
    }
  }
  EXPECT_LT(lo, 0.352);
  EXPECT_GT(hi, 0.548);
  EXPECT_NEAR(sum / n, 0.45, 0.005);
}

TEST(Terrain, StepWindowIsTheStoneEdgesFromTheStanceFoot) {
  const Terrain t = makeTerrain({}, 5);
  const double stance = t.stones[3].center + 0.01;
  const FootstepWindow w = stepWindow(t, 4, stance);
  EXPECT_NEAR(w.l_min, t.stones[4].center - 0.025 - stance, 1e-15);
  EXPECT_NEAR(w.l_max, t.stones[4].center + 0.025 - stance, 1e-15);
  EXPECT_TRUE(t.stones[4].contains(stance + 0.5 * (w.l_min + w.l_max)));
  EXPECT_FALSE(t.stones[4].contains(stance + w.l_max + 1e-9));
}

TEST(Terrain, BadSettingsAreRejected) {
  TerrainSettings s;
  s.width = -0.01;
  EXPECT_THROW(makeTerrain(s, 1), std::invalid_argument);
  s = {};
  s.step_max = 0.3;
  EXPECT_THROW(makeTerrain(s, 1), std::invalid_argument);
  s = {};
  s.stones = 0;
  EXPECT_THROW(makeTerrain(s, 1), std::invalid_argument);
  EXPECT_THROW(stepWindow(makeTerrain({}, 1), 11, 0.0), std::invalid_argument);
  EXPECT_THROW(stepWindow(makeTerrain({}, 1), 0, 0.0), std::invalid_argument);
}

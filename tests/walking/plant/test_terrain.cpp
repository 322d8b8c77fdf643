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

// Stones at different heights (terrain.hpp): the flat terrain is unchanged, the height draws are their own stream.
TEST(TerrainHeights, AZeroHeightRangeIsTodaysTerrainStoneForStone) {
  TerrainSettings s;
  s.height_min = s.height_max = 0.0;
  s.drift_max = 0.3;  // no effect without a range
  for (std::uint64_t seed : {1ull, 2ull, 77ull}) {
    const Terrain t = makeTerrain(s, seed);
    std::mt19937_64 rng(seed);
    double x = 0.0;
    EXPECT_FALSE(t.heights);
    EXPECT_EQ(t.floor, 0.0);
    for (int k = 1; k <= 10; ++k) {
      x += s.step_min + (s.step_max - s.step_min) * uniform01(rng);  // the flat draw's expression
      EXPECT_EQ(t.stones[k].center, x);  // bit for bit
      EXPECT_EQ(t.stones[k].top, 0.0);
    }
    EXPECT_EQ(t.maxHeightChange(), 0.0);
    const FootstepWindow w = stepWindow(t, 3, t.stones[2].center);
    EXPECT_EQ(w.height, 0.0);
    EXPECT_EQ(w.stance_front, 1e300);
  }
}

TEST(TerrainHeights, HeightsAreTheirOwnStreamWithinRangeAndReproducible) {
  TerrainSettings s;
  s.height_min = -0.1;
  s.height_max = 0.1;
  const Terrain flat = makeTerrain(TerrainSettings{}, 9);
  const Terrain t = makeTerrain(s, 9), again = makeTerrain(s, 9);
  ASSERT_TRUE(t.heights);
  EXPECT_EQ(t.floor, -2.0);
  std::mt19937_64 h(deriveSeed(9, 11));
  double top = 0.0, largest = 0.0;
  for (int k = 1; k <= 10; ++k) {
    EXPECT_EQ(t.stones[k].center, flat.stones[k].center);  // the step lengths are the flat draw
    top = top + s.height_min + (s.height_max - s.height_min) * uniform01(h);  // makeTerrain's expression
    EXPECT_EQ(t.stones[k].top, top);
    EXPECT_EQ(again.stones[k].top, t.stones[k].top);
    const double change = t.stones[k].top - t.stones[k - 1].top;
    EXPECT_GE(change, -0.1 - 1e-15);
    EXPECT_LE(change, 0.1 + 1e-15);
    largest = std::max(largest, std::abs(change));
  }
  EXPECT_EQ(t.maxHeightChange(), largest);
  // Over many seeds the changes cover the range with mean 0.
  double lo = 1, hi = -1, sum = 0;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const Terrain u = makeTerrain(s, seed);
    for (int k = 1; k <= 10; ++k, ++n) {
      const double c = u.stones[k].top - u.stones[k - 1].top;
      lo = std::min(lo, c);
      hi = std::max(hi, c);
      sum += c;
    }
  }
  EXPECT_LT(lo, -0.098);
  EXPECT_GT(hi, 0.098);
  EXPECT_NEAR(sum / n, 0.0, 0.006);
}

TEST(TerrainHeights, DriftIsBoundedByReflection) {
  TerrainSettings s;
  s.stones = 200;
  s.height_min = 0.05;  // always up: without the bound the tops would climb to 10 m and more
  s.height_max = 0.15;
  s.drift_max = 0.2;
  const Terrain t = makeTerrain(s, 4);
  std::mt19937_64 h(deriveSeed(4, 11));
  double top = 0.0;
  for (int k = 1; k <= 200; ++k) {
    top = top + s.height_min + (s.height_max - s.height_min) * uniform01(h);
    if (top > 0.2) top = 2.0 * 0.2 - top;
    EXPECT_EQ(t.stones[k].top, top);
    EXPECT_LE(std::abs(t.stones[k].top), 0.2);
  }
}

TEST(TerrainHeights, StairsGoFiveUpAndFiveDown) {
  TerrainSettings s;
  s.kind = TerrainKind::Stairs;
  const Terrain t = makeTerrain(s, 123);
  ASSERT_EQ(t.steps(), 10);
  const double tops[11] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.4, 0.3, 0.2, 0.1, 0.0};
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(t.stones[k].top, tops[k], 1e-15) << k;
    if (k > 0) EXPECT_NEAR(t.stones[k].center - t.stones[k - 1].center, 0.45, 1e-14) << k;
  }
  EXPECT_NEAR(t.maxHeightChange(), 0.1, 1e-15);
  // The window of the step from stone 5 (top 0.5) onto stone 6 (top 0.4), the stance foot 1 cm behind its centre.
  const double stance = t.stones[5].center - 0.01;
  const FootstepWindow w = stepWindow(t, 6, stance);
  EXPECT_NEAR(w.height, -0.1, 1e-15);
  EXPECT_NEAR(w.stance_front, 0.025 + 0.01, 1e-15);
  EXPECT_NEAR(w.l_min, 0.45 - 0.025 + 0.01, 1e-14);
  EXPECT_EQ(t.stoneAt(t.stones[6].center + 0.02), 6);
  EXPECT_EQ(t.stoneAt(t.stones[6].center + 0.03), -1);
  EXPECT_EQ(t.surfaceAt(t.stones[6].center + 0.03), -2.0);
  EXPECT_EQ(t.surfaceAt(t.stones[6].center), t.stones[6].top);
}

TEST(TerrainHeights, BadHeightSettingsAreRejected) {
  auto message = [](const TerrainSettings& s) {
    try {
      validate(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  TerrainSettings s;
  s.height_min = 0.1;
  s.height_max = -0.1;
  EXPECT_EQ(message(s), "terrain.height.max: expected a value >= height.min (0.1), got -0.1");
  s = {};
  s.height_max = 0.3;
  EXPECT_EQ(message(s), "terrain.height.max: expected a value in [-0.25, 0.25] m (the gait library covers "
                        "-0.20..+0.20 m), got 0.3");
  s = {};
  s.height_min = -0.1;
  s.height_max = 0.1;
  s.drift_max = 0.05;
  EXPECT_EQ(message(s), "terrain.drift_max: expected 0 (none) or a value >= the largest |height| of one step (0.1 m), "
                        "got 0.05");
  s.drift_max = 0.0;
  s.floor = -0.5;  // 10 steps of -0.1 m can reach -1 m
  EXPECT_EQ(message(s), "terrain.floor: expected a value below the lowest stone top these settings can give (-1 m), "
                        "got -0.5");
  s.drift_max = 0.3;  // now the tops stay above -0.3 m
  EXPECT_EQ(message(s), "accepted");
}

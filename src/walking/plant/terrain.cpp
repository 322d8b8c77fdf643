// Stepping-stone terrain drawn from a seed.
#include "rcbf/walking/plant/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rcbf::walking {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

const char* toString(TerrainKind k) { return k == TerrainKind::Stairs ? "stairs" : "stones"; }

bool parseTerrainKind(const std::string& name, TerrainKind& kind) {
  if (name == "stones") kind = TerrainKind::Stones;
  else if (name == "stairs") kind = TerrainKind::Stairs;
  else return false;
  return true;
}

namespace {
std::string show(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
}  // namespace

double TerrainSettings::lowestPossibleTop() const {
  if (kind == TerrainKind::Stairs) {
    const int up = std::min(stair_up, stones), down = stones - up;
    return std::min(0.0, (up - down) * stair_rise);
  }
  if (height_min >= 0.0) return 0.0;
  return drift_max > 0.0 ? -drift_max : stones * height_min;
}

void validate(const TerrainSettings& s) {
  if (s.stones < 1 || s.stones > 1000)
    throw std::invalid_argument("terrain.stones must be in [1, 1000], got " + std::to_string(s.stones));
  if (!(s.width > 0.0 && s.width < 0.5))
    throw std::invalid_argument("terrain.width must be in (0, 0.5) m, got " + std::to_string(s.width));
  if (!(s.step_min > s.width) || !(s.step_max >= s.step_min) || !(s.step_max < 2.0))
    throw std::invalid_argument("terrain.step_min/step_max must satisfy width < step_min <= step_max < 2 m, got " +
                                std::to_string(s.step_min) + ", " + std::to_string(s.step_max));
  const std::string range = "a value in [-" + show(kHeightChangeMax) + ", " + show(kHeightChangeMax) +
                            "] m (the gait library covers -0.20..+0.20 m)";
  if (!(std::abs(s.height_min) <= kHeightChangeMax))
    throw std::invalid_argument("terrain.height.min: expected " + range + ", got " + show(s.height_min));
  if (!(std::abs(s.height_max) <= kHeightChangeMax))
    throw std::invalid_argument("terrain.height.max: expected " + range + ", got " + show(s.height_max));
  if (!(s.height_max >= s.height_min))
    throw std::invalid_argument("terrain.height.max: expected a value >= height.min (" + show(s.height_min) +
                                "), got " + show(s.height_max));
  const double step_range = std::max(std::abs(s.height_min), std::abs(s.height_max));
  if (!(s.drift_max >= 0.0) || (s.drift_max > 0.0 && s.drift_max < step_range))
    throw std::invalid_argument("terrain.drift_max: expected 0 (none) or a value >= the largest |height| of one step (" +
                                show(step_range) + " m), got " + show(s.drift_max));
  if (s.kind == TerrainKind::Stairs) {
    if (!(s.stair_rise > 0.0 && s.stair_rise <= kHeightChangeMax))
      throw std::invalid_argument("terrain.rise: expected a value in (0, " + show(kHeightChangeMax) +
                                  "] m (the gait library covers -0.20..+0.20 m), got " + show(s.stair_rise));
    if (s.stair_up < 0)
      throw std::invalid_argument("terrain.up: expected an integer >= 0, got " + std::to_string(s.stair_up));
  }
  if (s.hasHeights() && !(s.floor < s.lowestPossibleTop()))
    throw std::invalid_argument("terrain.floor: expected a value below the lowest stone top these settings can give (" +
                                show(s.lowestPossibleTop()) + " m), got " + show(s.floor));
}

double Terrain::meanStepLength() const {
  if (stones.size() < 2) return 0.0;
  return (stones.back().center - stones.front().center) / static_cast<double>(stones.size() - 1);
}

double Terrain::maxHeightChange() const {
  double m = 0.0;
  for (std::size_t k = 1; k < stones.size(); ++k) m = std::max(m, std::abs(stones[k].top - stones[k - 1].top));
  return m;
}

int Terrain::stoneAt(double x) const {
  for (std::size_t k = 0; k < stones.size(); ++k)
    if (stones[k].contains(x)) return static_cast<int>(k);
  return -1;
}

double Terrain::surfaceAt(double x) const {
  const int k = stoneAt(x);
  return k >= 0 ? stones[static_cast<std::size_t>(k)].top : floor;
}

Terrain makeTerrain(const TerrainSettings& settings, std::uint64_t seed) {
  validate(settings);
  Terrain t;
  t.seed = seed;
  t.heights = settings.hasHeights();
  t.floor = t.heights ? settings.floor : 0.0;
  t.stones.push_back({0.0, settings.width});
  if (settings.kind == TerrainKind::Stairs) {
    const double L = 0.5 * (settings.step_min + settings.step_max);
    for (int k = 1; k <= settings.stones; ++k) {
      const int level = k <= settings.stair_up ? k : 2 * settings.stair_up - k;
      t.stones.push_back({t.stones.back().center + L, settings.width, level * settings.stair_rise});
    }
    return t;
  }
  std::mt19937_64 rng(seed);
  for (int k = 1; k <= settings.stones; ++k) {
    const double L = settings.step_min + (settings.step_max - settings.step_min) * uniform01(rng);
    t.stones.push_back({t.stones.back().center + L, settings.width});
  }
  if (settings.height_min != 0.0 || settings.height_max != 0.0) {
    std::mt19937_64 hrng(deriveSeed(seed, 11));
    const double D = settings.drift_max;
    for (std::size_t k = 1; k < t.stones.size(); ++k) {
      double top = t.stones[k - 1].top + settings.height_min +
                   (settings.height_max - settings.height_min) * uniform01(hrng);
      if (D > 0.0 && top > D) top = 2.0 * D - top;  // reflection at +-drift_max (one suffices: |dh| <= D)
      if (D > 0.0 && top < -D) top = -2.0 * D - top;
      t.stones[k].top = top;
    }
  }
  return t;
}

FootstepWindow stepWindow(const Terrain& terrain, int target, double stance_x) {
  if (target < 1 || target > terrain.steps())
    throw std::invalid_argument("stepWindow: target stone must be in [1, " + std::to_string(terrain.steps()) +
                                "], got " + std::to_string(target));
  const Stone& s = terrain.stones[static_cast<std::size_t>(target)];
  const Stone& stance = terrain.stones[static_cast<std::size_t>(target - 1)];
  FootstepWindow w;
  w.l_min = s.lo() - stance_x;
  w.l_max = s.hi() - stance_x;
  w.height = s.top - stance.top;
  if (terrain.heights) w.stance_front = stance.hi() - stance_x;
  return w;
}

}  // namespace rcbf::walking

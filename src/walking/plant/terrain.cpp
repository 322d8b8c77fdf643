// Stepping-stone terrain drawn from a seed.
#include "rcbf/walking/plant/terrain.hpp"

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

void validate(const TerrainSettings& s) {
  if (s.stones < 1 || s.stones > 1000)
    throw std::invalid_argument("terrain.stones must be in [1, 1000], got " + std::to_string(s.stones));
  if (!(s.width > 0.0 && s.width < 0.5))
    throw std::invalid_argument("terrain.width must be in (0, 0.5) m, got " + std::to_string(s.width));
  if (!(s.step_min > s.width) || !(s.step_max >= s.step_min) || !(s.step_max < 2.0))
    throw std::invalid_argument("terrain.step_min/step_max must satisfy width < step_min <= step_max < 2 m, got " +
                                std::to_string(s.step_min) + ", " + std::to_string(s.step_max));
}

double Terrain::meanStepLength() const {
  if (stones.size() < 2) return 0.0;
  return (stones.back().center - stones.front().center) / static_cast<double>(stones.size() - 1);
}

Terrain makeTerrain(const TerrainSettings& settings, std::uint64_t seed) {
  validate(settings);
  std::mt19937_64 rng(seed);
  Terrain t;
  t.seed = seed;
  t.stones.push_back({0.0, settings.width});
  for (int k = 1; k <= settings.stones; ++k) {
    const double L = settings.step_min + (settings.step_max - settings.step_min) * uniform01(rng);
    t.stones.push_back({t.stones.back().center + L, settings.width});
  }
  return t;
}

FootstepWindow stepWindow(const Terrain& terrain, int target, double stance_x) {
  if (target < 1 || target > terrain.steps())
    throw std::invalid_argument("stepWindow: target stone must be in [1, " + std::to_string(terrain.steps()) +
                                "], got " + std::to_string(target));
  const Stone& s = terrain.stones[static_cast<std::size_t>(target)];
  return {s.lo() - stance_x, s.hi() - stance_x};
}

}  // namespace rcbf::walking

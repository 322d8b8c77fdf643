#pragma once
// Stepping-stone terrain of the paper's experiment (section V; docs/rabbit.md section 7, our choice of geometry):
// stone 0 is under the initial stance foot at x = 0; stone k >= 1 is centred at X_k = X_(k-1) + L_k,
// L_k ~ U[step_min, step_max], all of width `width`. Drawn from a seed, identically on every machine.
#include <cstdint>
#include <random>
#include <vector>

#include "rcbf/walking/stance/footstep_barriers.hpp"

namespace rcbf::walking {

// A uniform double in [0, 1) from one raw 64-bit draw: the top 53 bits times 2^-53. std::mt19937_64's raw
// sequence is fixed by the C++ standard (unlike std::uniform_real_distribution), so this is portable.
double uniform01(std::mt19937_64& rng);

// SplitMix64 finaliser of (seed, stream): a well-mixed 64-bit seed for an independent stream (e.g. run index).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

struct TerrainSettings {
  int stones = 10;          // stepping stones after the start stone (= steps to walk)
  double step_min = 0.35;   // m, least distance between consecutive stone centres
  double step_max = 0.55;   // m, largest distance between consecutive stone centres
  double width = 0.05;      // m, stone width along x
};

// Throws std::invalid_argument naming the field if a setting is out of range.
void validate(const TerrainSettings& settings);

struct Stone {
  double center = 0.0;  // m, world x
  double width = 0.0;   // m
  double top = 0.0;     // m, world z of the top surface (vertical faces down to the floor); 0 on flat terrain
  double lo() const { return center - 0.5 * width; }
  double hi() const { return center + 0.5 * width; }
  bool contains(double x) const { return x >= lo() && x <= hi(); }
};

// stones[0] is the start stone (centre 0), stones[1..n] the targets of steps 1..n.
struct Terrain {
  std::uint64_t seed = 0;
  std::vector<Stone> stones;
  int steps() const { return static_cast<int>(stones.size()) - 1; }
  double meanStepLength() const;  // m, mean distance between consecutive centres
};

// The terrain of a seed: L_k = step_min + (step_max - step_min) * uniform01, k = 1..stones.
Terrain makeTerrain(const TerrainSettings& settings, std::uint64_t seed);

// Landing window of the step onto stone `target` (>= 1) from a stance foot at world x `stance_x`:
// the target stone's edges measured from the stance foot (l_min, l_max of docs/rabbit.md section 7).
FootstepWindow stepWindow(const Terrain& terrain, int target, double stance_x);

}  // namespace rcbf::walking

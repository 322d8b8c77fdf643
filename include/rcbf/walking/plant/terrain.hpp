#pragma once
// Stepping-stone terrain of the paper's experiment (section V; docs/rabbit.md section 7, our choice of geometry):
// stone 0 is under the initial stance foot at x = 0; stone k >= 1 is centred at X_k = X_(k-1) + L_k,
// L_k ~ U[step_min, step_max], all of width `width`. Drawn from a seed, identically on every machine.
// Stones at different heights (docs/rabbit.md section 7, "Heights"): the top of stone 0 is z = 0 and
// top_k = top_(k-1) + dh_k, dh_k ~ U[height_min, height_max] from a stream of its own (deriveSeed(seed, 11)), drawn
// only when that range is not [0, 0], so a flat terrain's stones are bit for bit those of the flat experiment; with
// drift_max > 0 a top beyond |top_k| <= drift_max is reflected back into it (top := +-2 drift_max - top). A `stairs`
// terrain is deterministic: stair_up steps of +stair_rise, then steps of -stair_rise, all of length
// (step_min + step_max) / 2. Under a terrain with heights the stones stand on a floor at world z = `floor`.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "rcbf/walking/stance/footstep_barriers.hpp"

namespace rcbf::walking {

// A uniform double in [0, 1) from one raw 64-bit draw: the top 53 bits times 2^-53. std::mt19937_64's raw
// sequence is fixed by the C++ standard (unlike std::uniform_real_distribution), so this is portable.
double uniform01(std::mt19937_64& rng);

// SplitMix64 finaliser of (seed, stream): a well-mixed 64-bit seed for an independent stream (e.g. run index).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

enum class TerrainKind {
  Stones,  // random step lengths (and heights when the height range is not [0, 0])
  Stairs,  // fixed step length, stair_up steps up then down
};
// "stones", "stairs"; parseTerrainKind returns false on another name.
const char* toString(TerrainKind kind);
bool parseTerrainKind(const std::string& name, TerrainKind& kind);

// The largest height change of one step the settings accept (m); the gait library covers -0.20..+0.20 m.
inline constexpr double kHeightChangeMax = 0.25;

struct TerrainSettings {
  TerrainKind kind = TerrainKind::Stones;
  int stones = 10;          // stepping stones after the start stone (= steps to walk)
  double step_min = 0.35;   // m, least distance between consecutive stone centres
  double step_max = 0.55;   // m, largest distance between consecutive stone centres
  double width = 0.05;      // m, stone width along x
  double height_min = 0.0;  // m, least top_k - top_(k-1) (stones)
  double height_max = 0.0;  // m, largest top_k - top_(k-1) (stones)
  double drift_max = 0.0;   // m, bound on |top_k - top_0| by reflection (stones); 0: none
  int stair_up = 5;         // steps up before the stairs go down (stairs)
  double stair_rise = 0.10; // m, the height of each stair (stairs)
  double floor = -2.0;      // m, world z of the floor under the stones (a terrain with heights)

  // Whether the stones' tops may differ (stairs, or a height range that is not [0, 0]).
  bool hasHeights() const { return kind == TerrainKind::Stairs || height_min != 0.0 || height_max != 0.0; }
  // The lowest top the settings can give (m): the floor must be below it.
  double lowestPossibleTop() const;
};

// Throws std::invalid_argument naming the field if a setting is out of range: height_min <= height_max, both within
// +-kHeightChangeMax, drift_max (when > 0) at least the largest |height| of one step, stair_rise within
// (0, kHeightChangeMax], every possible top above the floor.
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
  bool heights = false;  // TerrainSettings::hasHeights(): the plants model the stones' faces and the floor
  double floor = 0.0;    // m, world z of the floor between the stones (heights); 0 on flat terrain
  int steps() const { return static_cast<int>(stones.size()) - 1; }
  double meanStepLength() const;  // m, mean distance between consecutive centres
  double maxHeightChange() const;  // m, the largest |top_k - top_(k-1)| (0 on flat terrain)
  // The stone whose top spans world x (edges included), -1 when x is between stones.
  int stoneAt(double x) const;
  // World z of the surface under world x: the top of the stone there, else the floor (heights) or 0 (flat).
  double surfaceAt(double x) const;
};

// The terrain of a seed: L_k = step_min + (step_max - step_min) * uniform01, k = 1..stones, from
// std::mt19937_64(seed); with a height range, dh_k = height_min + (height_max - height_min) * uniform01 from
// std::mt19937_64(deriveSeed(seed, 11)). Stairs: no draw (the seed is recorded only).
Terrain makeTerrain(const TerrainSettings& settings, std::uint64_t seed);

// Landing window of the step onto stone `target` (>= 1) from a stance foot at world x `stance_x`:
// the target stone's edges measured from the stance foot (l_min, l_max of docs/rabbit.md section 7), its top above
// the stance stone's (stone target - 1: height), and, on a terrain with heights, the stance stone's front edge from
// the stance foot (stance_front; 1e300 on flat terrain).
FootstepWindow stepWindow(const Terrain& terrain, int target, double stance_x);

}  // namespace rcbf::walking

#pragma once
// Draws from the declared uncertainty set of an experiment config (experiment_config.hpp: load mass interval,
// load position interval, per-link relative errors; the terrain ranges are drawn by makeTerrain from the same run
// seed). A draw is a function of the run seed alone (campaign.hpp: run seed = deriveSeed(campaign seed, run
// index)), so it is the same for any worker count and `rcbf walk --draw --seed <run seed>` repeats it. The draw
// sets up the TRUE plant only; the controllers keep the nominal model (they know the set, never the draw).
#include "rcbf/walking/robot/biped.hpp"
#include "rcbf/walking/config/experiment_config.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace rcbf::walking {

// One truth of the set.
struct TruthDraw {
  double load = 0.0;                    // kg
  std::optional<double> load_position;  // m from the hip; none = the torso COM (the paper's set)
  walking::LinkErrors link_errors;        // relative errors, walking::LinkErrors order
  // The MuJoCo plant's contact of this run (config.contact declared: the drawn parameters, the undeclared ones the
  // config's `plant:` values); none = the config's `plant:` contact (the set declares no contact).
  std::optional<ContactParameters> contact;
};

// The draw of a run seed. Independent streams of mt19937_64 (so that adding a dimension to the set does not move
// the others): load = load_min + (load_max - load_min) U with U from deriveSeed(seed, 1) (the paper's campaign
// draw, unchanged); load position = min + (max - min) U from deriveSeed(seed, 2) when the config declares a
// range, else the config's fixed position; link errors e = -E + 2 E U for the 15 numbers (links torso, femur_1,
// femur_2, tibia_1, tibia_2; for each mass, inertia, com; E the config's half-width) from deriveSeed(seed, 3),
// drawn only when the config declares link errors (all zero otherwise); the contact (config.contact) from
// deriveSeed(seed, 21), drawn only when the config declares one: four U in the order time constant, damping ratio,
// friction, foot radius, each parameter min + (max - min) U of its own U when declared (so declaring one more does not
// move the others), the config's `plant:` value when not.
TruthDraw drawTruth(std::uint64_t run_seed, const ExperimentConfig& config);

// The true plant's model options of a draw (with the config's rotor-inertia option).
walking::Options truthOptions(const TruthDraw& draw, const ExperimentConfig& config);

// FNV-1a 64 over the bit patterns of the 15 link errors, in order: a compact record of a link draw (runs.csv
// column link_hash, 16 hex digits). All-zero errors hash to linkErrorsHash({}).
std::uint64_t linkErrorsHash(const walking::LinkErrors& errors);
std::string hexHash(std::uint64_t hash);

}  // namespace rcbf::walking

#pragma once
// Files of one run (`rcbf walk`): trajectory.csv, impacts.csv, summary.json.
#include "rcbf/walking/walk/walk.hpp"

#include <string>

namespace rcbf::walking {

// trajectory.csv: one row per control sample (t, step, gait, stance_x, q, dq, u, F, N, N/(m g), F/N, swing foot
// l_f h_f, g1 g2 g3 h1 h2 h3, V, fallback, slip, contacts, then the plant's key points in the world frame
// <point>_x, <point>_z for stance_foot, stance_knee, hip, swing_knee, swing_foot, torso_top: WalkSample::world).
// Requires a recorded run (WalkOptions::record).
void writeTrajectoryCsv(const WalkResult& result, double nominal_mass, double gravity, const std::string& path);
// impacts.csv: one row per landing (step, t, foot_x, stone_lo, stone_hi, step_length, margin, inside, valid, gait).
void writeImpactsCsv(const WalkResult& result, const std::string& path);
// summary.json: success; failure reason, time, step, value, limit, margin; every landing against its stone;
// min h1..h3 and g1..g3, min N/(m g), max |F/N|, max |u|; QP fallbacks; config, seed, load, model options, version;
// for a recorded run the barrier circles (barrierCirclesJson) and whether they are rows of the controller's QP.
std::string summaryJson(const WalkResult& result, const ExperimentConfig& config);
// The footstep barrier circles of a recorded run (docs/rabbit.md section 6, footstep_barriers.hpp), a JSON array
// with one entry each time the monitor's barrier window changes (a new step or stance foot): its first sample's
// time t, step, stance_x (m, world), the inset window l_min, l_max and the circles O1 (keep the swing foot
// inside: g1), O2, O3 (outside: g2, g3) as {name, cx, cz, r, keep}, centres relative to the stance foot (m).
std::string barrierCirclesJson(const WalkResult& result, const ExperimentConfig& config);

}  // namespace rcbf::walking

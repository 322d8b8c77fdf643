#pragma once
// The campaign's walks: a run's draw as a walk's options, a finished walk as its line of runs.csv, and the workers
// that walk them (one Walker each).
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/walk/walk.hpp"

namespace rcbf::walking {

// The options of the walk that repeats run `draw` under `controller` (`rcbf walk --config FILE --campaign-seed S
// --run I` walks exactly these).
WalkOptions walkOptions(const RunDraw& draw, ControllerKind controller);

// The campaign's line for a run.
RunRecord toRunRecord(const WalkResult& result, const RunDraw& draw);

// A WorkerFactory for runCampaign: the setup of `config` for the controller kinds `kinds` is loaded here, once, and
// shared by the workers; each worker owns one Walker (its walks' controllers, QP solvers, plants). Throws
// rcbf::InputError on bad files.
WorkerFactory walkWorkers(const ExperimentConfig& config, const std::vector<ControllerKind>& kinds);

}  // namespace rcbf::walking

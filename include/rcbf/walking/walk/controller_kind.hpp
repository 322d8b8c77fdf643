#pragma once
// The controllers of the experiment, by the one name a user gives them (CLI flags, campaign and stress controller
// lists, runs.csv, summary.json, Python): the one table of names and the one map to the control layer's QP form.
//   nominal     (A) CBF-CLF-QP with contact constraints (eq. 18), footstep barriers h1, h2, h3
//   robust      (B) robust CBF-CLF-QP with robust constraints (eq. 59), footstep barriers h1, h2, h3
//   clf         CLF-QP with contact constraints (eq. 13), no footstep barriers (ablation)
//   robust-clf  robust CLF-QP (eq. 42) with nominal contact constraints, no footstep barriers (ablation)
//   adaptive    (B), plus an online load estimate that picks each step's gait from the gait grid
//               (config.adaptive, load_estimator.hpp, gait_library.hpp); the QP rows are those of (B)
#include "rcbf/control/controller.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rcbf::walking {

enum class ControllerKind { Nominal, Robust, Clf, RobustClf, Adaptive };

// How a walk chooses each step's gait (gait_policy.hpp):
//   Library       the blend of the step-length library for the distance to the next stone
//   LoadEstimate  the blend of the gait grid (libraries by design load) for an online estimate of the torso load
enum class GaitPolicyKind { Library, LoadEstimate };

// "nominal", "robust", "clf", "robust-clf", "adaptive".
const char* toString(ControllerKind kind);
// The kind named `name`, or nothing.
std::optional<ControllerKind> parseControllerKind(const std::string& name);
// Throws rcbf::InputError("controller: expected nominal, robust, clf, robust-clf or adaptive, got '...'").
ControllerKind controllerKindFromString(const std::string& name);
// The kinds of a comma-separated list ("nominal,robust"), in order; throws rcbf::InputError("FIELD: expected
// nominal, robust, clf, robust-clf or adaptive, got 'NAME'") for an unknown name (duplicates are the caller's check).
std::vector<ControllerKind> parseControllerList(const std::string& text, const std::string& field);
// "nominal,robust" (the inverse).
std::string joinControllerList(const std::vector<ControllerKind>& kinds);
// All kinds, in the table's order.
const std::vector<ControllerKind>& controllerKinds();
// "nominal, robust, clf, robust-clf or adaptive" (for messages and --help).
std::string controllerKindNames();

// The QP of a kind (the only map from kind to control::Mode): Nominal eq. (13/18), RobustClf eq. (42),
// Robust eq. (59).
control::Mode controlMode(ControllerKind kind);
// The footstep barriers h1-h3 are rows of the QP: nominal, robust, adaptive.
bool usesFootstepBarriers(ControllerKind kind);
// The QP is robust (needs the uncertainty bounds): controlMode(kind) != Mode::Nominal.
bool isRobust(ControllerKind kind);
// How the kind's walks choose each step's gait.
GaitPolicyKind gaitPolicy(ControllerKind kind);

}  // namespace rcbf::walking

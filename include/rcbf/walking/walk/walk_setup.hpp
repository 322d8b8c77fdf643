#pragma once
// What every walk of one experiment config shares, loaded once and immutable (shared by the threads of a campaign,
// as Crocoddyl's shooting problem is built once and solved many times): the model file's description, the
// controllers' nominal model, the gait library, the gait grid and the uncertainty bounds when a controller kind
// needs them, and per controller kind the QP's dimensions, settings and bounds. Each walk makes its own data from
// it (controller workspaces, step models, plant, monitor: walk.hpp).
#include "rcbf/control/controller.hpp"
#include "rcbf/walking/config/bounds_file.hpp"
#include "rcbf/walking/config/experiment_config.hpp"
#include "rcbf/walking/gait/gait_library.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"
#include "rcbf/walking/walk/controller_kind.hpp"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace rcbf::walking {

// The controller settings of a kind from the config's tuning (the same for all kinds except the QP form,
// controlMode(kind)): RES-CLF eps (eq. 9), slack weights (eqs. 13, 42), one barrier setting (exponential or
// reciprocal CBF, gamma, eq. 17) per barrier row, VIOL form (eq. 48). The torque bounds are added by
// RabbitControlModel::applyTorqueBounds.
control::ControllerSettings controllerSettings(const ExperimentConfig& config, ControllerKind kind, int n_barriers);
// The nominal control model's contact rows (eqs. 60-61 with the config's design margins) and torque limit.
RabbitControlSettings rabbitControlSettings(const ExperimentConfig& config);

// What a controller of one kind is made of: control::Controller(dims, settings, bounds).
struct ControllerSpec {
  control::Dimensions dims;
  control::ControllerSettings settings;
  control::UncertaintyBounds bounds;
};

struct WalkSetup {
  // The config (validated) and the description of its model file; nominal = the description without load.
  WalkSetup(const ExperimentConfig& config, Description description);

  ExperimentConfig config;
  Description description;
  Rabbit nominal;  // the controllers' model: no load
  GaitLibrary library;
  std::optional<StepHeightLibrary> heights;  // config.height_gaits, when it names a folder
  std::optional<GaitGrid> grid;      // when a kind uses GaitPolicyKind::LoadEstimate
  // config.height_gaits.grid, when it names a folder and a kind uses GaitPolicyKind::LoadEstimate.
  std::optional<StepHeightGrid> height_grid;
  std::optional<BoundsFile> bounds;  // when a kind is robust
  std::map<ControllerKind, ControllerSpec> controllers;

  // The spec of `kind`; throws std::logic_error when the setup was not made for it.
  const ControllerSpec& controller(ControllerKind kind) const;
  bool has(ControllerKind kind) const { return controllers.count(kind) != 0; }
  std::vector<ControllerKind> kinds() const;
};

// Reads the config's model, gait files and, as the kinds need them, the gait grid and the bounds (paths resolved
// by rcbf::resolveDataPath); `bounds` replaces the config's bounds file. Throws rcbf::InputError on bad files.
std::shared_ptr<const WalkSetup> loadWalkSetup(const ExperimentConfig& config, const std::vector<ControllerKind>& kinds,
                                               const std::optional<BoundsFile>& bounds = std::nullopt);

}  // namespace rcbf::walking

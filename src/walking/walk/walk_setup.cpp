// The immutable setup of a config's walks.
#include "rcbf/walking/walk/walk_setup.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"

#include <stdexcept>
#include <utility>

namespace rcbf::walking {

control::ControllerSettings controllerSettings(const ExperimentConfig& cfg, ControllerKind kind, int n_barriers) {
  control::ControllerSettings s;
  s.mode = controlMode(kind);
  s.eps = cfg.controller.eps;
  s.p = cfg.controller.p;
  s.p1 = cfg.controller.p1;
  s.p2 = cfg.controller.p2;
  control::BarrierSettings b;
  b.kind = cfg.controller.reciprocal ? control::BarrierKind::Reciprocal : control::BarrierKind::Exponential;
  b.gamma = cfg.controller.gamma;
  s.barriers.assign(static_cast<std::size_t>(n_barriers), b);
  s.viol = cfg.controller.viol_variables;
  return s;
}

RabbitControlSettings rabbitControlSettings(const ExperimentConfig& cfg) {
  RabbitControlSettings rs;
  rs.min_normal_fraction = cfg.controller.contact_normal_min;
  rs.friction = cfg.controller.contact_friction;
  rs.pull_mass = cfg.controller.contact_pull_mass;
  rs.torque_limit = cfg.controller.torque_limit;
  return rs;
}

WalkSetup::WalkSetup(const ExperimentConfig& cfg, Description d)
    : config(cfg), description(std::move(d)), nominal(description, Options{0.0, cfg.load_position, cfg.rotor_inertia}) {
  config.validate();
  config.validateFor(description);
}

const ControllerSpec& WalkSetup::controller(ControllerKind kind) const {
  const auto it = controllers.find(kind);
  if (it == controllers.end())
    throw std::logic_error(std::string("WalkSetup: not made for the controller ") + toString(kind));
  return it->second;
}

std::vector<ControllerKind> WalkSetup::kinds() const {
  std::vector<ControllerKind> k;
  for (const auto& [kind, spec] : controllers) k.push_back(kind);
  return k;
}

namespace {

// The QP of `kind` on the setup's model: its dimensions (with or without the footstep barrier rows: each step
// builds its own model on its gait and stone), settings with the torque bounds, and bounds (zero unless robust).
ControllerSpec controllerSpec(const WalkSetup& w, ControllerKind kind) {
  const RabbitControlSettings rs = rabbitControlSettings(w.config);
  RabbitControlModel m(w.nominal, w.library.gaits()[0].gait, rs);
  if (usesFootstepBarriers(kind))
    m.addBarrier(std::make_shared<const FootstepStanceBarrier>(w.config.barriers, w.config.controller.gamma_b,
                                                               kNominalStone));
  ControllerSpec spec;
  spec.dims = m.dimensions();
  spec.settings = controllerSettings(w.config, kind, spec.dims.n_barriers);
  m.applyTorqueBounds(spec.settings);
  spec.bounds = isRobust(kind) ? boundsFor(*w.bounds, spec.dims) : control::UncertaintyBounds::zero(spec.dims);
  return spec;
}

}  // namespace

std::shared_ptr<const WalkSetup> loadWalkSetup(const ExperimentConfig& cfg, const std::vector<ControllerKind>& kinds,
                                               const std::optional<BoundsFile>& bounds) {
  Description model = loadModel(rcbf::resolveDataPath(cfg.model));
  cfg.validate();
  cfg.validateFor(model);  // before the nominal model is built on it: the config's key is named
  auto w = std::make_shared<WalkSetup>(cfg, std::move(model));
  w->bounds = bounds;
  std::vector<GaitFile> gaits;
  for (const auto& f : cfg.gaits.files) gaits.push_back(loadGait(rcbf::resolveDataPath(f)));
  w->library = GaitLibrary(std::move(gaits));
  if (!cfg.height_gaits.folder.empty())
    w->heights = StepHeightLibrary::load(rcbf::resolveDataPath(cfg.height_gaits.folder), cfg.height_gaits.min,
                                         cfg.height_gaits.max);
  for (ControllerKind k : kinds) {
    if (isRobust(k) && !w->bounds) w->bounds = loadBoundsFile(rcbf::resolveDataPath(cfg.bounds));
    if (gaitPolicy(k) == GaitPolicyKind::LoadEstimate && !w->grid)
      w->grid = GaitGrid::load(rcbf::resolveDataPath(cfg.adaptive.grid), cfg.adaptive.masses, cfg.adaptive.positions);
    if (gaitPolicy(k) == GaitPolicyKind::LoadEstimate && !cfg.height_gaits.grid.empty() && !w->height_grid)
      w->height_grid = StepHeightGrid::load(rcbf::resolveDataPath(cfg.height_gaits.grid), cfg.height_gaits.masses,
                                            cfg.height_gaits.min, cfg.height_gaits.max);
  }
  for (ControllerKind k : kinds) w->controllers.emplace(k, controllerSpec(*w, k));
  return w;
}

}  // namespace rcbf::walking

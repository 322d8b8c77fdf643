// One stepping-stone run: true plant (loaded RABBIT) under a controller built on the nominal model.
#include "rcbf/walking/experiment/walk.hpp"

#include "rcbf/control/controller.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/experiment/bounds_rabbit.hpp"
#include "rcbf/walking/experiment/plant.hpp"
#include "rcbf/walking/robot/load_estimator.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>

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
  s.viol = true;
  return s;
}

RabbitControlSettings rabbitControlSettings(const ExperimentConfig& cfg) {
  RabbitControlSettings rs;
  rs.min_normal_fraction = cfg.controller.contact_normal_min;
  rs.friction = cfg.controller.contact_friction;
  rs.torque_limit = cfg.controller.torque_limit;
  return rs;
}

struct Walker::Impl {
  ExperimentConfig config;
  walking::Description description;
  Rabbit nominal;
  GaitLibrary library;
  std::optional<GaitGrid> grid;  // loaded when the adaptive controller first runs
  // The controllers' dimensions and torque bounds, with the footstep barriers and without (each step builds its
  // own model on its gait).
  std::unique_ptr<RabbitControlModel> with_barriers, without_barriers;
  std::map<ControllerKind, std::unique_ptr<control::Controller>> controllers;
  std::optional<BoundsFile> bounds;

  explicit Impl(const ExperimentConfig& cfg)
      : config(cfg),
        description(walking::loadModel(rcbf::resolveDataPath(cfg.model))),
        nominal(description, walking::Options{0.0, cfg.load_position, cfg.rotor_inertia}) {
    config.validate();
    const RabbitControlSettings rs = rabbitControlSettings(config);
    std::vector<GaitFile> gaits;
    for (const auto& f : config.gaits.files) gaits.push_back(loadGait(rcbf::resolveDataPath(f)));
    library = GaitLibrary(std::move(gaits));
    with_barriers = std::make_unique<RabbitControlModel>(nominal, library.gaits()[0].gait, rs);
    // Dimensions only: each step builds its barrier on the next stone's window (beginStep).
    with_barriers->addBarrier(
        std::make_shared<const FootstepStanceBarrier>(config.barriers, config.controller.gamma_b, kNominalStone));
    without_barriers = std::make_unique<RabbitControlModel>(nominal, library.gaits()[0].gait, rs);
  }

  control::Controller& controller(ControllerKind kind) {
    auto it = controllers.find(kind);
    if (it != controllers.end()) return *it->second;
    const RabbitControlModel& m = usesFootstepBarriers(kind) ? *with_barriers : *without_barriers;
    const control::Dimensions dims = m.dimensions();
    control::ControllerSettings s = controllerSettings(config, kind, dims.n_barriers);
    m.applyTorqueBounds(s);
    control::UncertaintyBounds b = control::UncertaintyBounds::zero(dims);
    if (isRobust(kind)) {
      if (!bounds) bounds = loadBoundsFile(rcbf::resolveDataPath(config.bounds));
      b = boundsFor(*bounds, dims);
    }
    auto c = std::make_unique<control::Controller>(dims, s, b);
    return *controllers.emplace(kind, std::move(c)).first->second;
  }

  const GaitGrid& gaitGrid() {
    if (!grid) grid = GaitGrid::load(rcbf::resolveDataPath(config.adaptive.grid), config.adaptive.masses, config.adaptive.positions);
    return *grid;
  }
};

Walker::Walker(const ExperimentConfig& config) : impl_(std::make_unique<Impl>(config)) {}
Walker::~Walker() = default;
Walker::Walker(Walker&&) noexcept = default;
Walker& Walker::operator=(Walker&&) noexcept = default;
const ExperimentConfig& Walker::config() const { return impl_->config; }
const std::vector<GaitFile>& Walker::gaits() const { return impl_->library.gaits(); }
const GaitLibrary& Walker::library() const { return impl_->library; }
const Rabbit& Walker::nominal() const { return impl_->nominal; }
int Walker::selectGait(double distance) const { return impl_->library.closest(distance); }
void Walker::setBounds(const BoundsFile& bounds) {
  impl_->bounds = bounds;
  impl_->controllers.clear();
}

namespace {

// The sampled feedback: evaluates the active nominal model, runs the QP controller.
class Feedback final {
 public:
  Feedback(control::Controller& c, const control::Dimensions& dims)
      : ctrl_(c), terms_(dims), x_(Eigen::VectorXd::Zero(kNx)) {}
  // The model of the step (it must outlive its use here) and a new data object for it.
  void setModel(const RabbitControlModel* m) {
    model_ = m;
    data_ = m->createData();
  }
  // The torques at the sample (t, x).
  Vec4 compute(double t, const Vec10& x) {
    if (before) before(t, x);
    x_ = x;  // the AffineSystem interface's vector, kept allocated
    model_->evaluate(*data_, x_, terms_);
    last_ = &ctrl_.compute(terms_);
    if (last_->fallback != control::Fallback::None) ++fallbacks;
    if (on_step) on_step(ctrl_);
    return last_->u;
  }
  const control::ControlResult* last() const { return last_; }
  long fallbacks = 0;
  std::function<void(const control::Controller&)> on_step;
  // Called at every sample before the model is evaluated (the adaptive controller's estimator and gait switch;
  // it may call setModel).
  std::function<void(double t, const Vec10& x)> before;

 private:
  control::Controller& ctrl_;
  control::AffineTerms terms_;
  Eigen::VectorXd x_;
  const RabbitControlModel* model_ = nullptr;
  std::unique_ptr<control::SystemData> data_;
  const control::ControlResult* last_ = nullptr;
};

}  // namespace

WalkResult Walker::walk(const WalkOptions& options) {
  Impl& I = *impl_;
  const auto wall0 = std::chrono::steady_clock::now();
  if (!(options.load >= 0.0 && options.load <= 100.0))
    throw std::invalid_argument("load: expected a value in [0, 100] kg, got " + std::to_string(options.load));
  WalkResult res;
  res.options = options;
  res.terrain = makeTerrain(I.config.terrain, options.seed);
  walking::Options truth_options{options.load, options.load_position ? options.load_position : I.config.load_position,
                               I.config.rotor_inertia, options.link_errors};
  const Rabbit truth(I.description, truth_options);
  res.load_position = truth_options.loadPosition(I.description);
  // Different errors on the two legs make the plant asymmetric: after each impact the other leg is the stance leg,
  // i.e. the plant is the mirrored model (the controllers never know: they keep the nominal model).
  std::optional<Rabbit> mirror;
  if (options.link_errors.any()) {
    truth_options.link_errors = options.link_errors.mirrored();
    mirror.emplace(I.description, truth_options);
  }
  const Rabbit* truth_mirror = mirror ? &*mirror : nullptr;
  PlantSetup setup;
  setup.truth = &truth;
  setup.mirror = truth_mirror;
  setup.impact_friction = I.config.failure.friction;
  setup.rtol = 1e-8;
  setup.atol = 1e-9;
  setup.max_events = res.terrain.steps() + 1;
  setup.config = I.config.plant;
  if (options.plant) setup.config.kind = *options.plant;
  const std::unique_ptr<Plant> plant = makePlant(setup);
  res.plant = plant->name();
  WalkMonitor monitor(plant->kinematics(), res.terrain, I.config, I.nominal.totalMass());
  std::optional<Rabbit> oracle;
  if (options.model_load)
    oracle.emplace(I.description, walking::Options{*options.model_load, res.load_position, I.config.rotor_inertia});
  const Rabbit& ctrl_rabbit = oracle ? *oracle : I.nominal;
  const bool barriers = usesFootstepBarriers(options.controller);
  // A fresh controller per walk: its QP warm start must not carry over from the previous run, so that a run's
  // result does not depend on which runs the same worker did before (campaign results identical for any J).
  I.controllers.erase(options.controller);
  control::Controller& ctrl = I.controller(options.controller);
  Feedback feedback(ctrl, (barriers ? I.with_barriers : I.without_barriers)->dimensions());
  feedback.on_step = options.on_control_step;

  int gait = 0;
  double dtheta_plus = 0.0;
  std::unique_ptr<RabbitControlModel> step_model;
  std::shared_ptr<const FootstepStanceBarrier> step_barrier;  // the footstep barriers of the step (its stone)

  // The adaptive controller: a load estimate from the measured motion picks the gaits from the grid (and, with
  // estimated_model, the controller's model); before the first estimate, the design load of the declared set.
  const bool adaptive = options.controller == ControllerKind::Adaptive;
  const AdaptiveSettings& A = I.config.adaptive;
  const GaitGrid* grid = adaptive ? &I.gaitGrid() : nullptr;
  std::optional<LoadEstimator> estimator;
  if (adaptive) estimator.emplace(I.description, I.config.rotor_inertia);
  // Two variables, not a structured binding: the lambdas below capture them (clang 14, the fuzz build's compiler,
  // cannot capture a structured binding).
  const std::pair<double, double> design = designLoad(I.config, I.description.torso.com);
  double est_mass = design.first, est_position = design.second;
  if (adaptive && A.oracle) est_mass = options.load, est_position = res.load_position;
  std::unique_ptr<Rabbit> step_rabbit;  // the estimated model (estimated_model)
  double step_distance = 0.0, now = 0.0;
  bool have_previous = false, switched = false;
  double t_previous = 0.0;
  Vec10 x_previous = Vec10::Zero();

  auto gaitForStep = [&](double distance, double& dp) {
    return grid ? grid->gaitFor(distance, est_mass, est_position, dp) : I.library.gaitFor(distance, dp);
  };
  auto useGait = [&](const Gait& g) {
    std::unique_ptr<Rabbit> r;
    if (adaptive && A.estimated_model)
      r = std::make_unique<Rabbit>(I.description, walking::Options{est_mass, est_position, I.config.rotor_inertia});
    auto m = std::make_unique<RabbitControlModel>(r ? *r : ctrl_rabbit, g, rabbitControlSettings(I.config));
    if (barriers) m->addBarrier(step_barrier);
    feedback.setModel(m.get());
    step_model = std::move(m);  // the old model (which refers to the old step_rabbit) goes first
    if (r) step_rabbit = std::move(r);
  };
  auto updateEstimate = [&](double t) {
    if (!adaptive) return;
    if (!A.oracle && estimator->samples() > 0) {
      const LoadEstimate e = estimator->estimate(A.masses.front(), A.masses.back());
      est_mass = e.mass;
      est_position = e.position;
    }
    res.load_choices.push_back({t, est_mass, est_position, estimator->samples()});
  };

  // A step's gait: the library gait (or blend) for the distance to the next stone; after an impact, started at
  // the post-impact state x+ when config.controller.post_impact_correction.
  auto beginStep = [&](const Vec10* x_plus) {
    const int target = monitor.stepsDone() + 1;
    if (target > res.terrain.steps()) return;
    const double distance = res.terrain.stones[static_cast<std::size_t>(target)].center - monitor.stanceX();
    step_distance = distance;
    have_previous = false;  // no estimator interval across an impact
    updateEstimate(now);
    gait = I.library.closest(distance);
    res.gait_per_step.push_back(gait);
    step_barrier = std::make_shared<const FootstepStanceBarrier>(I.config.barriers, I.config.controller.gamma_b,
                                                                 stepWindow(res.terrain, target, monitor.stanceX()));
    Gait step_gait = gaitForStep(distance, dtheta_plus);
    if (x_plus && I.config.controller.post_impact_correction) startGaitAt(step_gait, *x_plus);
    res.step_gaits.push_back(step_gait);
    useGait(step_gait);
  };
  if (adaptive)
    feedback.before = [&](double t, const Vec10& x) {
      if (have_previous && t > t_previous && feedback.last())
        estimator->addInterval(x_previous, x, Vec4(feedback.last()->u), t - t_previous);
      have_previous = true;
      t_previous = t;
      x_previous = x;
      // Mid-step switch in the first step: the estimate's gait from the current phase on, started at the current
      // state (y = y' = 0), replaces the design load's.
      if (A.mid_step_switch && !A.oracle && !switched && monitor.stepsDone() == 0 && t >= A.estimate_after) {
        switched = true;
        updateEstimate(t);
        double dp = 0.0;
        Gait g = gaitForStep(step_distance, dp);
        const double theta = phaseAngle(g.phase, x.head<5>());
        if (theta > g.phase.theta_plus && theta < g.phase.theta_minus) {
          g = restrictGait(g, theta);
          if (startGaitAt(g, x)) {
            res.step_gaits.back() = g;
            useGait(g);
          }
        }
      }
    };
  beginStep(nullptr);

  // Start on the first step's gait surface, just after an impact, at its phase velocity.
  const Vec10 x0 = surfaceState(step_model->gait(), step_model->gait().phase.theta_plus, dtheta_plus);

  // The sample loop (zero-order hold): at each sample the controller reads the plant's state; the plant holds the
  // input until the next sample of the clock t_anchor + k T, or (rigid) until a touch-down, after which the clock
  // restarts at the touch-down; the monitor checks the sample with the contact of the interval that followed it.
  const double T = I.config.control_period, t_final = I.config.failure.time_limit;
  RabbitWorkspace record_ws(plant->kinematics());
  plant->reset(0.0, x0, monitor.stanceX());
  double t_anchor = 0.0, t_end = 0.0;
  long k = 0, samples = 0;
  int events = 0;
  enum class End { Monitor, Simulation, InvalidImpact, TimeLimit } end = End::TimeLimit;
  std::string end_message;
  // The controller's state (config.controller.project_velocity): a moving stance foot's velocity removed by the
  // projection onto the pinned constraint, on the nominal model (the controller's own; the rigid plant's foot is
  // pinned, its state passes unchanged).
  RabbitWorkspace estimate_ws(I.nominal);
  auto controllerState = [&](const Vec10& measured) {
    return I.config.controller.project_velocity
               ? pinnedProjection(I.nominal, estimate_ws, measured, plant->stanceFootVelocity())
               : measured;
  };
  while (true) {
    const double t = plant->time();
    const Vec10 x = controllerState(plant->state());
    const Vec4 u = feedback.compute(t, x);
    ++samples;
    t_end = t;
    if (monitor.failure() || monitor.finished()) {
      end = End::Monitor;
      break;
    }
    ++k;
    const PlantStep st = plant->advance(u, std::min(t_anchor + static_cast<double>(k) * T, t_final));
    const bool ok = monitor.sample(t, x, u, st.contact);
    if (options.record) {
      WalkSample s;
      s.t = t;
      s.step = monitor.stepsDone();
      s.gait = gait;
      s.stance_x = monitor.stanceX();
      s.x = x;
      s.u = u;
      s.lambda = st.contact.force;
      s.slip = st.contact.slip;
      s.stance_contact = !st.contact.lifted;
      s.swing_contact = st.contact.swing_contact;
      s.footstep = monitor.footstep(x);
      s.swing = swingFoot(plant->kinematics(), record_ws, x).p;
      s.world = points(plant->kinematics(), record_ws, x.head<kNq>());
      const Vec2 shift = Vec2(s.stance_x + s.slip, 0.0) - s.world.stance_foot;
      for (Vec2* p : {&s.world.stance_foot, &s.world.stance_knee, &s.world.hip, &s.world.swing_knee,
                      &s.world.swing_foot, &s.world.torso_top, &s.world.com})
        *p += shift;
      const control::ControlResult* r = feedback.last();
      s.V = r ? r->V : 0.0;
      s.fallback = r ? static_cast<int>(r->fallback) : 0;
      res.trajectory.push_back(s);
    }
    if (!ok) {
      end = End::Monitor;
      break;
    }
    t_end = st.t;
    if (st.status == PlantStep::Status::Failure) {
      end = End::Simulation;
      end_message = st.message;
      break;
    }
    if (st.impact_end && !monitor.impactEnd(*st.impact_end)) {
      end = End::Monitor;
      break;
    }
    if (st.touchdown) {
      now = st.touchdown->t;
      // x+ of the post-impact correction: the state measured when the stance switched (the plant's state now).
      if (monitor.impact(*st.touchdown)) {
        const Vec10 x_plus = controllerState(st.touchdown->x_plus);
        beginStep(&x_plus);
      }
      if (st.status == PlantStep::Status::Stopped) {
        end = End::InvalidImpact;
        end_message = st.touchdown->reason;
        break;
      }
      if (++events >= setup.max_events) break;
      t_anchor = plant->time();
      k = 0;
    } else if (st.t >= t_final) {
      break;
    }
  }
  res.sim_time = t_end;
  res.control_steps = samples;
  res.qp_fallbacks = feedback.fallbacks;
  if (!monitor.failure() && !monitor.finished()) {
    if (end == End::Simulation)
      monitor.fail({FailureReason::Simulation, t_end, monitor.stepsDone(), 0, 0, -1, end_message});
    else if (end == End::InvalidImpact)
      monitor.fail({FailureReason::InvalidImpact, t_end, monitor.stepsDone(), 0, 0, -1, end_message});
    else
      monitor.fail({FailureReason::TimeLimit, t_end, monitor.stepsDone(), t_end, t_final,
                    -static_cast<double>(res.terrain.steps() - monitor.stepsDone()),
                    std::to_string(monitor.stepsDone()) + " of " + std::to_string(res.terrain.steps()) +
                        " steps in " + std::to_string(t_final) + " s"});
  }
  res.failure = monitor.failure();
  res.success = !res.failure.has_value();
  res.landings = monitor.landings();
  res.extremes = monitor.extremes();
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace rcbf::walking

// One stepping-stone run: the true plant (loaded RABBIT) under a controller built on the nominal model.
#include "rcbf/walking/walk/walk.hpp"

#include "rcbf/walking/plant/plant_kind.hpp"
#include "rcbf/walking/stance/footstep_stance_barrier.hpp"
#include "rcbf/walking/stance/rabbit_control_model.hpp"
#include "rcbf/walking/walk/sensing.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace rcbf::walking {

Walker::Walker(std::shared_ptr<const WalkSetup> setup) : setup_(std::move(setup)) {
  if (!setup_) throw std::invalid_argument("Walker: no setup");
}
Walker::Walker(const ExperimentConfig& config) : setup_(loadWalkSetup(config, {})), own_(true) {}
Walker::~Walker() = default;
Walker::Walker(Walker&&) noexcept = default;
Walker& Walker::operator=(Walker&&) noexcept = default;

void Walker::setBounds(const BoundsFile& bounds) {
  setup_ = loadWalkSetup(setup_->config, setup_->kinds(), bounds);
  own_ = true;
}

namespace {

// The sampled feedback: evaluates the step's control model at the sample, runs the QP controller.
class Feedback final {
 public:
  Feedback(const ControllerSpec& spec, std::function<void(const control::Controller&)> on_step, WalkProfile* profile)
      : ctrl_(spec.dims, timed(spec.settings, profile != nullptr), spec.bounds), terms_(spec.dims),
        x_(Eigen::VectorXd::Zero(kNx)), on_step_(std::move(on_step)), profile_(profile) {}
  // The model of the step (it must outlive its use here) and a new data object for it.
  void setModel(const RabbitControlModel* m) {
    model_ = m;
    data_ = m->createData();
  }
  // The torques at the sample (t, x).
  Vec4 compute(const Vec10& x) {
    x_ = x;  // the AffineSystem interface's vector, kept allocated
    if (profile_) {
      evaluateTimed();
    } else {
      model_->evaluate(*data_, x_, terms_);
      last_ = &ctrl_.compute(terms_);
    }
    if (last_->fallback != control::Fallback::None) ++fallbacks;
    if (on_step_) on_step_(ctrl_);
    return last_->u;
  }
  const control::ControlResult* last() const { return last_; }
  long fallbacks = 0;

 private:
  static control::ControllerSettings timed(control::ControllerSettings s, bool on) {
    s.timing = on;
    return s;
  }
  // The model's terms and the controller, timed apart (WalkOptions::profile).
  void evaluateTimed() {
    const auto t0 = std::chrono::steady_clock::now();
    model_->evaluate(*data_, x_, terms_);
    const auto t1 = std::chrono::steady_clock::now();
    last_ = &ctrl_.compute(terms_);
    const auto t2 = std::chrono::steady_clock::now();
    profile_->model += std::chrono::duration<double>(t1 - t0).count();
    profile_->compute += std::chrono::duration<double>(t2 - t1).count();
    const control::ControlTiming& c = last_->timing;
    control::ControlTiming& p = profile_->controller;
    p.validate += c.validate;
    p.terms += c.terms;
    p.build += c.build;
    p.solve += c.solve;
    p.finish += c.finish;
  }

  control::Controller ctrl_;  // fresh per walk: no QP warm start carries over from another run
  control::AffineTerms terms_;
  Eigen::VectorXd x_;
  std::function<void(const control::Controller&)> on_step_;
  WalkProfile* profile_;
  const RabbitControlModel* model_ = nullptr;
  std::unique_ptr<control::SystemData> data_;
  const control::ControlResult* last_ = nullptr;
};

// The true plant of a draw: the loaded model and, when the link errors differ between the legs, its mirror (after
// each impact the other leg is the stance leg; the controllers never know: they keep the nominal model).
struct Truth {
  Truth(const WalkSetup& s, const WalkOptions& o)
      : options{o.load, o.load_position ? o.load_position : s.config.load_position, s.config.rotor_inertia,
                o.link_errors},
        model(s.description, options) {
    if (o.link_errors.any()) {
      Options m = options;
      m.link_errors = o.link_errors.mirrored();
      mirror.emplace(s.description, m);
    }
  }
  Options options;
  Rabbit model;
  std::optional<Rabbit> mirror;
};

// The config a walk's plant and monitor see: the config with the draw's contact in its `plant:` section.
ExperimentConfig withContact(const ExperimentConfig& c, const WalkOptions& o) {
  ExperimentConfig out = c;
  if (o.contact) applyContact(out.plant.mujoco, *o.contact);
  return out;
}

enum class End { Monitor, Simulation, InvalidImpact, TimeLimit };

// One walk's data: the plant, the monitor, the feedback and the step being tracked.
class Walk {
 public:
  Walk(const WalkSetup& s, const WalkOptions& o, WalkResult& res)
      : s_(s), o_(o), res_(res), truth_(s, o), plant_(makePlant(plantSetup())),
        monitor_(plant_->kinematics(), res.terrain, withContact(s.config, o),
                 s.nominal.totalMass()),
        barriers_(usesFootstepBarriers(o.controller)),
        feedback_(s.controller(o.controller), o.on_control_step, o.profile ? &res.profile : nullptr),
        record_ws_(plant_->kinematics()), estimate_ws_(s.nominal) {
    res_.plant = s.config.plant.kind;
    res_.load_position = truth_.options.loadPosition(s.description);
    res_.contact = o.contact ? *o.contact : contactOf(s.config.plant.mujoco);
    if (o.model_load) oracle_.emplace(s.description, Options{*o.model_load, res_.load_position, s.config.rotor_inertia});
    policy_ = makeGaitPolicy(gaitPolicy(o.controller), s, {o.load, res_.load_position});
    const SensingSettings& ss = s.config.sensing;
    res_.sensing = drawSensing(o.seed, ss, s.config.terrain);
    if (ss.measures()) sensors_.emplace(ss, res_.sensing, s.nominal, s.config.control_period);
    if (ss.delay > 0 || ss.actuator_lag > 0 || ss.actuator_gain > 0)
      actuators_.emplace(ss, res_.sensing, s.config.controller.torque_limit);
  }
  End run(double& t_end, std::string& message);
  void finish(End end, double t_end, const std::string& message);

 private:
  PlantSetup plantSetup() const;
  void beginStep(const Vec10* x_plus);
  void useGait(const Gait& g);
  Vec4 control(double t, const Vec10& x);
  Vec10 controllerState(const Vec10& measured);
  Vec10 touchdownState(const Touchdown& td);
  const Terrain& previewed(int target);
  void record(double t, const Vec10& x, const Vec4& u, const PlantStep& st);
  const Vec10* read_ = nullptr;  // what the controller read at the sample (record)
  Vec4 command_ = Vec4::Zero();
  std::optional<End> afterInterval(const PlantStep& st, std::string& message);
  // WalkOptions::profile: adds the time since the last lap to `part` (no clock read when off).
  void lap(double& part) {
    if (!o_.profile) return;
    const auto now = std::chrono::steady_clock::now();
    part += std::chrono::duration<double>(now - lap_).count();
    lap_ = now;
  }
  void restartLap() {
    if (o_.profile) lap_ = std::chrono::steady_clock::now();
  }
  std::chrono::steady_clock::time_point lap_;

  const WalkSetup& s_;
  const WalkOptions& o_;
  WalkResult& res_;
  Truth truth_;
  std::unique_ptr<Plant> plant_;
  WalkMonitor monitor_;
  std::optional<Rabbit> oracle_;  // WalkOptions::model_load
  bool barriers_;
  Feedback feedback_;
  std::unique_ptr<GaitPolicy> policy_;
  RabbitWorkspace record_ws_, estimate_ws_;
  // The sensing model (config sensing:, sensing.hpp): none when off (the controller reads the plant's state and its
  // torque reaches the joints as computed). seen_: the terrain as previewed (perception).
  std::optional<Sensors> sensors_;
  std::optional<MotorPath> actuators_;
  Terrain seen_;
  // The step being tracked: its gait's closest library index, post-impact phase velocity, barrier (its stone),
  // control model and (estimated model) the model it is built on.
  int gait_ = 0;
  double dtheta_plus_ = 0.0, now_ = 0.0;
  std::shared_ptr<const FootstepStanceBarrier> step_barrier_;
  std::unique_ptr<RabbitControlModel> step_model_;
  std::unique_ptr<Rabbit> step_rabbit_;
  // The zero-order hold's clock: samples at t_anchor + k T, restarted at every touch-down.
  double t_anchor_ = 0.0;
  long k_ = 0, samples_ = 0;
  int events_ = 0;
};

PlantSetup Walk::plantSetup() const {
  PlantSetup p;
  p.truth = &truth_.model;
  p.terrain = &res_.terrain;
  p.mirror = truth_.mirror ? &*truth_.mirror : nullptr;
  p.impact_friction = s_.config.failure.friction;
  p.rtol = 1e-8;
  p.atol = 1e-9;
  p.max_events = res_.terrain.steps() + 1;
  p.config = s_.config.plant;
  if (o_.contact) applyContact(p.config.mujoco, *o_.contact);
  return p;
}

// A step's gait: the policy's for the distance to the next stone; after an impact, started at the post-impact
// state x+ when config.controller.post_impact_correction.
void Walk::beginStep(const Vec10* x_plus) {
  const int target = monitor_.stepsDone() + 1;
  if (target > res_.terrain.steps()) return;
  const Terrain& seen = previewed(target);
  const double distance = seen.stones[static_cast<std::size_t>(target)].center - monitor_.stanceX();
  gait_ = s_.library.closest(distance);
  res_.gait_per_step.push_back(gait_);
  const FootstepWindow window = stepWindow(seen, target, monitor_.stanceX());
  step_barrier_ = std::make_shared<const FootstepStanceBarrier>(s_.config.barriers, s_.config.controller.gamma_b,
                                                                window);
  Gait g = policy_->stepGait(now_, distance, window, dtheta_plus_);
  if (x_plus && s_.config.controller.post_impact_correction) startGaitAt(g, *x_plus);
  res_.step_gaits.push_back(g);
  useGait(g);
}

// The terrain the step is planned on: the true one, or (perception) the true one with the target stone moved by its
// drawn error (its centre, and its top on a terrain with heights); the stance stone is the true one (landed on).
const Terrain& Walk::previewed(int target) {
  if (!s_.config.sensing.perceives()) return res_.terrain;
  seen_ = res_.terrain;
  Stone& stone = seen_.stones[static_cast<std::size_t>(target)];
  const std::array<double, 2>& e = res_.sensing.stone_error[static_cast<std::size_t>(target)];
  stone.center += e[0];
  stone.top += e[1];
  return seen_;
}

void Walk::useGait(const Gait& g) {
  std::unique_ptr<Rabbit> r = policy_->controllerModel();
  auto m = std::make_unique<RabbitControlModel>(r ? *r : oracle_ ? *oracle_ : s_.nominal, g,
                                                rabbitControlSettings(s_.config));
  if (barriers_) m->addBarrier(step_barrier_);
  feedback_.setModel(m.get());
  step_model_ = std::move(m);  // the old model (which refers to the old step_rabbit_) goes first
  if (r) step_rabbit_ = std::move(r);
}

// The torques at the sample: the policy may switch the gait first (adaptive), then the QP.
Vec4 Walk::control(double t, const Vec10& x) {
  const control::ControlResult* last = feedback_.last();
  const Vec4 held = last ? Vec4(last->u) : Vec4::Zero();
  if (std::optional<Gait> g = policy_->atSample(t, x, last ? &held : nullptr, monitor_.stepsDone())) {
    res_.step_gaits.back() = *g;
    useGait(*g);
  }
  lap(res_.profile.policy);
  return feedback_.compute(x);
}

// The controller's state (config.controller.project_velocity): a moving stance foot's velocity removed by the
// projection onto the pinned constraint, on the nominal model (the controller's own; the rigid plant's foot is
// pinned, its state passes unchanged).
Vec10 Walk::controllerState(const Vec10& measured) {
  return s_.config.controller.project_velocity
             ? pinnedProjection(s_.nominal, estimate_ws_, measured, plant_->stanceFootVelocity())
             : measured;
}

// The post-impact state the controller starts the next step from: the plant's, or the sensors' estimate of it.
Vec10 Walk::touchdownState(const Touchdown& td) {
  const Vec10 x_plus = controllerState(td.x_plus);
  return sensors_ ? sensors_->touchdown(s_.nominal, estimate_ws_, td.x_minus, x_plus, td.foot_z - monitor_.stanceZ())
                  : x_plus;
}

void Walk::record(double t, const Vec10& x, const Vec4& u, const PlantStep& st) {
  WalkSample s;
  s.t = t;
  s.step = monitor_.stepsDone();
  s.gait = gait_;
  s.stance_x = monitor_.stanceX();
  s.x = x;
  s.u = u;
  s.x_read = read_ ? *read_ : x;
  s.u_command = command_;
  s.lambda = st.contact.force;
  s.slip = st.contact.slip;
  s.stance_contact = !st.contact.lifted;
  s.swing_contact = st.contact.swing_contact;
  s.footstep = monitor_.footstep(x);
  s.swing = swingFoot(plant_->kinematics(), record_ws_, x).p;
  s.world = points(plant_->kinematics(), record_ws_, x.head<kNq>());
  const Vec2 shift = Vec2(s.stance_x + s.slip, monitor_.stanceZ()) - s.world.stance_foot;
  for (Vec2* p : {&s.world.stance_foot, &s.world.stance_knee, &s.world.hip, &s.world.swing_knee,
                  &s.world.swing_foot, &s.world.torso_top, &s.world.com})
    *p += shift;
  const control::ControlResult* r = feedback_.last();
  s.V = r ? r->V : 0.0;
  s.fallback = r ? static_cast<int>(r->fallback) : 0;
  res_.trajectory.push_back(s);
}

// After the plant held the input over one interval: the end of the walk if it ends there, else none (a touch-down
// starts the next step and restarts the sample clock).
std::optional<End> Walk::afterInterval(const PlantStep& st, std::string& message) {
  if (st.status == PlantStep::Status::Failure) {
    message = st.message;
    return End::Simulation;
  }
  if (st.impact_end && !monitor_.impactEnd(*st.impact_end)) return End::Monitor;
  if (!st.touchdown) return st.t >= s_.config.failure.time_limit ? std::optional<End>(End::TimeLimit) : std::nullopt;
  now_ = st.touchdown->t;
  // x+ of the post-impact correction: the state measured when the stance switched (the plant's state now).
  if (actuators_) actuators_->touchdown();  // the legs are relabelled: the motors' commands swap with them
  const Vec10 x_plus = touchdownState(*st.touchdown);  // (the sensors restart at every touch-down)
  if (monitor_.impact(*st.touchdown)) beginStep(&x_plus);
  if (st.status == PlantStep::Status::Stopped) {
    message = st.touchdown->reason;
    return End::InvalidImpact;
  }
  if (++events_ >= res_.terrain.steps() + 1) return End::TimeLimit;
  t_anchor_ = plant_->time();
  k_ = 0;
  return std::nullopt;
}

// The sample loop (zero-order hold): at each sample the controller reads the plant's state (or the sensors' reading
// of it); the plant holds the input (or what the actuators make of it) until the next sample of the clock, or
// (rigid) until a touch-down; the monitor checks the sample's true state and the torque that reached the joints
// with the contact of the interval that followed it. Returns how the walk ended and when (t_end).
End Walk::run(double& t_end, std::string& message) {
  restartLap();
  beginStep(nullptr);
  // Start on the first step's gait surface, just after an impact, at its phase velocity.
  const Vec10 x0 = surfaceState(step_model_->gait(), step_model_->gait().phase.theta_plus, dtheta_plus_);
  const double T = s_.config.control_period, t_final = s_.config.failure.time_limit;
  plant_->reset(0.0, x0, monitor_.stanceX());
  lap(res_.profile.step);
  while (true) {
    const double t = plant_->time();
    const Vec10 x = controllerState(plant_->state());
    read_ = sensors_ ? &sensors_->read(t, x) : &x;
    lap(res_.profile.read);
    const double control0 = o_.profile ? res_.profile.policy + res_.profile.model + res_.profile.compute : 0.0;
    const Vec4 u = control(t, *read_);
    if (o_.profile) {  // (the model's terms and compute() were timed inside)
      restartLap();
      res_.profile.control_per_sample.push_back(res_.profile.policy + res_.profile.model + res_.profile.compute -
                                                control0);
    }
    if (sensors_) sensors_->commanded(u);
    command_ = u;
    ++samples_;
    t_end = t;
    if (monitor_.failure() || monitor_.finished()) return End::Monitor;
    ++k_;
    const double t_stop = std::min(t_anchor_ + static_cast<double>(k_) * T, t_final);
    const Vec4 applied = actuators_ ? actuators_->apply(u, t_stop - t) : u;
    lap(res_.profile.read);
    const PlantStep st = plant_->advance(applied, t_stop);
    if (actuators_) actuators_->held(st.t - t);
    lap(res_.profile.plant);
    const bool ok = monitor_.sample(t, x, applied, st.contact);
    lap(res_.profile.monitor);
    if (o_.record) record(t, x, applied, st);
    lap(res_.profile.record);
    if (!ok) return End::Monitor;
    t_end = st.t;
    const std::optional<End> end = afterInterval(st, message);
    lap(res_.profile.step);
    if (end) return *end;
  }
}

// The result's failure when the monitor saw none (the simulation failed, an invalid impact, the time limit), and
// the run's totals.
void Walk::finish(End end, double t_end, const std::string& message) {
  res_.sim_time = t_end;
  res_.control_steps = samples_;
  res_.qp_fallbacks = feedback_.fallbacks;
  const double t_final = s_.config.failure.time_limit;
  if (!monitor_.failure() && !monitor_.finished()) {
    const int done = monitor_.stepsDone(), steps = res_.terrain.steps();
    if (end == End::Simulation)
      monitor_.fail({FailureReason::Simulation, t_end, done, 0, 0, -1, message});
    else if (end == End::InvalidImpact)
      monitor_.fail({FailureReason::InvalidImpact, t_end, done, 0, 0, -1, message});
    else
      monitor_.fail({FailureReason::TimeLimit, t_end, done, t_end, t_final, -static_cast<double>(steps - done),
                     std::to_string(done) + " of " + std::to_string(steps) + " steps in " + std::to_string(t_final) +
                         " s"});
  }
  res_.failure = monitor_.failure();
  res_.success = !res_.failure.has_value();
  res_.landings = monitor_.landings();
  res_.extremes = monitor_.extremes();
  res_.load_choices = policy_->loadChoices();
  if (sensors_) res_.sensing_stats = sensors_->stats();
  if (o_.profile) {
    res_.profile.samples = samples_;
    res_.profile.plant_work = plant_->work();
  }
}

}  // namespace

WalkResult Walker::walk(const WalkOptions& options) {
  const auto wall0 = std::chrono::steady_clock::now();
  checkLoadMass(options.load, "load");
  if (!setup_->has(options.controller)) {
    if (!own_) throw std::logic_error(std::string("Walker: the shared setup has no ") + toString(options.controller));
    std::vector<ControllerKind> kinds = setup_->kinds();
    kinds.push_back(options.controller);
    setup_ = loadWalkSetup(setup_->config, kinds, setup_->bounds);
  }
  WalkResult res;
  res.options = options;
  res.terrain = makeTerrain(setup_->config.terrain, options.seed);
  Walk w(*setup_, options, res);
  double t_end = 0.0;
  std::string message;
  const End end = w.run(t_end, message);
  w.finish(end, t_end, message);
  res.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace rcbf::walking

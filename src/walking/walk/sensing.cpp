// The walk's sensing and actuation model (sensing.hpp).
#include "rcbf/walking/walk/sensing.hpp"

#include <algorithm>
#include <cmath>

namespace rcbf::walking {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

Vec4 relabelTorques(const Vec4& u) { return Vec4(u[1], u[0], u[3], u[2]); }

Sensors::Sensors(const SensingSettings& settings, const SensingDraw& draw, const Rabbit& model, double T)
    : s_(settings), model_(&model), ws_(model), bias_(draw.torso_bias),
      noise_rms_(settings.torso_noise_deg * kDeg),
      step_(settings.encoder_counts > 0 ? 2.0 * 3.14159265358979323846 / settings.encoder_counts : 0.0), T_(T),
      gains_(hybrid::alphaBetaGains(settings.observer_bandwidth, T)), noise_(deriveSeed(draw.seed, 25)),
      filter_(settings.velocity_filter), commands_(settings.delay) {}

Vec5 Sensors::readAngles(const Vec5& q) {
  Vec5 r;
  for (int i = 0; i < 4; ++i) {
    const double n = s_.encoder_noise > 0.0 ? s_.encoder_noise * standardNormal(noise_) : 0.0;
    r[i] = hybrid::quantise(q[i] + n, step_);
  }
  r[4] = q[4] + bias_ + (noise_rms_ > 0.0 ? noise_rms_ * standardNormal(noise_) : 0.0) - bias_hat_;
  return r;
}

void Sensors::start(const Vec5& q, const Vec5& v) {
  filter_.reset(q, v);
  estimate_ << q, v;
  started_ = true;
  restart_ = false;
}

// The model's motion over dt under the held torque u: q + dt v + dt^2/2 a, v + dt a, a = ddq(q, v, u).
void Sensors::propagate(const Rabbit& model, RabbitWorkspace& ws, Vec10& x, const Vec4& u, double dt) {
  const Vec5 a = acceleration(model, ws, x, u);
  x.head<kNq>() += dt * x.tail<kNq>() + (0.5 * dt * dt) * a;
  x.tail<kNq>() += dt * a;
}

// The observer's prediction over dt under the held torque, then its correction by the read angles y.
void Sensors::observe(const Vec5& y, double dt) {
  propagate(*model_, ws_, estimate_, held_, dt);
  const Vec5 r = y - estimate_.head<kNq>();
  estimate_.head<kNq>() += gains_.alpha * r;
  estimate_.tail<kNq>() += (gains_.beta / T_) * r;
}

// x_ = x^ predicted over the d commands already sent, one control period each.
void Sensors::predictAhead() {
  for (int j = 0; j < commands_.delay(); ++j) propagate(*model_, ws_, x_, commands_.upcoming(j), T_);
}

const Vec10& Sensors::read(double t, const Vec10& x) {
  const Vec5 q = readAngles(x.head<kNq>());
  const bool observer = s_.estimator == SensingSettings::Estimator::Observer;
  if (!s_.estimate_velocity) {
    x_ << q, x.tail<kNq>();
  } else if (!started_ || restart_) {
    start(q, started_ ? v_plus_ : Vec5(x.tail<kNq>()));
    x_ = estimate_;
  } else if (observer) {
    observe(q, t - t_prev_);
    x_ = estimate_;
    if (s_.predict && held_started_) predictAhead();
  } else {
    x_.head<kNq>() = q;
    x_.tail<kNq>() = filter_.update(q, t - t_prev_);
  }
  t_prev_ = t;
  stats_.max_angle_error = std::max(stats_.max_angle_error, (x_.head<kNq>() - x.head<kNq>()).cwiseAbs().maxCoeff());
  stats_.max_velocity_error =
      std::max(stats_.max_velocity_error, (x_.tail<kNq>() - x.tail<kNq>()).cwiseAbs().maxCoeff());
  return x_;
}

void Sensors::commanded(const Vec4& u) {
  if (!held_started_) {
    commands_.fill(u);
    held_started_ = true;
  }
  held_ = commands_.push(u);
}

Vec10 Sensors::touchdown(const Rabbit& model, RabbitWorkspace& ws, const Vec10& x_minus, const Vec10& x_plus,
                         double dz) {
  commands_.apply([](const Vec4& u) { return relabelTorques(u); });
  held_ = relabelTorques(held_);
  Vec10 e;
  if (!s_.estimate_velocity) {
    e << readAngles(x_plus.head<kNq>()), x_plus.tail<kNq>();
    return e;
  }
  Vec10 before;
  before << readAngles(x_minus.head<kNq>()), x_.tail<kNq>();
  if (s_.estimate_bias) {
    const SwingFoot f = swingFoot(model, ws, before);
    const double d = (f.p[1] - dz) / f.J(1, 4);
    const double b = bias_hat_ + d;
    bias_hat_ += (b - bias_hat_) / static_cast<double>(++bias_samples_);
    before[4] -= bias_hat_ - (b - d);  // the reading with the new estimate subtracted instead of the old one
  }
  e = impactMap(model, ws, before).x_plus;
  v_plus_ = e.tail<kNq>();
  restart_ = true;
  return e;
}

MotorPath::MotorPath(const SensingSettings& settings, const SensingDraw& draw, double torque_limit)
    : delay_(settings.delay), lag_(settings.actuator_lag), limit_(torque_limit) {
  for (int i = 0; i < 4; ++i) gain_[i] = 1.0 + draw.gain_error[static_cast<std::size_t>(i)];
}

Vec4 MotorPath::apply(const Vec4& u, double h) {
  if (!started_) {
    delay_.fill(u);
    lag_.reset(u);
    started_ = true;
  }
  delayed_ = delay_.push(u);
  const Vec4 m = lag_.hold(delayed_, h);
  return gain_.cwiseProduct(m).cwiseMax(-limit_).cwiseMin(limit_);
}

void MotorPath::held(double h) { lag_.advance(delayed_, h); }

void MotorPath::touchdown() {
  delay_.apply([](const Vec4& u) { return relabelTorques(u); });
  lag_.output() = relabelTorques(lag_.output());
  delayed_ = relabelTorques(delayed_);
  gain_ = relabelTorques(gain_);
}

}  // namespace rcbf::walking

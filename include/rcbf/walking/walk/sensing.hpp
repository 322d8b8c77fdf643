#pragma once
// The sensing and actuation model of one walk (config `sensing:`, walking/config/sensing_config.hpp;
// docs/sensing.md): between the true plant and the controller. Built from the sampled-data signal models of
// hybrid/sampled_io.hpp; allocation-free per sample. The true plant is never changed: Sensors make what the
// controller reads from the plant's state, MotorPath what reaches the joints from the controller's command.
#include "rcbf/hybrid/sampled_io.hpp"
#include "rcbf/walking/config/sensing_config.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <random>

namespace rcbf::walking {

// What the controller's view of the state missed over a walk (for runs.csv; the plant's state as the reference).
struct SensingStats {
  double max_angle_error = 0.0;     // rad, max over samples and the five angles of |q_read - q|
  double max_velocity_error = 0.0;  // rad/s, max over samples and the five rates of |dq_read - dq|
};

// The encoders (q31, q32, q41, q42: quantise(q + e n) with n ~ N(0, 1)), the IMU (q1 + bias + s n) and the
// controller's state from them (settings.estimate_velocity; else the read angles and the plant's rates):
//   difference  the read angles and the filtered backward difference of them (DifferenceFilter);
//   observer    x^ = [q^; v^] predicted over the held interval dt by the controller's model,
//                 a = ddq(q^, v^, u) (rabbit.hpp acceleration, u the command held over it: the command of d samples
//                 before, the declared delay), q- = q^ + dt v^ + dt^2/2 a, v- = v^ + dt a,
//               and corrected by the read angles y: q^ = q- + alpha (y - q-), v^ = v- + beta / T (y - q-), with
//               the gains of hybrid::alphaBetaGains(bandwidth, T): a critically damped error of that bandwidth on
//               what the model does not predict (the load, the motor lag and gain errors), the noise filtered with
//               it. The held torque u is the command of d samples before (the declared delay).
//               predict: the controller's state is x^ predicted d samples on (the same model and integration)
//               with the commands already sent, the state at the sample its torque is applied from.
// bias (settings.estimate_bias): at every touch-down both feet are on their stones, so the swing foot's height
// above the stance foot is the stones' height difference dz; with the angles read there, y, one Newton step on the
// torso angle gives the bias still in the reading, d = (h_f(y) - dz) / (dh_f / dq1) (rabbit.hpp swingFoot); the
// estimate b^ is the running mean of the touch-downs' b^ + d, subtracted from every torso reading.
// Both start at the first sample's read angles and true rates (the robot was standing still or walking with a
// converged estimate). The noise stream is mt19937_64(deriveSeed(run seed, 25)), read in the order q31, q32, q41,
// q42, q1 at every reading.
class Sensors {
 public:
  // model: the controller's model (the observer's prediction and the impact map); T: the control period.
  Sensors(const SensingSettings& settings, const SensingDraw& draw, const Rabbit& model, double T);
  // What the controller reads at the sample at time t of the true state x.
  const Vec10& read(double t, const Vec10& x);
  // The command of the sample just read (the observer's input, after the declared delay).
  void commanded(const Vec4& u);
  // A touch-down (the legs relabelled): the estimate of the post-impact state, the impact map of the controller's
  // model on [the angles read at the impact (x_minus); the rates estimated so far] (rates estimated), else the read
  // angles and the plant's rates of x_plus. The next read restarts the difference filter from this estimate's rates.
  // dz: the height of the landing stone's top above the stance stone's (0 on flat terrain).
  Vec10 touchdown(const Rabbit& model, RabbitWorkspace& ws, const Vec10& x_minus, const Vec10& x_plus, double dz);
  double biasEstimate() const { return bias_hat_; }
  const SensingStats& stats() const { return stats_; }

 private:
  Vec5 readAngles(const Vec5& q);

  void observe(const Vec5& y, double dt);
  static void propagate(const Rabbit& model, RabbitWorkspace& ws, Vec10& x, const Vec4& u, double dt);
  void predictAhead();
  void start(const Vec5& q, const Vec5& v);

  SensingSettings s_;
  const Rabbit* model_;
  RabbitWorkspace ws_;
  double bias_ = 0.0, noise_rms_ = 0.0, step_ = 0.0, T_;
  double bias_hat_ = 0.0;  // the IMU bias estimate (estimate_bias)
  int bias_samples_ = 0;
  hybrid::AlphaBeta gains_;
  std::mt19937_64 noise_;
  hybrid::DifferenceFilter<5> filter_;
  hybrid::DelayLine<4> commands_;
  Vec4 held_ = Vec4::Zero();  // the command held over the interval that follows the last sample
  bool held_started_ = false;
  Vec10 estimate_ = Vec10::Zero();  // the observer's x^
  bool started_ = false, restart_ = false;
  double t_prev_ = 0.0;
  Vec5 v_plus_ = Vec5::Zero();
  Vec10 x_ = Vec10::Zero();
  SensingStats stats_;
};

// The command's way to the joints: the delay line (d samples), the first-order lag (its held interval's mean,
// FirstOrderLag::hold) and the motors' gain errors, then the motor's torque limit. The delay line and the lag start
// at the first command (the robot was walking before the first sample).
class MotorPath {
 public:
  MotorPath(const SensingSettings& settings, const SensingDraw& draw, double torque_limit);
  // The torque held over the interval of length h that starts at this sample, for the command u of this sample.
  Vec4 apply(const Vec4& u, double h);
  // The interval actually held (shorter than h when a touch-down ended it): the lag's state moves over it.
  void held(double h);
  // A touch-down: the legs are relabelled (rabbit.hpp relabel), so the held commands and the motors' gains swap
  // with them (the motors belong to the legs, not to the stance and swing roles).
  void touchdown();

 private:
  hybrid::DelayLine<4> delay_;
  hybrid::FirstOrderLag<4> lag_;
  Vec4 gain_ = Vec4::Ones();
  Vec4 delayed_ = Vec4::Zero();
  double limit_ = 150.0;
  bool started_ = false;
};

// The torques of u in the relabelled legs' order: (u31, u32, u41, u42) -> (u32, u31, u42, u41).
Vec4 relabelTorques(const Vec4& u);

}  // namespace rcbf::walking

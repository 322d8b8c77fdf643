// The sensing and actuation model (walking/walk/sensing.hpp, config sensing:): its streams reproducible per run seed
// and independent of the other draws, the encoders' and the IMU's errors within their declared levels, a delay of d
// samples shifting the applied torque by exactly d samples, the motor lag's held mean, the torque limit at the motor,
// the relabelling at a touch-down, and in walks: off = the paper's walk bit for bit, perception errors within their
// bounds with the true stones at the landings.
#include "../../common/data_root.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/walk/sensing.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include <cmath>

namespace {

using namespace rcbf::walking;

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const ExperimentConfig& config() {
  static const ExperimentConfig c = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  return c;
}

const Rabbit& model() {
  static const Rabbit r(loadModel(rcbf::resolveDataPath(config().model)), Options{});
  return r;
}

SensingSettings sensors() {
  SensingSettings s;
  s.encoder_counts = 16384;
  s.encoder_noise = 1e-4;
  s.torso_noise_deg = 0.2;
  s.torso_bias_deg = 0.5;
  s.estimate_velocity = true;
  s.velocity_filter = 0.005;
  return s;
}

Vec10 state(int k) {
  Vec10 x;
  for (int i = 0; i < 10; ++i) x[i] = 0.3 * std::sin(0.01 * k + i);
  return x;
}

TEST(Sensing, ReadingsAreReproduciblePerRunSeedAndDifferBetweenSeeds) {
  const SensingSettings s = sensors();
  const SensingDraw a = drawSensing(77, s, config().terrain), b = drawSensing(77, s, config().terrain),
                    c = drawSensing(78, s, config().terrain);
  EXPECT_EQ(a.torso_bias, b.torso_bias);
  EXPECT_NE(a.torso_bias, c.torso_bias);
  Sensors sa(s, a, model(), 1e-3), sb(s, b, model(), 1e-3), sc(s, c, model(), 1e-3);
  int differ = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec10 x = state(k);
    const Vec10 ra = sa.read(k * 1e-3, x), rb = sb.read(k * 1e-3, x), rc = sc.read(k * 1e-3, x);
    EXPECT_EQ(ra, rb) << "k " << k;
    differ += ra != rc;
  }
  EXPECT_GE(differ, 199);
  // Its own streams: the truth's draw of a run is the same with the sensing model on.
  ExperimentConfig on = config();
  on.sensing = s;
  EXPECT_EQ(drawTruth(77, on).load, drawTruth(77, config()).load);
}

TEST(Sensing, EncoderAndImuErrorsAtTheirDeclaredLevels) {
  SensingSettings s;
  s.encoder_counts = 16384;
  s.torso_bias_deg = 0.5;
  const SensingDraw d = drawSensing(5, s, config().terrain);
  EXPECT_LE(std::abs(d.torso_bias), 0.5 * kDeg);
  EXPECT_GT(std::abs(d.torso_bias), 0.0);
  Sensors r(s, d, model(), 1e-3);
  const double count = 2.0 * 3.14159265358979323846 / 16384;
  double worst = 0.0;
  for (int k = 0; k < 500; ++k) {
    const Vec10 x = state(k);
    const Vec10 y = r.read(k * 1e-3, x);
    for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(y[i] - x[i]));
    EXPECT_NEAR(y[4] - x[4], d.torso_bias, 1e-15);  // no noise: the bias alone
    EXPECT_EQ(y.tail<5>(), x.tail<5>());             // rates not estimated: the plant's
  }
  EXPECT_LE(worst, 0.5 * count + 1e-15);
  EXPECT_GT(worst, 0.4 * count);
  // The IMU's noise: the sample RMS of 20000 readings within 2 % of the declared 0.2 deg.
  SensingSettings n;
  n.torso_noise_deg = 0.2;
  Sensors imu(n, drawSensing(6, n, config().terrain), model(), 1e-3);
  double sum2 = 0.0;
  const Vec10 x = state(0);
  for (int k = 0; k < 20000; ++k) sum2 += std::pow(imu.read(k * 1e-3, x)[4] - x[4], 2);
  EXPECT_NEAR(std::sqrt(sum2 / 20000) / (0.2 * kDeg), 1.0, 0.02);
}

TEST(Sensing, DelayOfDSamplesShiftsTheAppliedTorqueByExactlyD) {
  for (int d = 0; d <= 2; ++d) {
    SensingSettings s;
    s.delay = d;
    MotorPath m(s, drawSensing(1, s, config().terrain), 150.0);
    std::vector<Vec4> sent;
    for (int k = 0; k < 25; ++k) {
      const Vec4 u(k, -k, 2.0 * k, 0.5 * k);
      sent.push_back(u);
      const Vec4 a = m.apply(u, 1e-3);
      m.held(1e-3);
      EXPECT_EQ(a, sent[static_cast<std::size_t>(std::max(0, k - d))]) << "d " << d << " k " << k;
    }
  }
}

TEST(Sensing, TouchdownRelabelsTheHeldCommandsAndTheGains) {
  SensingSettings s;
  s.delay = 1;
  s.actuator_gain = 0.05;
  const SensingDraw d = drawSensing(9, s, config().terrain);
  MotorPath m(s, d, 150.0);
  const Vec4 u0(10, 20, 30, 40), u1(1, 2, 3, 4);
  m.apply(u0, 1e-3);
  m.held(1e-3);
  m.touchdown();
  const Vec4 a = m.apply(u1, 1e-3);  // u0 was computed before the touch-down: its legs are relabelled
  const Vec4 g(1 + d.gain_error[1], 1 + d.gain_error[0], 1 + d.gain_error[3], 1 + d.gain_error[2]);
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(a[i], g[i] * relabelTorques(u0)[i]);
  EXPECT_LE(d.gainErrorMax(), 0.05);
}

TEST(Sensing, LagHeldMeanAndTheTorqueLimitAtTheMotor) {
  SensingSettings s;
  s.actuator_lag = 0.003;
  s.actuator_gain = 0.05;
  const SensingDraw d = drawSensing(3, s, config().terrain);
  MotorPath m(s, d, 150.0);
  m.apply(Vec4::Zero(), 1e-3);  // the lag starts at the first command
  m.held(1e-3);
  const double h = 1e-3, Ta = 0.003;
  double y = 0.0;
  for (int k = 1; k <= 10; ++k) {
    const Vec4 a = m.apply(Vec4::Constant(100.0), h);
    const double mean = 100.0 + (y - 100.0) * Ta / h * (1.0 - std::exp(-h / Ta));
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], (1 + d.gain_error[static_cast<std::size_t>(i)]) * mean, 1e-10);
    m.held(h);
    y = 100.0 * (1.0 - std::exp(-k * h / Ta));  // the step response 1 - exp(-t / T_a)
  }
  SensingSettings g;
  g.actuator_gain = 0.05;
  SensingDraw up = drawSensing(3, g, config().terrain);
  up.gain_error = {0.05, 0.05, -0.05, 0.05};
  MotorPath p(g, up, 150.0);
  const Vec4 a = p.apply(Vec4(150.0, 100.0, 150.0, -150.0), 1e-3);
  EXPECT_EQ(a, Vec4(150.0, 105.0, 142.5, -150.0));  // the motor's limit holds after the gain error
}

// At a touch-down both feet are on the ground: the swing foot's height at the gait's pre-impact state is the
// stones' height difference, which gives the bias still in the torso reading (Sensors::touchdown).
TEST(Sensing, TouchdownEstimatesTheImuBiasFromBothFeetOnTheGround) {
  SensingSettings s;
  s.torso_bias_deg = 0.5;
  s.estimate_velocity = true;
  s.estimator = SensingSettings::Estimator::Observer;
  s.estimate_bias = true;
  SensingDraw d = drawSensing(4, s, config().terrain);
  d.torso_bias = 0.4 * kDeg;
  Walker w(config());
  const Gait& g = w.gaits()[3].gait;
  const Vec10 x_minus = surfaceState(g, g.phase.theta_minus, 1.0);
  RabbitWorkspace ws(model());
  const double dz = swingFoot(model(), ws, x_minus).p[1];  // the gait's end is on the guard: ~0
  EXPECT_NEAR(dz, 0.0, 1e-6);
  Sensors r(s, d, model(), 1e-3);
  r.read(0.0, x_minus);
  r.commanded(Vec4::Zero());
  r.touchdown(model(), ws, x_minus, x_minus, dz);
  // One Newton step on the torso angle: the bias to within its curvature, 1e-3 of itself.
  EXPECT_NEAR(r.biasEstimate(), 0.4 * kDeg, 1e-3 * 0.4 * kDeg);
  const Vec10 y = r.read(1e-3, x_minus);  // the next reading has it subtracted
  EXPECT_NEAR(y[4] - x_minus[4], 0.0, 1e-5);
  // A second touch-down: the running mean of two observations of the same bias.
  r.touchdown(model(), ws, x_minus, x_minus, dz);
  EXPECT_NEAR(r.biasEstimate(), 0.4 * kDeg, 1e-3 * 0.4 * kDeg);
}

WalkResult walkWith(const ExperimentConfig& c, bool record = true, std::uint64_t seed = 3) {
  Walker w(c);
  WalkOptions o;
  o.controller = ControllerKind::Robust;
  o.load = 15.0;
  o.seed = seed;
  o.record = record;
  return w.walk(o);
}

TEST(SensingWalk, OffIsThePapersWalkBitForBit) {
  ExperimentConfig zero = parseExperimentConfig("sensing: {delay: 0, encoders: {counts: 0}}", "<test>");
  EXPECT_FALSE(zero.sensing.enabled());
  const WalkResult a = walkWith(config()), b = walkWith(zero);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    ASSERT_EQ(a.trajectory[i].x, b.trajectory[i].x);
    ASSERT_EQ(a.trajectory[i].u, b.trajectory[i].u);
    ASSERT_EQ(a.trajectory[i].x_read, a.trajectory[i].x);
  }
  EXPECT_FALSE(b.sensing.on);
}

TEST(SensingWalk, DelayedTorqueInAWalkAndTheReadStateStatistics) {
  ExperimentConfig c = config();
  c.sensing.delay = 2;
  const WalkResult r = walkWith(c);
  ASSERT_GT(r.trajectory.size(), 100u);
  double worst_v = 0.0;
  int checked = 0;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const WalkSample& s = r.trajectory[k];
    worst_v = std::max(worst_v, (s.x_read.tail<5>() - s.x.tail<5>()).cwiseAbs().maxCoeff());
    if (k >= 2 && r.trajectory[k - 2].step == s.step) {  // no touch-down in between (it relabels the legs)
      const Vec4 cmd = r.trajectory[k - 2].u_command;
      EXPECT_EQ(s.u, cmd.cwiseMax(-150.0).cwiseMin(150.0)) << "sample " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_EQ(worst_v, 0.0);  // no sensors: the plant's state
  // With the sensors and the observer: what the walk records is what the controller read.
  ExperimentConfig o = config();
  o.sensing = sensors();
  o.sensing.estimator = SensingSettings::Estimator::Observer;
  // Terrain and draw seed 1: a walk of ten steps (the statistics are checked on any walk; seed 3's draw fails its
  // friction criterion at 20 ms, too short a walk to look at).
  const WalkResult w = walkWith(o, true, 1);
  double worst_q = 0.0;
  worst_v = 0.0;
  for (const WalkSample& s : w.trajectory) {
    worst_q = std::max(worst_q, (s.x_read.head<5>() - s.x.head<5>()).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, (s.x_read.tail<5>() - s.x.tail<5>()).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(w.trajectory.size(), 100u);
  EXPECT_DOUBLE_EQ(w.sensing_stats.max_angle_error, worst_q);
  EXPECT_DOUBLE_EQ(w.sensing_stats.max_velocity_error, worst_v);
  EXPECT_GT(worst_v, 0.0);
}

TEST(SensingWalk, PerceivedStonesWithinTheirBoundsAndTheTrueStonesAtTheLandings) {
  ExperimentConfig c = config();
  c.sensing.stone_x = 0.02;
  const WalkResult r = walkWith(c, false), exact = walkWith(config(), false);
  ASSERT_EQ(r.sensing.stone_error.size(), r.terrain.stones.size());
  EXPECT_EQ(r.sensing.stone_error[0][0], 0.0);
  double m = 0.0;
  for (const auto& e : r.sensing.stone_error) {
    EXPECT_LE(std::abs(e[0]), 0.02);
    EXPECT_EQ(e[1], 0.0);  // flat terrain: no top error
    m = std::max(m, std::abs(e[0]));
  }
  EXPECT_GT(m, 0.01);
  EXPECT_DOUBLE_EQ(r.sensing.stoneErrorMax(0), m);
  // The terrain is the true one (the plant and the monitor), and so are the stones the landings are judged on.
  ASSERT_EQ(r.terrain.stones.size(), exact.terrain.stones.size());
  for (std::size_t k = 0; k < r.terrain.stones.size(); ++k)
    EXPECT_EQ(r.terrain.stones[k].center, exact.terrain.stones[k].center);
  ASSERT_FALSE(r.landings.empty());
  for (const Landing& l : r.landings) {
    const Stone& s = r.terrain.stones[static_cast<std::size_t>(l.step)];
    EXPECT_EQ(l.stone_lo, s.lo());
    EXPECT_EQ(l.stone_hi, s.hi());
  }
  // The plan followed the previewed stones: the first step's gait is not the exact walk's.
  ASSERT_FALSE(r.step_gaits.empty());
  EXPECT_NE(r.step_gaits[0].alpha, exact.step_gaits[0].alpha);
}

}  // namespace

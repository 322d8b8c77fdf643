#pragma once
// The `sensing:` section of the experiment config (docs/sensing.md): what a real robot's controller sees and what
// reaches its joints. Off by default (every field zero): the controller reads the plant's exact state, knows every
// stone, and its torque acts at once and exactly (the paper's experiment). The true plant is never changed.
//   encoders    the four relative joint angles q31, q32, q41, q42 (rabbit.hpp) quantised to `counts` per revolution
//               (hybrid/sampled_io.hpp quantise) plus white noise of RMS `noise` (rad) per sample
//   torso       the torso angle q1 (an IMU) with white noise of RMS `noise_deg` and a constant bias ~ U[-b, b] per run
//   velocity    estimate: the controller's rates (and angles) from the read angles, never the plant's rates:
//               method `difference`: the filtered backward difference (DifferenceFilter, time constant `filter`)
//               of the read angles (the angles as read); method `observer`: the nominal model's prediction over
//               each held interval corrected by the read angles (an alpha-beta observer of bandwidth `bandwidth`,
//               walking/walk/sensing.hpp Sensors); `predict`: the observer's state predicted over the delay;
//               `bias`: the IMU's bias estimated at every touch-down from both feet on their stones
//   delay       the torque computed from sample k applied from sample k + d (0..10)
//   actuator    a first-order torque lag (time constant `lag`, 0 or >= the control period) and a torque-gain error
//               per motor and run ~ U[-gain, gain]; the torque limit holds at the motor (|u| <= torque_limit)
//   perception  the previewed stone's centre off by U[-x, x] and (terrain with heights) its top by U[-z, z], one
//               draw per stone; the true stone is used from the landing on it
// Each run draws its constants and noise from streams of its own (drawSensing), so every other draw is unchanged.
#include "rcbf/walking/plant/terrain.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace YAML {
class Node;
class Emitter;
}  // namespace YAML

namespace rcbf::walking {

struct SensingSettings {
  int encoder_counts = 0;         // counts per joint revolution; 0 = exact angles
  double encoder_noise = 0.0;     // rad RMS per sample
  double torso_noise_deg = 0.0;   // deg RMS per sample (torso.noise_deg)
  double torso_bias_deg = 0.0;    // deg, half-width of the per-run bias (torso.bias_deg)
  bool estimate_velocity = false; // the controller's rates from the filtered difference (velocity.estimate)
  double velocity_filter = 0.0;   // s, the filter's time constant T_f (velocity.filter); 0 = the raw difference
  enum class Estimator { Difference, Observer };
  Estimator estimator = Estimator::Difference;  // velocity.method: difference | observer
  double observer_bandwidth = 100.0;  // rad/s (velocity.bandwidth), the observer's error bandwidth
  // velocity.predict (observer): the controller's state is the observer's estimate predicted over the declared
  // delay, to the sample its torque is applied at (the commands already sent, through the declared lag).
  bool predict = false;
  // velocity.bias: the IMU's bias estimated at every touch-down from the kinematic constraint that both feet are on
  // their stones (walking/walk/sensing.hpp Sensors::touchdown), and subtracted from the torso reading.
  bool estimate_bias = false;
  int delay = 0;                  // samples
  double actuator_lag = 0.0;      // s, time constant; 0 = none
  double actuator_gain = 0.0;     // relative half-width of the per-motor gain error
  double stone_x = 0.0;           // m, half-width of the previewed stone's centre error (perception.x)
  double stone_z = 0.0;           // m, half-width of the previewed stone's top error (perception.z)

  // Any part on (the walk then runs the sensing model; off: the walk loop is the paper's).
  bool enabled() const;
  // What the controller reads differs from the plant's state (encoders, torso or estimated rates).
  bool measures() const {
    return encoder_counts > 0 || encoder_noise > 0 || torso_noise_deg > 0 || torso_bias_deg > 0 || estimate_velocity;
  }
  bool perceives() const { return stone_x > 0 || stone_z > 0; }
};

// Reads the section (every key optional); rcbf::InputError "SOURCE: sensing.KEY: expected ..." on an unknown key
// or a value out of range: a negative noise, bias, gain, filter or perception error; counts < 0; delay outside
// [0, 10]; an observer bandwidth outside (0, 1 / control_period]; lag neither 0 nor >= control_period (the sample clock cannot resolve a shorter one); gain >= 1.
SensingSettings parseSensing(const YAML::Node& node, const std::string& source, double control_period);
// The checks of parseSensing on settings (rcbf::InputError naming the field).
void validate(const SensingSettings& s, const std::string& source, double control_period);
void emitYaml(YAML::Emitter& e, const SensingSettings& s);  // the section's mapping, all keys
std::string toJson(const SensingSettings& s);                // the same as a JSON object

// The draw of one run (run seed = the terrain seed, campaign.hpp):
//   constants from mt19937_64(deriveSeed(seed, 24)): torso bias b U[-1, 1], then the four motors' gain errors
//     g U[-1, 1] in the order of u at the start (q31, q32, q41, q42 motors: physical motors, relabelled with the
//     legs at every impact);
//   perception from mt19937_64(deriveSeed(seed, 26)): for stones 1..n in order, the centre error then the top error
//     (U[-x, x], U[-z, z]; the top error 0 on a terrain without heights);
//   the measurement noise is a stream of its own, mt19937_64(deriveSeed(seed, 25)), read sample by sample by the
//     walk (walking/walk/sensing.hpp).
struct SensingDraw {
  bool on = false;
  std::uint64_t seed = 0;
  double torso_bias = 0.0;                       // rad
  std::array<double, 4> gain_error{0, 0, 0, 0};  // relative: the motor's torque is (1 + g) times its command
  std::vector<std::array<double, 2>> stone_error;  // per stone index (0: the start stone, no error): [dx, dz] m
  double gainErrorMax() const;
  double stoneErrorMax(int axis) const;  // max |stone_error[k][axis]|
};
SensingDraw drawSensing(std::uint64_t run_seed, const SensingSettings& settings, const TerrainSettings& terrain);

// A standard normal number from two uniform01 draws (Box-Muller; the same on every standard library).
double standardNormal(std::mt19937_64& rng);

}  // namespace rcbf::walking

// The `sensing:` section: reading, checking, writing, and each run's draw.
#include "rcbf/walking/config/sensing_config.hpp"

#include "section_reader.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

namespace rcbf::walking {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string show(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

using config_detail::Reader;

const char* estimatorName(const SensingSettings& s) {
  return s.estimator == SensingSettings::Estimator::Observer ? "observer" : "difference";
}

void need(bool ok, const std::string& source, const char* key, const std::string& expected, double got) {
  if (!ok) throw rcbf::InputError(source + ": sensing." + key + ": expected " + expected + ", got " + show(got));
}

}  // namespace

bool SensingSettings::enabled() const {
  return measures() || delay > 0 || actuator_lag > 0 || actuator_gain > 0 || perceives();
}

void validate(const SensingSettings& s, const std::string& src, double T) {
  need(s.encoder_counts >= 0, src, "encoders.counts", "an integer >= 0 (counts per revolution; 0 = exact)",
       s.encoder_counts);
  need(s.encoder_noise >= 0 && s.encoder_noise < 0.1, src, "encoders.noise", "a value in [0, 0.1) rad RMS",
       s.encoder_noise);
  need(s.torso_noise_deg >= 0 && s.torso_noise_deg < 5, src, "torso.noise_deg", "a value in [0, 5) deg RMS",
       s.torso_noise_deg);
  need(s.torso_bias_deg >= 0 && s.torso_bias_deg < 5, src, "torso.bias_deg", "a value in [0, 5) deg", s.torso_bias_deg);
  need(s.velocity_filter >= 0 && s.velocity_filter <= 0.1, src, "velocity.filter", "a value in [0, 0.1] s",
       s.velocity_filter);
  need(s.observer_bandwidth > 0 && s.observer_bandwidth <= 1.0 / T, src, "velocity.bandwidth",
       "a value in (0, " + show(1.0 / T) + "] rad/s (at most 1 / simulation.control_period)", s.observer_bandwidth);
  if (s.estimate_bias && !s.estimate_velocity)
    throw rcbf::InputError(src + ": sensing.velocity.bias: expected false unless velocity.estimate is true (the bias "
                           "is estimated by the estimator at the touch-downs)");
  need(s.delay >= 0 && s.delay <= 10, src, "delay", "an integer in [0, 10] (samples)", s.delay);
  need(s.actuator_lag == 0 || (s.actuator_lag >= T * (1 - 1e-9) && s.actuator_lag <= 1.0), src, "actuator.lag",
       "0 (none) or a time constant in [" + show(T) + ", 1] s (at least simulation.control_period)", s.actuator_lag);
  need(s.actuator_gain >= 0 && s.actuator_gain < 1, src, "actuator.gain", "a relative error in [0, 1)", s.actuator_gain);
  need(s.stone_x >= 0 && s.stone_x <= 0.1, src, "perception.x", "a value in [0, 0.1] m", s.stone_x);
  need(s.stone_z >= 0 && s.stone_z <= 0.1, src, "perception.z", "a value in [0, 0.1] m", s.stone_z);
}

SensingSettings parseSensing(const YAML::Node& n, const std::string& source, double control_period) {
  SensingSettings s;
  const Reader r{source};
  const std::string p = "sensing";
  r.keys(n, p, {"encoders", "torso", "velocity", "delay", "actuator", "perception"});
  if (const YAML::Node e = n["encoders"]) {
    r.keys(e, "sensing.encoders", {"counts", "noise"});
    r.integer(e, "sensing.encoders", "counts", s.encoder_counts);
    r.number(e, "sensing.encoders", "noise", s.encoder_noise);
  }
  if (const YAML::Node t = n["torso"]) {
    r.keys(t, "sensing.torso", {"noise_deg", "bias_deg"});
    r.number(t, "sensing.torso", "noise_deg", s.torso_noise_deg);
    r.number(t, "sensing.torso", "bias_deg", s.torso_bias_deg);
  }
  if (const YAML::Node v = n["velocity"]) {
    r.keys(v, "sensing.velocity", {"estimate", "method", "filter", "bandwidth", "predict", "bias"});
    r.boolean(v, "sensing.velocity", "predict", s.predict);
    r.boolean(v, "sensing.velocity", "bias", s.estimate_bias);
    r.boolean(v, "sensing.velocity", "estimate", s.estimate_velocity);
    r.number(v, "sensing.velocity", "filter", s.velocity_filter);
    r.number(v, "sensing.velocity", "bandwidth", s.observer_bandwidth);
    if (const YAML::Node m = v["method"]) {
      const std::string name = m.IsScalar() ? m.Scalar() : "?";
      if (name == "difference") s.estimator = SensingSettings::Estimator::Difference;
      else if (name == "observer") s.estimator = SensingSettings::Estimator::Observer;
      else yaml::fail(source, "sensing.velocity.method", "expected difference or observer, got '" + name + "'");
    }
  }
  r.integer(n, p, "delay", s.delay);
  if (const YAML::Node a = n["actuator"]) {
    r.keys(a, "sensing.actuator", {"lag", "gain"});
    r.number(a, "sensing.actuator", "lag", s.actuator_lag);
    r.number(a, "sensing.actuator", "gain", s.actuator_gain);
  }
  if (const YAML::Node q = n["perception"]) {
    r.keys(q, "sensing.perception", {"x", "z"});
    r.number(q, "sensing.perception", "x", s.stone_x);
    r.number(q, "sensing.perception", "z", s.stone_z);
  }
  validate(s, source, control_period);
  return s;
}

void emitYaml(YAML::Emitter& e, const SensingSettings& s) {
  e << YAML::BeginMap;
  e << YAML::Key << "encoders" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "counts" << YAML::Value
    << s.encoder_counts << YAML::Key << "noise" << YAML::Value << s.encoder_noise << YAML::EndMap;
  e << YAML::Key << "torso" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "noise_deg" << YAML::Value
    << s.torso_noise_deg << YAML::Key << "bias_deg" << YAML::Value << s.torso_bias_deg << YAML::EndMap;
  e << YAML::Key << "velocity" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "estimate"
    << YAML::Value << s.estimate_velocity << YAML::Key << "method" << YAML::Value << estimatorName(s)
    << YAML::Key << "filter" << YAML::Value << s.velocity_filter << YAML::Key << "bandwidth" << YAML::Value
    << s.observer_bandwidth << YAML::Key << "predict" << YAML::Value << s.predict << YAML::Key << "bias"
    << YAML::Value << s.estimate_bias << YAML::EndMap;
  e << YAML::Key << "delay" << YAML::Value << s.delay;
  e << YAML::Key << "actuator" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "lag" << YAML::Value
    << s.actuator_lag << YAML::Key << "gain" << YAML::Value << s.actuator_gain << YAML::EndMap;
  e << YAML::Key << "perception" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value
    << s.stone_x << YAML::Key << "z" << YAML::Value << s.stone_z << YAML::EndMap;
  e << YAML::EndMap;
}

std::string toJson(const SensingSettings& s) {
  nlohmann::json j;
  j["encoders"] = {{"counts", s.encoder_counts}, {"noise", s.encoder_noise}};
  j["torso"] = {{"noise_deg", s.torso_noise_deg}, {"bias_deg", s.torso_bias_deg}};
  j["velocity"] = {{"estimate", s.estimate_velocity},
                   {"method", estimatorName(s)},
                   {"filter", s.velocity_filter},
                   {"bandwidth", s.observer_bandwidth},
                   {"predict", s.predict},
                   {"bias", s.estimate_bias}};
  j["delay"] = s.delay;
  j["actuator"] = {{"lag", s.actuator_lag}, {"gain", s.actuator_gain}};
  j["perception"] = {{"x", s.stone_x}, {"z", s.stone_z}};
  return j.dump();
}

double SensingDraw::gainErrorMax() const {
  double m = 0.0;
  for (double g : gain_error) m = std::max(m, std::abs(g));
  return m;
}

double SensingDraw::stoneErrorMax(int axis) const {
  double m = 0.0;
  for (const auto& e : stone_error) m = std::max(m, std::abs(e[static_cast<std::size_t>(axis)]));
  return m;
}

double standardNormal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

SensingDraw drawSensing(std::uint64_t run_seed, const SensingSettings& s, const TerrainSettings& terrain) {
  SensingDraw d;
  if (!s.enabled()) return d;
  d.on = true;
  d.seed = run_seed;
  std::mt19937_64 c(deriveSeed(run_seed, 24));
  d.torso_bias = s.torso_bias_deg * kDeg * (2.0 * uniform01(c) - 1.0);
  for (double& g : d.gain_error) g = s.actuator_gain * (2.0 * uniform01(c) - 1.0);
  std::mt19937_64 p(deriveSeed(run_seed, 26));
  d.stone_error.assign(static_cast<std::size_t>(terrain.stones) + 1, {0.0, 0.0});
  const bool heights = terrain.hasHeights();
  for (std::size_t k = 1; k < d.stone_error.size(); ++k) {
    d.stone_error[k][0] = s.stone_x * (2.0 * uniform01(p) - 1.0);
    const double z = s.stone_z * (2.0 * uniform01(p) - 1.0);
    d.stone_error[k][1] = heights ? z : 0.0;
  }
  return d;
}

}  // namespace rcbf::walking

// The uncertainty bounds file of the robust controllers (config/bounds_15kg.yaml): YAML reader and writer.
#include "rcbf/walking/config/bounds_file.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/core/yaml_read.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

namespace rcbf::walking {

control::UncertaintyBounds boundsFor(const BoundsFile& file, const control::Dimensions& dims) {
  control::UncertaintyBounds b = file.bounds;
  if (dims.n_constraints != b.constraint_delta1.size())
    throw rcbf::InputError("bounds: the file has " + std::to_string(b.constraint_delta1.size()) +
                           " constraint rows, the controller " + std::to_string(dims.n_constraints));
  if (dims.n_barriers == 0) {
    b.barrier_delta1.resize(0);
    b.barrier_delta2.resize(0);
  } else if (dims.n_barriers != b.barrier_delta1.size()) {
    throw rcbf::InputError("bounds: the file has " + std::to_string(b.barrier_delta1.size()) +
                           " barrier rows, the controller " + std::to_string(dims.n_barriers));
  }
  b.validate(dims);
  return b;
}

namespace {

using yaml::fail;

double number(const YAML::Node& n, const std::string& key, const std::string& src) {
  if (!n[key]) fail(src, key, "missing");
  const std::optional<double> v = yaml::number(n[key]);
  if (!v) fail(src, key, "expected a number");
  if (!std::isfinite(*v) || *v < 0) fail(src, key, "expected a finite number >= 0");
  return *v;
}

Eigen::VectorXd vector(const YAML::Node& n, const std::string& key, int size, const std::string& src) {
  if (!n[key] || !n[key].IsSequence()) fail(src, key, "expected a list of " + std::to_string(size) + " numbers");
  if (static_cast<int>(n[key].size()) != size)
    fail(src, key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(n[key].size()));
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) {
    const std::optional<double> x = yaml::number(n[key][i]);
    if (!x) fail(src, key, "expected numbers");
    v[i] = *x;
    if (!std::isfinite(v[i]) || v[i] < 0) fail(src, key, "expected finite numbers >= 0");
  }
  return v;
}

control::UncertaintyBounds readBounds(const YAML::Node& n, const std::string& src) {
  control::UncertaintyBounds b;
  b.delta_H_max = number(n, "delta_H_max", src);
  b.delta_G_max = number(n, "delta_G_max", src);
  b.barrier_delta1 = vector(n, "barrier_delta1", 3, src);
  b.barrier_delta2 = vector(n, "barrier_delta2", 3, src);
  b.constraint_delta1 = vector(n, "constraint_delta1", 3, src);
  b.constraint_delta2 = vector(n, "constraint_delta2", 3, src);
  return b;
}

void writeBounds(YAML::Emitter& e, const control::UncertaintyBounds& b) {
  auto vec = [&](const char* k, const Eigen::VectorXd& v) {
    e << YAML::Key << k << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < v.size(); ++i) e << v[i];
    e << YAML::EndSeq;
  };
  e << YAML::BeginMap << YAML::Key << "delta_H_max" << YAML::Value << b.delta_H_max << YAML::Key << "delta_G_max"
    << YAML::Value << b.delta_G_max;
  vec("barrier_delta1", b.barrier_delta1);
  vec("barrier_delta2", b.barrier_delta2);
  vec("constraint_delta1", b.constraint_delta1);
  vec("constraint_delta2", b.constraint_delta2);
  e << YAML::EndMap;
}

BoundsFile readBoundsFile(const std::string& path) {
  YAML::Node root;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw rcbf::InputError(path + ": is a folder, expected a bounds file");
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw rcbf::InputError(path + ": cannot open the bounds file (make one with `rcbf bounds --out FILE`)");
  } catch (const YAML::Exception& e) {
    throw rcbf::InputError(path + ": YAML syntax error at line " + std::to_string(e.mark.line + 1));
  }
  if (!root["format"] || !root["format"].IsScalar() || root["format"].Scalar() != "rcbf-bounds-1")
    fail(path, "format", "expected rcbf-bounds-1");
  BoundsFile f;
  if (!root["bounds"]) fail(path, "bounds", "missing");
  if (!root["raw"]) fail(path, "raw", "missing");
  f.bounds = readBounds(root["bounds"], path + ": bounds");
  f.raw = readBounds(root["raw"], path + ": raw");
  f.margin = number(root, "margin", path);
  f.bounds.margin = f.margin;
  f.load_max = number(root, "load_max", path);
  if (root["loads"])
    for (const auto& l : root["loads"]) f.loads.push_back(l.as<double>());
  if (root["load_position"]) f.load_position = root["load_position"].as<std::string>();
  if (root["n_states"]) f.n_states = root["n_states"].as<int>();
  if (root["n_truths"]) f.n_truths = root["n_truths"].as<int>();
  if (const auto c = root["coverage"]) {
    if (!c.IsMap() || !c["rows"] || !c["rows"].IsMap()) fail(path, "coverage", "expected a mapping with rows");
    f.coverage_draws = c["draws"] ? c["draws"].as<int>() : 0;
    f.coverage_samples = c["samples"] ? c["samples"].as<long>() : 0;
    for (const auto& kv : c["rows"]) {
      control::RowCoverage rc;
      rc.row = kv.first.as<std::string>();
      rc.exceeded = kv.second["exceeded"].as<long>();
      rc.pairs = kv.second["pairs"].as<long>();
      f.coverage.push_back(rc);
    }
  }
  if (root["method"]) f.method = root["method"].as<std::string>();
  if (root["version"]) f.version = root["version"].as<std::string>();
  if (root["qp_kernel"]) f.qp_kernel = root["qp_kernel"].as<std::string>();
  return f;
}

}  // namespace

BoundsFile loadBoundsFile(const std::string& path) {
  return yaml::guarded(path, [&] { return readBoundsFile(path); });
}

std::string boundsToYaml(const BoundsFile& f) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << "rcbf-bounds-1";
  e << YAML::Key << "version" << YAML::Value << f.version;
  if (!f.qp_kernel.empty()) e << YAML::Key << "qp_kernel" << YAML::Value << f.qp_kernel;
  e << YAML::Key << "method" << YAML::Value << f.method;
  e << YAML::Key << "load_max" << YAML::Value << f.load_max;
  e << YAML::Key << "loads" << YAML::Value << YAML::Flow << f.loads;
  e << YAML::Key << "load_position" << YAML::Value << f.load_position;
  if (f.link_errors.any())
    e << YAML::Key << "link_errors" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "mass"
      << YAML::Value << f.link_errors.mass << YAML::Key << "inertia" << YAML::Value << f.link_errors.inertia
      << YAML::Key << "com" << YAML::Value << f.link_errors.com << YAML::EndMap;
  if (f.n_truths > 0) e << YAML::Key << "n_truths" << YAML::Value << f.n_truths;
  e << YAML::Key << "n_states" << YAML::Value << f.n_states;
  e << YAML::Key << "margin" << YAML::Value << f.margin;
  e << YAML::Key << "rows" << YAML::Value << YAML::BeginMap << YAML::Key << "barriers" << YAML::Value << YAML::Flow
    << std::vector<std::string>{"h1", "h2", "h3"} << YAML::Key << "constraints" << YAML::Value << YAML::Flow
    << std::vector<std::string>{"normal N >= 0.1 m g", "F <= k_f N", "-F <= k_f N"} << YAML::EndMap;
  e << YAML::Key << "bounds" << YAML::Value;
  writeBounds(e, f.bounds);
  e << YAML::Key << "raw" << YAML::Value;
  writeBounds(e, f.raw);
  if (!f.coverage.empty()) {
    e << YAML::Key << "coverage" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "method" << YAML::Value
      << "held-out draws of the declared set (never used by the fit), each walked by the robust controller with "
         "these bounds on its own terrain; per row the fraction of (sample, truth) pairs whose uncertainty exceeds "
         "the bound";
    e << YAML::Key << "draws" << YAML::Value << f.coverage_draws << YAML::Key << "samples" << YAML::Value
      << f.coverage_samples;
    e << YAML::Key << "rows" << YAML::Value << YAML::BeginMap;
    for (const auto& c : f.coverage)
      e << YAML::Key << c.row << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "exceeded"
        << YAML::Value << c.exceeded << YAML::Key << "pairs" << YAML::Value << c.pairs << YAML::Key << "fraction"
        << YAML::Value << c.fraction() << YAML::EndMap;
    e << YAML::EndMap << YAML::EndMap;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void saveBoundsFile(const BoundsFile& f, const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw rcbf::InputError(path + ": cannot write the bounds file");
  out << "# Uncertainty bounds of the robust CBF-CLF-QP (paper eqs. 39, 51), written by `rcbf bounds`.\n"
      << boundsToYaml(f);
}

}  // namespace rcbf::walking

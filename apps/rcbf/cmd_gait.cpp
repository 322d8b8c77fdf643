// `rcbf gait optimize|check|library`: design RABBIT gaits on the hybrid zero dynamics, check a gait file, and
// build the step-length library (docs/gait.md).
#include "command.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/gait/gait_optimizer.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/gait_check.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace {

using namespace rcbf::walking;
namespace fs = std::filesystem;

// The model path as recorded in gait files: relative to the data folder when inside it.
std::string recordedModelPath(const std::string& path) {
  const fs::path src = fs::weakly_canonical(rcbf::dataRoot());
  const fs::path p = fs::weakly_canonical(path);
  const fs::path rel = p.lexically_relative(src);
  return (!rel.empty() && *rel.begin() != "..") ? rel.string() : p.string();
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct OptimizeArgs {
  double step_length = 0.45;
  double speed = 0.0;  // 0: free
  int degree = 5;
  double max_seconds = 240.0;
  double clearance_floor = GaitOptimizerSettings{}.clearance_floor;
  double descent_rate = GaitOptimizerSettings{}.descent_rate;
  std::string model;
  std::string out;
  std::string init;
};

void addDesignOptions(CLI::App* sub, OptimizeArgs& a) {
  sub->add_option("--speed", a.speed, "Walking speed (m/s), an equality constraint; default: free")
      ->check(CLI::PositiveNumber);
  sub->add_option("--degree", a.degree, "Bezier degree of the virtual constraints")->check(CLI::Range(4, 12));
  sub->add_option("--model", a.model, "Model file (default: models/rabbit.yaml)");
  sub->add_option("--max-seconds", a.max_seconds, "Optimisation time budget per gait (s)")->check(CLI::PositiveNumber);
  sub->add_option("--clearance-floor", a.clearance_floor,
                  "Swing foot height h(s) >= c 4 s (1 - s) at the samples (m)")
      ->capture_default_str();
  sub->add_option("--descent-rate", a.descent_rate, "Swing foot dh/dtheta <= -rate at impact (m/rad)")
      ->capture_default_str();
}

GaitOptimizerSettings settingsFor(const OptimizeArgs& a, double step_length) {
  if (!(a.clearance_floor >= 0.0 && a.clearance_floor < 1.0))
    throw std::invalid_argument("--clearance-floor: expected a value in [0, 1) m, got " + shortNumber(a.clearance_floor));
  if (!(a.descent_rate > 0.0 && a.descent_rate < 10.0))
    throw std::invalid_argument("--descent-rate: expected a value in (0, 10) m/rad, got " + shortNumber(a.descent_rate));
  GaitOptimizerSettings s;
  s.step_length = step_length;
  if (a.speed > 0.0) s.speed = a.speed;
  s.degree = a.degree;
  s.max_seconds = a.max_seconds;
  s.clearance_floor = a.clearance_floor;
  s.descent_rate = a.descent_rate;
  return s;
}

std::string command(const OptimizeArgs& a, double step_length, const std::string& out) {
  std::string c = "rcbf gait optimize --step-length " + shortNumber(step_length);
  if (a.speed > 0.0) c += " --speed " + shortNumber(a.speed);
  c += " --degree " + std::to_string(a.degree);
  c += " --clearance-floor " + shortNumber(a.clearance_floor) + " --descent-rate " + shortNumber(a.descent_rate);
  if (!a.model.empty()) c += " --model " + a.model;
  if (!a.init.empty()) c += " --init " + a.init;
  return c + " --out " + out;
}

// Optimises one gait, writes it, prints a one-line summary; returns whether it is feasible.
bool optimizeOne(const OptimizeArgs& a, const Rabbit& rabbit, double step_length, const std::string& out,
                 const std::optional<Eigen::VectorXd>& initial, const std::string& how = "") {
  GaitOptimizerSettings s = settingsFor(a, step_length);
  s.initial = initial;
  const GaitOptimizerResult r = optimizeGait(rabbit, s, &std::cerr);
  const std::string model_path = a.model.empty() ? rcbf::walking::defaultModelPath() : a.model;
  const GaitFile f =
      gaitFile(r, s, rabbit, recordedModelPath(model_path), how.empty() ? command(a, step_length, out) : how);
  if (const fs::path parent = fs::path(out).parent_path(); !parent.empty()) fs::create_directories(parent);
  saveGait(f, out);
  const GaitProperties& P = f.properties;
  std::cout << out << ": " << (r.feasible ? "feasible" : "INFEASIBLE") << ", step " << P.step_length << " m, speed "
            << P.speed << " m/s, max |u| " << P.max_abs_torque << " N m, min N " << P.min_normal_force
            << " m g, max |F/N| " << P.max_friction_ratio << ", cost " << r.objective << " N^2 m s, "
            << r.evaluations << " evaluations, " << std::fixed << std::setprecision(1) << r.seconds << " s\n"
            << std::defaultfloat << std::setprecision(6);
  if (!r.feasible) std::cerr << "rcbf gait optimize: no feasible gait (max violation " << r.max_violation << ")\n";
  return r.feasible;
}

Rabbit loadRabbit(const std::string& path) {
  return Rabbit::load(path.empty() ? rcbf::walking::defaultModelPath() : path);
}

void setupGait(CLI::App& app, std::function<int()>& run) {
  CLI::App& gait = rcbf::cli::group(app, "gait", "Design and check walking gaits (hybrid zero dynamics)");

  static OptimizeArgs opt;
  auto* o = gait.add_subcommand("optimize", "Optimise a periodic gait for one step length and write its YAML file");
  o->add_option("--step-length", opt.step_length, "Step length (m)")->check(CLI::PositiveNumber);
  addDesignOptions(o, opt);
  o->add_option("--init", opt.init, "Gait file to start from (same degree)");
  o->add_option("--out", opt.out, "Output gait file (YAML)")->required();
  o->callback([&run] {
    run = [] {
      const Rabbit rabbit = loadRabbit(opt.model);
      std::optional<Eigen::VectorXd> init;
      if (!opt.init.empty()) {
        const GaitFile g = loadGait(opt.init);
        init = gaitParameters(g.gait, g.properties.dtheta_plus);
      }
      return optimizeOne(opt, rabbit, opt.step_length, opt.out, init) ? rcbf::cli::kExitOk
                                                                        : rcbf::cli::kExitFailure;
    };
  });

  static OptimizeArgs lib;
  auto* l = gait.add_subcommand("library", "Optimise gaits for step lengths 0.30..0.60 m (0.05 m apart)");
  addDesignOptions(l, lib);
  l->add_option("--out", lib.out, "Output folder")->required();
  l->callback([&run] {
    run = [] {
      const Rabbit rabbit = loadRabbit(lib.model);
      bool all = true;
      // From the middle outwards, each gait starting from its neighbour's solution.
      std::optional<Eigen::VectorXd> from_mid;
      std::string mid_name;
      for (int dir : {-1, +1}) {
        std::optional<Eigen::VectorXd> init = dir < 0 ? std::nullopt : from_mid;
        std::string from = dir < 0 ? "" : mid_name;
        for (int k = dir < 0 ? 3 : 4; k >= 0 && k <= 6; k += dir) {
          const double L = 0.30 + 0.05 * k;
          std::ostringstream name;
          name << "rabbit_" << std::fixed << std::setprecision(2) << L << ".yaml";
          const std::string out = (fs::path(lib.out) / name.str()).string();
          std::string how = "rcbf gait library --clearance-floor " + shortNumber(lib.clearance_floor) +
                            " --descent-rate " + shortNumber(lib.descent_rate) + " --out " + lib.out + " (step " +
                            shortNumber(L) + " m, degree " + std::to_string(lib.degree) +
                            (from.empty() ? ", built-in initial guess" : ", started from " + from) + ")";
          all = optimizeOne(lib, rabbit, L, out, init, how) && all;
          const GaitFile g = loadGait(out);
          init = gaitParameters(g.gait, g.properties.dtheta_plus);
          from = name.str();
          if (k == 3) from_mid = init, mid_name = from;
        }
      }
      return all ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
    };
  });

  static std::string check_file, check_model;
  static bool check_json = false;
  static GaitCheckSettings check_settings;
  auto* c = gait.add_subcommand("check", "Re-evaluate a gait file: orbit properties and the Poincare map under the "
                                         "CLF-QP tracking controller");
  c->add_option("--gait", check_file, "Gait file (YAML)")->required();
  c->add_option("--model", check_model, "Model file (default: the one recorded in the gait file)");
  c->add_flag("--json", check_json, "Print one JSON object");
  c->add_option("--eps", check_settings.tracking_settings.controller.eps, "RES-CLF eps of the tracking CLF-QP")
      ->check(CLI::Range(1e-6, 0.999999));
  c->add_option("--p", check_settings.tracking_settings.controller.p, "CLF slack weight p of the tracking CLF-QP")
      ->check(CLI::PositiveNumber);
  c->add_flag("--no-tracking", [](std::int64_t) { check_settings.tracking = false; },
              "Skip the Poincare map under the CLF-QP");
  c->callback([&run] {
    run = [] {
      const GaitFile g = loadGait(check_file);
      std::string model = check_model;
      if (model.empty()) {
        model = g.model_file;
        if (fs::path(model).is_relative()) model = rcbf::dataPath(model);
      }
      rcbf::walking::Options options;
      options.load_mass = g.load_mass;
      options.rotor_inertia = g.rotor_inertia;
      const Rabbit rabbit = Rabbit::load(model, options);
      const GaitCheck chk = checkGait(rabbit, g, check_settings);
      const nlohmann::json j = toJson(chk);
      if (check_json)
        std::cout << j.dump(2) << "\n";
      else
        std::cout << summary(chk);
      return chk.ok ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
    };
  });
}

}  // namespace

RCBF_COMMAND(300, setupGait);

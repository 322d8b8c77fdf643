// `rcbf gait optimize|check|library`: design RABBIT gaits on the hybrid zero dynamics, check a gait file, and
// build the step-length library (docs/gait.md).
#include "command.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/gait/gait_library.hpp"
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
  double load = 0.0;           // kg, point load on the torso of the model the gait is designed for
  double load_position = -1.0; // m along the torso from the hip; < 0: the torso COM
};

void addDesignOptions(CLI::App* sub, OptimizeArgs& a) {
  sub->add_option("--speed", a.speed, "Walking speed (m/s), an equality constraint; default: free")
      ->check(CLI::PositiveNumber);
  sub->add_option("--degree", a.degree, "Bezier degree of the virtual constraints")->check(CLI::Range(4, 12));
  sub->add_option("--model", a.model, "Model file (default: models/rabbit.yaml)");
  sub->add_option("--load", a.load, "Torso load of the model the gait is designed for (kg)")->capture_default_str();
  sub->add_option("--load-position", a.load_position,
                  "Position of that load along the torso from the hip (m; default: the torso COM)");
  sub->add_option("--max-seconds", a.max_seconds, "Optimisation time budget per gait (s)")->check(CLI::PositiveNumber);
  sub->add_option("--clearance-floor", a.clearance_floor,
                  "Swing foot height h(s) >= c 4 s (1 - s) at the samples (m)")
      ->capture_default_str();
  sub->add_option("--descent-rate", a.descent_rate, "Swing foot dh/dtheta <= -rate at impact (m/rad)")
      ->capture_default_str();
}

GaitOptimizerSettings settingsFor(const OptimizeArgs& a, double step_length) {
  if (!(a.clearance_floor >= 0.0 && a.clearance_floor < 1.0))
    throw rcbf::InputError("--clearance-floor: expected a value in [0, 1) m, got " + shortNumber(a.clearance_floor));
  if (!(a.descent_rate > 0.0 && a.descent_rate < 10.0))
    throw rcbf::InputError("--descent-rate: expected a value in (0, 10) m/rad, got " + shortNumber(a.descent_rate));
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
  if (a.load > 0.0) c += " --load " + shortNumber(a.load);
  if (a.load_position >= 0.0) c += " --load-position " + shortNumber(a.load_position);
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

// The model a gait is designed for: the model file with the design load (validated by the model: --load >= 0,
// --load-position on the torso).
Rabbit loadRabbit(const OptimizeArgs& a) {
  if (!(a.load >= 0.0 && a.load <= 100.0))
    throw rcbf::cli::InputError("--load: expected a value in [0, 100] kg, got " + shortNumber(a.load));
  rcbf::walking::Options o;
  o.load_mass = a.load;
  if (a.load_position >= 0.0) o.load_position = a.load_position;
  return Rabbit::load(a.model.empty() ? rcbf::walking::defaultModelPath() : a.model, o);
}

std::string libraryFileName(double step_length) {
  std::ostringstream name;
  name << "rabbit_" << std::fixed << std::setprecision(2) << step_length << ".yaml";
  return name.str();
}

// The step-length library 0.30..0.60 m (0.05 apart) of `rabbit` into `dir`. Each gait starts from initial[k] when
// given (e.g. the same step length of a neighbouring design load), else from the middle outwards, each from its
// neighbour's solution (the middle one from the built-in guess). Returns whether every gait is feasible.
bool buildLibrary(const OptimizeArgs& a, const Rabbit& rabbit, const std::string& dir,
                  const std::vector<std::optional<Eigen::VectorXd>>& initial, const std::string& how_prefix) {
  bool all = true;
  std::optional<Eigen::VectorXd> from_mid;
  std::string mid_name;
  for (int dir_sign : {-1, +1}) {
    std::optional<Eigen::VectorXd> init = dir_sign < 0 ? std::nullopt : from_mid;
    std::string from = dir_sign < 0 ? "" : mid_name;
    for (int k = dir_sign < 0 ? 3 : 4; k >= 0 && k <= 6; k += dir_sign) {
      const double L = 0.30 + 0.05 * k;
      const std::string name = libraryFileName(L);
      const std::string out = (fs::path(dir) / name).string();
      const bool given = static_cast<std::size_t>(k) < initial.size() && initial[static_cast<std::size_t>(k)];
      if (given) init = initial[static_cast<std::size_t>(k)], from = "the neighbouring load's " + name;
      const std::string how = how_prefix + " (step " + shortNumber(L) + " m, degree " + std::to_string(a.degree) +
                              (from.empty() ? ", built-in initial guess" : ", started from " + from) + ")";
      all = optimizeOne(a, rabbit, L, out, init, how) && all;
      const GaitFile g = loadGait(out);
      init = gaitParameters(g.gait, g.properties.dtheta_plus);
      from = name;
      if (k == 3) from_mid = init, mid_name = from;
    }
  }
  return all;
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
      const Rabbit rabbit = loadRabbit(opt);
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
      const std::string how = "rcbf gait library --clearance-floor " + shortNumber(lib.clearance_floor) +
                              " --descent-rate " + shortNumber(lib.descent_rate) + " --out " + lib.out;
      return buildLibrary(lib, loadRabbit(lib), lib.out, {}, how) ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
    };
  });

  static OptimizeArgs grid;
  static std::vector<double> grid_masses{0, 5, 10, 15, 20}, grid_positions{0, 0.21, 0.42, 0.63};
  auto* gr = gait.add_subcommand("grid", "Gait libraries for a grid of torso loads (mass x position), for the "
                                         "adaptive controller (docs/gait.md)");
  addDesignOptions(gr, grid);
  gr->add_option("--masses", grid_masses, "Load masses (kg), increasing")->delimiter(',')->capture_default_str();
  gr->add_option("--positions", grid_positions, "Load positions along the torso from the hip (m), increasing")
      ->delimiter(',')
      ->capture_default_str();
  gr->add_option("--out", grid.out, "Output folder (one subfolder a cell)")->required();
  gr->callback([&run] {
    run = [] {
      for (std::size_t i = 0; i < grid_masses.size(); ++i)
        if (!(grid_masses[i] >= 0.0 && grid_masses[i] <= 100.0 && (i == 0 || grid_masses[i] > grid_masses[i - 1])))
          throw rcbf::cli::InputError("--masses: expected increasing values in [0, 100] kg, got " +
                                      shortNumber(grid_masses[i]));
      for (std::size_t i = 0; i < grid_positions.size(); ++i)
        if (!(grid_positions[i] >= 0.0 && (i == 0 || grid_positions[i] > grid_positions[i - 1])))
          throw rcbf::cli::InputError("--positions: expected increasing values >= 0 m, got " +
                                      shortNumber(grid_positions[i]));
      bool all = true;
      bool unloaded_done = false;
      // Each position's cells in increasing mass, each gait started from the same step length one mass below.
      for (double d : grid_positions) {
        std::vector<std::optional<Eigen::VectorXd>> previous(7);
        for (double m : grid_masses) {
          if (m == 0.0 && unloaded_done) {
            const std::string dir = (fs::path(grid.out) / GaitGrid::cellName(0.0, d)).string();
            for (int k = 0; k < 7; ++k) {
              const GaitFile g = loadGait((fs::path(dir) / libraryFileName(0.30 + 0.05 * k)).string());
              previous[static_cast<std::size_t>(k)] = gaitParameters(g.gait, g.properties.dtheta_plus);
            }
            continue;
          }
          OptimizeArgs a = grid;
          a.load = m;
          a.load_position = d;
          const std::string dir = (fs::path(grid.out) / GaitGrid::cellName(m, d)).string();
          std::cerr << "rcbf gait grid: cell " << GaitGrid::cellName(m, d) << "\n";
          const std::string how = "rcbf gait grid --clearance-floor " + shortNumber(grid.clearance_floor) +
                                  " --descent-rate " + shortNumber(grid.descent_rate) + " --out " + grid.out +
                                  " (load " + shortNumber(m) + " kg at " + shortNumber(d) + " m)";
          all = buildLibrary(a, loadRabbit(a), dir, previous, how) && all;
          for (int k = 0; k < 7; ++k) {
            const GaitFile g = loadGait((fs::path(dir) / libraryFileName(0.30 + 0.05 * k)).string());
            previous[static_cast<std::size_t>(k)] = gaitParameters(g.gait, g.properties.dtheta_plus);
          }
          if (m == 0.0) unloaded_done = true;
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
      options.load_position = g.load_position;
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

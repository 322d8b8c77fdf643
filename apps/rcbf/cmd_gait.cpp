// `rcbf gait optimize|check|library|grid`: design RABBIT gaits on the hybrid zero dynamics, check a gait file,
// build the step-length library and the load grid of libraries (the algorithms: walking/gait/gait_library_build.hpp;
// this file parses the flags, calls them and prints; docs/gait.md).
#include "command.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/walking/gait/gait_library_build.hpp"
#include "rcbf/walking/gait/gait_optimizer.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/stance/gait_check.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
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
  double step_height = 0.0;  // m, the staircase's rise (optimize only; the library's heights: --height-*)
  double speed = 0.0;  // 0: free
  double speed_min = 0.0, speed_max = 0.0;  // m/s, the band of every gait's speed; 0: none
  int degree = 5;
  double max_seconds = 240.0;
  double clearance_floor = GaitOptimizerSettings{}.clearance_floor;
  double descent_rate = GaitOptimizerSettings{}.descent_rate;
  double stone_width = GaitOptimizerSettings{}.stone_width;
  double corner_clearance = GaitOptimizerSettings{}.corner_clearance;
  double friction = GaitOptimizerSettings{}.friction;            // |F/N| design limit (the paper's 0.8 with margin)
  double normal_min = GaitOptimizerSettings{}.min_normal_fraction;  // N / (m g) design limit (the paper's 0.1)
  double torso_max = 0.0;  // rad, |q1| design limit; 0: none
  double torque_max = GaitOptimizerSettings{}.torque_limit;  // N m, |u_i| design limit (the motors' 150)
  double touchdown_forward = std::numeric_limits<double>::quiet_NaN();  // m/rad; NaN: none
  double descent_max = std::numeric_limits<double>::quiet_NaN();        // m/rad; NaN: none
  double reach_r1 = 0.0;  // m, the footstep barrier's O1 offset the swing foot stays inside; 0: none
  double contact_pull_mass = 0.0;  // kg, the soft contact's pull on a turning stance leg; 0: none
  std::string model;
  std::string out;
  std::string init;
  double load = 0.0;           // kg, point load on the torso of the model the gait is designed for
  double load_position = -1.0; // m along the torso from the hip; < 0: the torso COM
};

void addDesignOptions(CLI::App* sub, OptimizeArgs& a) {
  sub->add_option("--speed", a.speed, "Walking speed (m/s), an equality constraint; default: free")
      ->check(CLI::PositiveNumber);
  sub->add_option("--speed-min", a.speed_min, "Walking speed >= this (m/s), an inequality row; default: none")
      ->check(CLI::PositiveNumber);
  sub->add_option("--speed-max", a.speed_max, "Walking speed <= this (m/s), an inequality row; default: none")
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
  sub->add_option("--stone-width", a.stone_width, "Stone width for the corner rows of a step height != 0 (m)")
      ->capture_default_str();
  sub->add_option("--corner-clearance", a.corner_clearance,
                  "Swing foot above each stone corner in its path, step height != 0 (m)")
      ->capture_default_str();
  sub->add_option("--friction", a.friction, "Design limit |F/N| <= this of the gait and its impact (the criterion: 0.8)")
      ->capture_default_str();
  sub->add_option("--normal-min", a.normal_min, "Design limit N >= this m g (the criterion: 0.1)")->capture_default_str();
  sub->add_option("--torso-max", a.torso_max, "Design limit |q1| <= this on the torso's pitch (rad; 0: none)")
      ->capture_default_str();
  sub->add_option("--torque-max", a.torque_max,
                  "Design limit |u_i| <= this on every joint torque (N m; the motors' limit: 150)")
      ->capture_default_str();
  sub->add_option("--reach-r1", a.reach_r1,
                  "The swing foot inside the footstep barrier's circle O1 (offset R1 m, through the target stone's "
                  "far edge less 5 mm) at every sample (default: none)");
  sub->add_option("--contact-pull-mass", a.contact_pull_mass,
                  "Design row N >= normal-min m g + this (kg) times the stance foot's velocity-product acceleration: "
                  "the force that keeps the foot on a soft contact with a turning stance leg (docs/mujoco.md; "
                  "default: none)");
  sub->add_option("--touchdown-forward", a.touchdown_forward,
                  "Swing foot dl/dtheta <= this at impact (m/rad): its forward speed at touch-down over the phase "
                  "rate (default: none)");
  sub->add_option("--descent-max", a.descent_max,
                  "Swing foot dh/dtheta >= -this at impact (m/rad, > --descent-rate): its downward speed at "
                  "touch-down over the phase rate (default: none)");
}

// The speed flags that are set (none: the speed is free).
std::string speedFlags(const OptimizeArgs& a) {
  std::string c;
  if (a.speed > 0.0) c += " --speed " + shortNumber(a.speed);
  if (a.speed_min > 0.0) c += " --speed-min " + shortNumber(a.speed_min);
  if (a.speed_max > 0.0) c += " --speed-max " + shortNumber(a.speed_max);
  return c;
}

// The design-margin flags that differ from the defaults (recorded commands stay as they were otherwise).
std::string designMarginFlags(const OptimizeArgs& a) {
  std::string c;
  if (a.friction != GaitOptimizerSettings{}.friction) c += " --friction " + shortNumber(a.friction);
  if (a.normal_min != GaitOptimizerSettings{}.min_normal_fraction) c += " --normal-min " + shortNumber(a.normal_min);
  if (a.torso_max > 0.0) c += " --torso-max " + shortNumber(a.torso_max);
  if (a.torque_max != GaitOptimizerSettings{}.torque_limit) c += " --torque-max " + shortNumber(a.torque_max);
  if (a.reach_r1 > 0.0) c += " --reach-r1 " + shortNumber(a.reach_r1);
  if (!std::isnan(a.touchdown_forward)) c += " --touchdown-forward " + shortNumber(a.touchdown_forward);
  if (a.contact_pull_mass > 0.0) c += " --contact-pull-mass " + shortNumber(a.contact_pull_mass);
  if (!std::isnan(a.descent_max)) c += " --descent-max " + shortNumber(a.descent_max);
  return c;
}

GaitOptimizerSettings settingsFor(const OptimizeArgs& a, double step_length) {
  if (!(a.clearance_floor >= 0.0 && a.clearance_floor < 1.0))
    throw rcbf::InputError("--clearance-floor: expected a value in [0, 1) m, got " + shortNumber(a.clearance_floor));
  if (!(a.descent_rate > 0.0 && a.descent_rate < 10.0))
    throw rcbf::InputError("--descent-rate: expected a value in (0, 10) m/rad, got " + shortNumber(a.descent_rate));
  if (!(a.stone_width > 0.0 && a.stone_width < 1.0))
    throw rcbf::InputError("--stone-width: expected a value in (0, 1) m, got " + shortNumber(a.stone_width));
  if (!(a.corner_clearance > 0.0 && a.corner_clearance < 1.0))
    throw rcbf::InputError("--corner-clearance: expected a value in (0, 1) m, got " +
                           shortNumber(a.corner_clearance));
  if (!(a.friction > 0.0 && a.friction <= 0.8))
    throw rcbf::InputError("--friction: expected a value in (0, 0.8] (the failure criterion), got " +
                           shortNumber(a.friction));
  if (!(a.normal_min >= 0.1 && a.normal_min < 1.0))
    throw rcbf::InputError("--normal-min: expected a value in [0.1, 1) (the failure criterion 0.1), got " +
                           shortNumber(a.normal_min));
  GaitOptimizerSettings s;
  if (!(a.torso_max >= 0.0 && a.torso_max < 0.8))
    throw rcbf::InputError("--torso-max: expected a value in [0, 0.8) rad (0: none; the fall criterion 0.8), got " +
                           shortNumber(a.torso_max));
  if (a.torso_max > 0.0) s.torso_max = a.torso_max;
  if (!(a.torque_max > 0.0 && a.torque_max <= 150.0))
    throw rcbf::InputError("--torque-max: expected a value in (0, 150] N m (the motors' limit), got " +
                           shortNumber(a.torque_max));
  s.torque_limit = a.torque_max;
  if (!(a.reach_r1 >= 0.0 && a.reach_r1 <= 10.0))
    throw rcbf::InputError("--reach-r1: expected a value in (0, 10] m (0: none), got " + shortNumber(a.reach_r1));
  if (a.reach_r1 > 0.0) s.reach_R1 = a.reach_r1;
  if (!(a.contact_pull_mass >= 0.0 && a.contact_pull_mass <= 1000.0))
    throw rcbf::InputError("--contact-pull-mass: expected a value in [0, 1000] kg (0: none), got " +
                           shortNumber(a.contact_pull_mass));
  if (a.contact_pull_mass > 0.0) s.contact_pull_mass = a.contact_pull_mass;
  if (!std::isnan(a.touchdown_forward)) {
    if (!(std::abs(a.touchdown_forward) < 10.0))
      throw rcbf::InputError("--touchdown-forward: expected a value in (-10, 10) m/rad, got " +
                             shortNumber(a.touchdown_forward));
    s.touchdown_forward = a.touchdown_forward;
  }
  if (!std::isnan(a.descent_max)) {
    if (!(a.descent_max > a.descent_rate && a.descent_max < 10.0))
      throw rcbf::InputError("--descent-max: expected a value in (--descent-rate " + shortNumber(a.descent_rate) +
                             ", 10) m/rad, got " + shortNumber(a.descent_max));
    s.descent_max = a.descent_max;
  }
  s.friction = a.friction;
  s.min_normal_fraction = a.normal_min;
  s.step_length = step_length;
  s.step_height = a.step_height;
  s.stone_width = a.stone_width;
  s.corner_clearance = a.corner_clearance;
  if (a.speed > 0.0) s.speed = a.speed;
  if (a.speed_min > 0.0) s.speed_min = a.speed_min;
  if (a.speed_max > 0.0) s.speed_max = a.speed_max;
  if (s.speed_min && s.speed_max && !(*s.speed_min < *s.speed_max))
    throw rcbf::InputError("--speed-min, --speed-max: expected min < max, got " + shortNumber(a.speed_min) + ", " +
                           shortNumber(a.speed_max));
  s.degree = a.degree;
  s.max_seconds = a.max_seconds;
  s.clearance_floor = a.clearance_floor;
  s.descent_rate = a.descent_rate;
  return s;
}

std::string command(const OptimizeArgs& a, double step_length, const std::string& out) {
  std::string c = "rcbf gait optimize --step-length " + shortNumber(step_length);
  if (a.step_height != 0.0) c += " --step-height " + shortNumber(a.step_height);
  if (a.stone_width != GaitOptimizerSettings{}.stone_width) c += " --stone-width " + shortNumber(a.stone_width);
  if (a.corner_clearance != GaitOptimizerSettings{}.corner_clearance)
    c += " --corner-clearance " + shortNumber(a.corner_clearance);
  c += speedFlags(a);
  c += " --degree " + std::to_string(a.degree);
  c += " --clearance-floor " + shortNumber(a.clearance_floor) + " --descent-rate " + shortNumber(a.descent_rate);
  c += designMarginFlags(a);
  if (!a.model.empty()) c += " --model " + a.model;
  if (a.load > 0.0) c += " --load " + shortNumber(a.load);
  if (a.load_position >= 0.0) c += " --load-position " + shortNumber(a.load_position);
  if (!a.init.empty()) c += " --init " + a.init;
  return c + " --out " + out;
}

// The one-line summary of a written gait (stdout) and, when infeasible, why (stderr).
void printGait(const BuiltGait& b) {
  const GaitProperties& P = b.properties;
  std::cout << b.path << ": " << (b.feasible ? "feasible" : "INFEASIBLE") << ", step " << P.step_length
            << " m, speed " << P.speed << " m/s, max |u| " << P.max_abs_torque << " N m, min N "
            << P.min_normal_force << " m g, max |F/N| " << P.max_friction_ratio << ", cost " << b.objective
            << " N^2 m s, " << b.evaluations << " evaluations, " << std::fixed << std::setprecision(1) << b.seconds
            << " s\n"
            << std::defaultfloat << std::setprecision(6);
  if (!b.feasible) std::cerr << "rcbf gait optimize: no feasible gait (max violation " << b.max_violation << ")\n";
}

const GaitBuildProgress kPrint{[](const std::string& line) { std::cerr << line << "\n"; }, printGait};

// Optimises one gait, writes it, prints a one-line summary; returns whether it is feasible.
bool optimizeOne(const OptimizeArgs& a, const Rabbit& rabbit, double step_length, const std::string& out,
                 const std::optional<Eigen::VectorXd>& initial) {
  GaitOptimizerSettings s = settingsFor(a, step_length);
  s.initial = initial;
  const GaitOptimizerResult r = optimizeGait(rabbit, s, &std::cerr);
  const std::string model_path = a.model.empty() ? rcbf::walking::defaultModelPath() : a.model;
  const GaitFile f = gaitFile(r, s, rabbit, recordedModelPath(model_path), command(a, step_length, out));
  if (const fs::path parent = fs::path(out).parent_path(); !parent.empty()) fs::create_directories(parent);
  saveGait(f, out);
  BuiltGait b;
  b.path = out;
  b.feasible = r.feasible;
  b.max_violation = r.max_violation;
  b.objective = r.objective;
  b.evaluations = r.evaluations;
  b.seconds = r.seconds;
  b.properties = f.properties;
  printGait(b);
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

// A step (length, height) against the longest step the model's legs can span (maxStepSpan).
void checkStepLength(const Rabbit& rabbit, double step_length, const std::string& flag, double step_height = 0.0) {
  const double span = maxStepSpan(rabbit);
  if (!(std::hypot(step_length, step_height) <= span))
    throw rcbf::InputError(flag + ": expected a step of at most " + shortNumber(span) + " m (" +
                           shortNumber(kMaxStepSpanFraction) + " of twice the leg length femur + tibia), got " +
                           shortNumber(step_length) + " m" +
                           (step_height != 0.0 ? " at height " + shortNumber(step_height) + " m" : ""));
}

// The step grid of `library` / `grid` (defaults: StepGrid), checked as flags.
void addStepGridOptions(CLI::App* sub, StepGrid& g) {
  sub->add_option("--step-first", g.first, "Shortest step length of the library (m)")->capture_default_str();
  sub->add_option("--step-spacing", g.spacing, "Spacing of the library's step lengths (m)")->capture_default_str();
  sub->add_option("--step-count", g.count, "Number of step lengths")->capture_default_str();
}

void checkStepGrid(const Rabbit& rabbit, const StepGrid& g) {
  if (!(g.first > 0.0)) throw rcbf::InputError("--step-first: expected a step length > 0 m, got " + shortNumber(g.first));
  if (!(g.spacing > 0.0)) throw rcbf::InputError("--step-spacing: expected > 0 m, got " + shortNumber(g.spacing));
  if (g.count < 1) throw rcbf::InputError("--step-count: expected an integer >= 1, got " + std::to_string(g.count));
  checkStepLength(rabbit, g.length(g.count - 1), "--step-count (longest step --step-first + --step-spacing (count - 1))");
}

// The flags of a library / grid build as recorded in its files: the step grid only when not the default.
std::string stepGridFlags(const StepGrid& g) {
  const StepGrid d;
  if (g.first == d.first && g.spacing == d.spacing && g.count == d.count) return "";
  return " --step-first " + shortNumber(g.first) + " --step-spacing " + shortNumber(g.spacing) + " --step-count " +
         std::to_string(g.count);
}

GaitLibraryJob jobFor(const OptimizeArgs& a, const std::string& command) {
  GaitLibraryJob job;
  job.design = settingsFor(a, a.step_length);
  job.model_file = recordedModelPath(a.model.empty() ? rcbf::walking::defaultModelPath() : a.model);
  job.command = command;
  return job;
}

bool allFeasible(const std::vector<BuiltGait>& gaits) {
  return std::all_of(gaits.begin(), gaits.end(), [](const BuiltGait& g) { return g.feasible; });
}

void setupGait(CLI::App& app, std::function<int()>& run) {
  CLI::App& gait = rcbf::cli::group(app, "gait", "Design and check walking gaits (hybrid zero dynamics)");

  static OptimizeArgs opt;
  auto* o = gait.add_subcommand("optimize", "Optimise a periodic gait for one step length and write its YAML file");
  o->add_option("--step-length", opt.step_length, "Step length (m)")->check(CLI::PositiveNumber);
  o->add_option("--step-height", opt.step_height,
                "Step height (m): the swing foot lands this much above the stance foot (a staircase's rise)")
      ->capture_default_str();
  addDesignOptions(o, opt);
  o->add_option("--init", opt.init, "Gait file to start from (same degree)");
  o->add_option("--out", opt.out, "Output gait file (YAML)")->required();
  o->callback([&run] {
    run = [] {
      const Rabbit rabbit = loadRabbit(opt);
      if (!(std::abs(opt.step_height) <= 0.4))
        throw rcbf::InputError("--step-height: expected a value in [-0.4, 0.4] m, got " + shortNumber(opt.step_height));
      checkStepLength(rabbit, opt.step_length, "--step-length", opt.step_height);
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
  static StepGrid lib_steps;
  static double height_min = -0.20, height_max = 0.20, height_spacing = 0.0;
  static std::string fallback;
  static std::vector<double> loads;
  auto* l = gait.add_subcommand("library", "Optimise gaits for step lengths 0.30..0.60 m (0.05 m apart); with "
                                           "--height-spacing, also for step heights (stones at different heights)");
  addDesignOptions(l, lib);
  addStepGridOptions(l, lib_steps);
  l->add_option("--height-min", height_min, "Lowest step height of a step-height library (m, <= 0)")
      ->capture_default_str();
  l->add_option("--height-max", height_max, "Highest step height of a step-height library (m, >= 0)")
      ->capture_default_str();
  l->add_option("--height-spacing", height_spacing,
                "Spacing of the step heights (m); 0: the flat library only")
      ->capture_default_str();
  l->add_option("--fallback", fallback,
                "A step-height library folder (e.g. a neighbouring design load's) whose gait of the same step length "
                "and height is one more start for a gait that stays infeasible (default: none)");
  l->add_option("--loads", loads,
                "With --height-spacing: a step-height library per torso load (kg, increasing, at --load-position), "
                "each in OUT/m<load>, the middle load first and each other one with its neighbour towards the "
                "middle as --fallback (the adaptive controller's height_gaits.grid)")
      ->delimiter(',');
  l->add_option("--out", lib.out, "Output folder")->required();
  l->callback([&run] {
    run = [] {
      if (!loads.empty() && (height_spacing == 0.0 || lib.load != 0.0 || !fallback.empty()))
        throw rcbf::InputError("--loads: expected with --height-spacing and without --load or --fallback");
      for (std::size_t i = 0; i < loads.size(); ++i)
        if (!(loads[i] >= 0.0 && loads[i] <= 100.0 && (i == 0 || loads[i] > loads[i - 1])))
          throw rcbf::InputError("--loads: expected increasing values in [0, 100] kg, got " + shortNumber(loads[i]));
      const Rabbit rabbit = loadRabbit(lib);
      checkStepGrid(rabbit, lib_steps);
      std::string how = "rcbf gait library --clearance-floor " + shortNumber(lib.clearance_floor) +
                        " --descent-rate " + shortNumber(lib.descent_rate) + speedFlags(lib) +
                        designMarginFlags(lib) + stepGridFlags(lib_steps);
      if (lib.max_seconds != OptimizeArgs{}.max_seconds) how += " --max-seconds " + shortNumber(lib.max_seconds);
      if (height_spacing == 0.0) {
        const auto built = buildGaitLibrary(rabbit, jobFor(lib, how + " --out " + lib.out), lib_steps, lib.out, kPrint);
        return allFeasible(built) ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
      }
      if (!(height_spacing > 0.0 && height_spacing <= 0.4))
        throw rcbf::InputError("--height-spacing: expected a value in (0, 0.4] m, got " + shortNumber(height_spacing));
      if (!(height_min <= 0.0 && height_min >= -0.4))
        throw rcbf::InputError("--height-min: expected a value in [-0.4, 0] m, got " + shortNumber(height_min));
      if (!(height_max >= 0.0 && height_max <= 0.4))
        throw rcbf::InputError("--height-max: expected a value in [0, 0.4] m, got " + shortNumber(height_max));
      const double below = -height_min / height_spacing, above = height_max / height_spacing;
      if (std::abs(below - std::round(below)) > 1e-9 || std::abs(above - std::round(above)) > 1e-9)
        throw rcbf::InputError("--height-spacing: expected to divide --height-min and --height-max, got " +
                               shortNumber(height_spacing));
      HeightGrid heights;
      heights.first = height_min;
      heights.spacing = height_spacing;
      heights.count = static_cast<int>(std::round(below) + std::round(above)) + 1;
      for (int k : {0, heights.count - 1})
        checkStepLength(rabbit, lib_steps.length(lib_steps.count - 1), "--height-min/--height-max",
                        heights.height(k));
      how += " --height-min " + shortNumber(height_min) + " --height-max " + shortNumber(height_max) +
             " --height-spacing " + shortNumber(height_spacing) + " --out " + lib.out;
      if (!fallback.empty()) {
        if (!fs::is_directory(rcbf::resolveDataPath(fallback)))
          throw rcbf::InputError("--fallback: expected a step-height library folder, got " + fallback);
        how += " --fallback " + fallback;
      }
      if (!loads.empty()) {
        how += " --loads ";
        for (std::size_t i = 0; i < loads.size(); ++i) how += (i ? "," : "") + shortNumber(loads[i]);
      }
      GaitLibraryJob job = jobFor(lib, how);
      if (!fallback.empty()) job.fallback_folder = rcbf::resolveDataPath(fallback);
      int done = 0;
      std::set<std::string> seen;
      int total = lib_steps.count * heights.count;
      const auto t0 = std::chrono::steady_clock::now();
      GaitBuildProgress progress{[](const std::string& line) { std::cerr << line << "\n"; },
                                 [&](const BuiltGait& b) {
                                   const double secs =
                                       std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                                   // A gait with further starts is reported once per start: counted once.
                                   std::string cell = fs::path(b.path).parent_path().string();
                                   if (fs::path(cell).filename() == "infeasible") cell = fs::path(cell).parent_path();
                                   if (seen.insert(cell + "/" + shortNumber(b.step_length) + "_" +
                                                   shortNumber(b.step_height))
                                           .second)
                                     ++done;
                                   std::cerr << "rcbf gait library: gait " << done << " of " << total << " (step "
                                             << b.step_length << " m, height " << b.step_height << " m) "
                                             << (b.feasible ? "feasible" : "INFEASIBLE") << ", " << std::fixed
                                             << std::setprecision(1) << b.seconds << " s, " << secs << " s in all\n"
                                             << std::defaultfloat << std::setprecision(6);
                                   printGait(b);
                                 }};
      if (!loads.empty()) total *= static_cast<int>(loads.size());
      const std::string model = lib.model.empty() ? rcbf::walking::defaultModelPath() : lib.model;
      const std::optional<double> position =
          lib.load_position >= 0.0 ? std::optional<double>(lib.load_position) : std::nullopt;
      const auto built = loads.empty()
                             ? buildHeightGaitLibrary(rabbit, job, lib_steps, heights, lib.out, progress)
                             : buildStepHeightGrid(model, job, lib_steps, heights, loads, position, lib.out, progress);
      // One feasibility table per library folder (each load's with --loads).
      std::map<std::string, std::vector<BuiltGait>> by_folder;
      for (const BuiltGait& b : built) {
        fs::path folder = fs::path(b.path).parent_path();
        if (folder.filename() == "infeasible") folder = folder.parent_path();
        by_folder[folder.string()].push_back(b);
      }
      for (const auto& [folder, gaits] : by_folder) {
        const std::string table = feasibilityTable(gaits, job.design);
        const std::string table_path = (fs::path(folder) / "feasibility.txt").string();
        std::ofstream(table_path) << table;
        std::cout << table << table_path << ": " << gaits.size() << " gaits, "
                  << std::count_if(gaits.begin(), gaits.end(), [](const BuiltGait& b) { return b.feasible; })
                  << " feasible\n";
      }
      std::cout << lib.out << ": " << built.size() << " gaits, "
                << std::count_if(built.begin(), built.end(), [](const BuiltGait& b) { return b.feasible; })
                << " feasible, " << std::fixed << std::setprecision(1)
                << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s\n";
      return allFeasible(built) ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
    };
  });

  static OptimizeArgs grid;
  static GaitGridSpec grid_spec;
  auto* gr = gait.add_subcommand("grid", "Gait libraries for a grid of torso loads (mass x position), for the "
                                         "adaptive controller (docs/gait.md)");
  addDesignOptions(gr, grid);
  addStepGridOptions(gr, grid_spec.steps);
  gr->add_option("--masses", grid_spec.masses, "Load masses (kg), increasing")->delimiter(',')->capture_default_str();
  gr->add_option("--positions", grid_spec.positions, "Load positions along the torso from the hip (m), increasing")
      ->delimiter(',')
      ->capture_default_str();
  gr->add_option("--out", grid.out, "Output folder (one subfolder a cell)")->required();
  gr->callback([&run] {
    run = [] {
      const auto& masses = grid_spec.masses;
      const auto& positions = grid_spec.positions;
      if (masses.empty()) throw rcbf::cli::InputError("--masses: expected at least one mass (kg)");
      if (positions.empty()) throw rcbf::cli::InputError("--positions: expected at least one position (m)");
      for (std::size_t i = 0; i < masses.size(); ++i)
        if (!(masses[i] >= 0.0 && masses[i] <= 100.0 && (i == 0 || masses[i] > masses[i - 1])))
          throw rcbf::cli::InputError("--masses: expected increasing values in [0, 100] kg, got " +
                                      shortNumber(masses[i]));
      for (std::size_t i = 0; i < positions.size(); ++i)
        if (!(positions[i] >= 0.0 && (i == 0 || positions[i] > positions[i - 1])))
          throw rcbf::cli::InputError("--positions: expected increasing values >= 0 m, got " +
                                      shortNumber(positions[i]));
      const std::string model_path = grid.model.empty() ? rcbf::walking::defaultModelPath() : grid.model;
      checkStepGrid(Rabbit::load(model_path), grid_spec.steps);
      const std::string how = "rcbf gait grid --clearance-floor " + shortNumber(grid.clearance_floor) +
                              " --descent-rate " + shortNumber(grid.descent_rate) +
                              stepGridFlags(grid_spec.steps) + " --out " + grid.out;
      const auto built = buildGaitGrid(model_path, jobFor(grid, how), grid_spec, grid.out, kPrint);
      return allFeasible(built) ? rcbf::cli::kExitOk : rcbf::cli::kExitFailure;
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

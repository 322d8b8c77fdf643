// Setting up the stepping-stone experiment for another biped (robot_init.hpp).
#include "rcbf/walking/bounds/robot_init.hpp"

#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/gait/gait_optimizer.hpp"
#include "rcbf/walking/robot/rabbit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rcbf::walking {

namespace fs = std::filesystem;

namespace {

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

double roundTo(double v, double unit) { return std::nearbyint(v / unit) * unit; }

// A path as written into the config: relative to the data folder when inside it (the config then works from any
// folder of the checkout or install), else absolute.
std::string configPath(const fs::path& p) {
  const fs::path root = fs::weakly_canonical(rcbf::dataRoot());
  const fs::path abs = fs::weakly_canonical(fs::absolute(p));
  const fs::path rel = abs.lexically_relative(root);
  return (!rel.empty() && *rel.begin() != "..") ? rel.generic_string() : abs.generic_string();
}

void say(std::ostream* log, const std::string& line) {
  if (log) *log << "rcbf robot init: " << line << "\n" << std::flush;
}

}  // namespace

void RobotInitSettings::validate() const {
  if (model.empty()) throw rcbf::InputError("--model: expected a model file (.yaml or .urdf)");
  if (out.empty()) throw rcbf::InputError("--out: expected a folder to write");
  if (load_max && !(*load_max > 0.0 && *load_max <= kLoadMassMax))
    throw rcbf::InputError("--load-max: expected a value in (0, " + num(kLoadMassMax) + "] kg, got " + num(*load_max));
  if (load_min && !(*load_min >= 0.0 && *load_min <= load_max.value_or(kLoadMassMax)))
    throw rcbf::InputError("--load-min: expected a value in [0, --load-max] kg, got " + num(*load_min));
  if (design_load && !(*design_load >= 0.0 && *design_load <= kLoadMassMax))
    throw rcbf::InputError("--design-load: expected a value in [0, " + num(kLoadMassMax) + "] kg, got " +
                           num(*design_load));
  if (steps_from && !(*steps_from > 0.0))
    throw rcbf::InputError("--steps-from: expected a step length > 0 m, got " + num(*steps_from));
  if (steps_to && !(*steps_to > 0.0))
    throw rcbf::InputError("--steps-to: expected a step length > 0 m, got " + num(*steps_to));
  if (steps_from.has_value() != steps_to.has_value())
    throw rcbf::InputError(std::string(steps_from ? "--steps-to" : "--steps-from") +
                           ": expected together with " + (steps_from ? "--steps-from" : "--steps-to"));
  if (steps_from && !(*steps_to > *steps_from))
    throw rcbf::InputError("--steps-to: expected a step longer than --steps-from " + num(*steps_from) + " m, got " +
                           num(*steps_to));
  if (step_count && !(*step_count >= 2 && *step_count <= 41))
    throw rcbf::InputError("--step-count: expected an integer in [2, 41], got " + std::to_string(*step_count));
  if (!(max_seconds > 0.0 && std::isfinite(max_seconds)))
    throw rcbf::InputError("--max-seconds: expected a time budget > 0 s, got " + num(max_seconds));
  bounds.validate();
}

RobotPlan planRobot(const Description& d, const RobotInitSettings& settings) {
  RobotPlan p;
  p.leg_length = d.femur.length + d.tibia.length;
  p.length_scale = p.leg_length / kRabbitLegLength;
  p.mass = d.totalMass();
  p.mass_scale = p.mass / kRabbitMass;
  const double s = p.length_scale;

  // The library: RABBIT's 0.30..0.60 m, 0.05 m apart (docs/gait.md "Gait library"), scaled.
  const double first = settings.steps_from.value_or(roundTo(0.30 * s, 0.005));
  const double last = settings.steps_to.value_or(roundTo(0.60 * s, 0.005));
  if (!(last > first))
    throw rcbf::InputError("--steps-to: expected a step longer than --steps-from " + num(first) + " m, got " +
                           num(last));
  const int count = settings.step_count.value_or(
      std::max(2, static_cast<int>(std::nearbyint((last - first) / roundTo(0.05 * s, 0.005))) + 1));
  p.steps.first = first;
  p.steps.count = count;
  p.steps.spacing = (last - first) / (count - 1);
  const double span = kMaxStepSpanFraction * 2.0 * p.leg_length;
  if (!(last <= span))
    throw rcbf::InputError("--steps-to: expected a step of at most " + num(span) + " m (" +
                           num(kMaxStepSpanFraction) + " of twice the leg length " + num(p.leg_length) + " m), got " +
                           num(last) + " m");
  if (p.steps.spacing < 0.01)
    throw rcbf::InputError("--step-count: expected gaits at least 0.01 m apart (their file names have two "
                           "decimals), got " + num(p.steps.spacing) + " m");

  // The design of the shipped library (`rcbf gait library --clearance-floor 0.06 --descent-rate 0.1`), scaled.
  p.design.clearance_floor = roundTo(0.06 * s, 0.001);
  p.design.clearance_mid = roundTo(0.05 * s, 0.001);
  p.design.descent_rate = roundTo(0.1 * s, 0.001);
  p.design.max_seconds = settings.max_seconds;
  p.design.step_length = p.steps.length(p.steps.closest(0.45 * s));

  // The paper's terrain (steps 0.35..0.55 m) and load (5..15 kg), docs/rabbit.md section 7, scaled.
  p.terrain_min = roundTo(0.35 * s, 0.005);
  p.terrain_max = roundTo(0.55 * s, 0.005);
  p.load_max = settings.load_max.value_or(roundTo(15.0 * p.mass_scale, 0.1));
  p.load_min = settings.load_min.value_or(roundTo(std::min(5.0 * p.mass_scale, p.load_max / 3.0), 0.1));
  if (!(p.load_min <= p.load_max))
    throw rcbf::InputError("--load-min: expected at most the load max " + num(p.load_max) + " kg, got " +
                           num(p.load_min));
  p.barrier_R1 = roundTo(0.5 * s, 0.005);
  p.hip_height_min = std::min(0.5, roundTo(0.5 * s, 0.005));

  // The adaptive grid: RABBIT's masses 0..20 kg scaled by mass (20 kg = 4/3 of the load max), positions at 0,
  // 1/3, 2/3 and 1 of the torso (RABBIT's 0, 0.21, 0.42, 0.63 m).
  p.grid.steps = p.steps;
  p.grid.masses.clear();
  for (double f : {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 4.0 / 3.0}) p.grid.masses.push_back(roundTo(f * p.load_max, 0.1));
  p.grid.positions.clear();
  for (double f : {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}) p.grid.positions.push_back(roundTo(f * d.torso.length, 0.01));
  return p;
}

RobotInitResult initRobot(const RobotInitSettings& settings, std::ostream* log) {
  settings.validate();
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const std::string model_path = rcbf::resolveDataPath(settings.model);
  const Rabbit robot = Rabbit::load(model_path);
  RobotInitResult r;
  r.plan = planRobot(robot.description(), settings);
  const RobotPlan& p = r.plan;
  say(log, model_path + ": legs " + num(p.leg_length) + " m (x " + num(p.length_scale) + " RABBIT's), mass " +
               num(p.mass) + " kg (x " + num(p.mass_scale) + "); library " + num(p.steps.first) + ".." +
               num(p.steps.length(p.steps.count - 1)) + " m in " + std::to_string(p.steps.count) +
               " gaits, terrain " + num(p.terrain_min) + ".." + num(p.terrain_max) + " m, load " + num(p.load_min) +
               ".." + num(p.load_max) + " kg");

  const fs::path dir = settings.out;
  fs::create_directories(dir);
  GaitLibraryJob job;
  job.design = p.design;
  job.model_file = configPath(model_path);
  job.command = "rcbf robot init --model " + settings.model + " --out " + settings.out;
  int done = 0;
  GaitBuildProgress progress{{}, [&](const BuiltGait& b) {
                               const GaitProperties& P = b.properties;
                               say(log, "gait " + std::to_string(++done) + ": step " + num(b.step_length) + " m " +
                                            (b.feasible ? "feasible" : "INFEASIBLE") + " (max |u| " +
                                            num(P.max_abs_torque) + " N m, min N " + num(P.min_normal_force) +
                                            " m g, max |F/N| " + num(P.max_friction_ratio) + ", violation " +
                                            num(b.max_violation) + "), " + num(std::round(elapsed())) + " s in all");
                             }};

  // (a) The library; infeasible gaits aside, with their numbers in feasibility.txt.
  const fs::path gaits_dir = dir / "gaits";
  const Rabbit designed(robot.description(), Options{settings.design_load.value_or(0.0)});
  if (settings.design_load) job.command += " --design-load " + num(*settings.design_load);
  r.gaits = buildGaitLibrary(settings.design_load ? designed : robot, job, p.steps, gaits_dir.string(), progress);
  r.feasibility = feasibilityTable(r.gaits, p.design);
  std::ofstream(gaits_dir / "feasibility.txt") << r.feasibility;
  std::vector<const BuiltGait*> feasible;
  for (const BuiltGait& g : r.gaits) {
    if (g.feasible) {
      feasible.push_back(&g);
      continue;
    }
    const fs::path aside = gaits_dir / "infeasible" / fs::path(g.path).filename();
    fs::create_directories(aside.parent_path());
    fs::rename(g.path, aside);
  }
  std::sort(feasible.begin(), feasible.end(),
            [](const BuiltGait* a, const BuiltGait* b) { return a->step_length < b->step_length; });
  if (!feasible.empty()) r.feasible_min = feasible.front()->step_length, r.feasible_max = feasible.back()->step_length;
  const double tol = 1e-9;
  r.covers_terrain = !feasible.empty() && r.feasible_min <= p.terrain_min + tol && r.feasible_max >= p.terrain_max - tol;
  say(log, std::to_string(feasible.size()) + " of " + std::to_string(r.gaits.size()) + " gaits feasible" +
               (feasible.empty() ? "" : " (" + num(r.feasible_min) + ".." + num(r.feasible_max) + " m)") +
               ", the terrain's steps " + num(p.terrain_min) + ".." + num(p.terrain_max) + " m" +
               (r.covers_terrain ? "" : ": NOT covered, no config written"));
  if (!r.covers_terrain) {
    r.seconds = elapsed();
    return r;
  }

  // (b) The adaptive grid.
  if (settings.adaptive) {
    GaitLibraryJob grid_job = job;
    grid_job.command += " --adaptive";
    GaitBuildProgress grid_progress{[&](const std::string& line) {
                                      if (line.rfind("gait grid: cell", 0) == 0) say(log, line);
                                    },
                                    {}};
    r.grid = buildGaitGrid(model_path, grid_job, p.grid, (dir / "grid").string(), grid_progress);
    const auto bad = std::count_if(r.grid.begin(), r.grid.end(), [](const BuiltGait& g) { return !g.feasible; });
    std::ofstream(dir / "grid" / "feasibility.txt") << feasibilityTable(r.grid, p.design);
    say(log, "grid: " + std::to_string(r.grid.size()) + " gaits, " + std::to_string(bad) + " infeasible (" +
                 (dir / "grid" / "feasibility.txt").string() + "), " + num(std::round(elapsed())) + " s in all");
  }

  // (c) The config: the shipped experiment (its tuning and failure criteria) with the robot's files and the
  // paper's terrain, load and barrier geometry scaled.
  ExperimentConfig cfg = loadExperimentConfig(rcbf::dataPath("config/experiment.yaml"));
  cfg.model = configPath(model_path);
  cfg.gaits.files.clear();
  for (const BuiltGait* g : feasible) cfg.gaits.files.push_back(configPath(g->path));
  r.bounds_path = (dir / "bounds.yaml").string();
  cfg.bounds = configPath(r.bounds_path);
  cfg.terrain.step_min = p.terrain_min;
  cfg.terrain.step_max = p.terrain_max;
  cfg.load_min = p.load_min;
  cfg.load_max = p.load_max;
  cfg.barriers.R1 = p.barrier_R1;
  cfg.failure.hip_height_min = p.hip_height_min;
  cfg.adaptive.grid = configPath(dir / "grid");
  cfg.adaptive.masses = p.grid.masses;
  cfg.adaptive.positions = p.grid.positions;
  cfg.source = (dir / "experiment.yaml").string();
  cfg.validate();

  // (d) The bounds over the declared set, as `rcbf bounds` fits them.
  BoundsSettings bs = settings.bounds;
  bs.load_max = cfg.load_max;
  say(log, "bounds over loads 0.." + num(bs.load_max) + " kg");
  r.bounds = estimateRabbitBounds(cfg, bs, log);
  saveBoundsFile(r.bounds, r.bounds_path);

  r.config_path = cfg.source;
  {
    std::ofstream f(r.config_path);
    f << "# The stepping-stone experiment (paper section V) scaled to " << fs::path(model_path).filename().string()
      << " (legs " << num(p.leg_length) << " m, " << num(p.mass) << " kg),\n# written by `" << job.command
      << "`; keys: docs/experiment.md, what is scaled: docs/model.md \"Your own robot\".\n"
      << toYaml(cfg) << "\n";
  }
  fs::create_directories(dir / "scenarios");
  std::ofstream(dir / "scenarios" / "paper.yaml")
      << "# Stress scenario \"paper\": the paper's experiment scaled to the robot (../experiment.yaml).\n"
      << "base: ../experiment.yaml\n";
  loadExperimentConfig(r.config_path).validate();  // what campaign and stress will read
  r.seconds = elapsed();
  say(log, "wrote " + r.config_path + ", " + r.bounds_path + ", " + num(std::round(r.seconds)) + " s in all");
  return r;
}

}  // namespace rcbf::walking

#include "rcbf/walking/gait/gait_library_build.hpp"

#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/gait/gait_library.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <streambuf>

namespace rcbf::walking {
namespace {

namespace fs = std::filesystem;

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// An ostream buffer that hands each complete line (without its newline) to a callback.
class LineBuffer : public std::streambuf {
 public:
  explicit LineBuffer(const std::function<void(const std::string&)>& f) : f_(f) {}
  ~LineBuffer() override {
    if (!line_.empty() && f_) f_(line_);
  }

 protected:
  int_type overflow(int_type c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    if (c == '\n') {
      if (f_) f_(line_);
      line_.clear();
    } else {
      line_.push_back(static_cast<char>(c));
    }
    return c;
  }

 private:
  const std::function<void(const std::string&)>& f_;
  std::string line_;
};

// Optimises the gait (L, dh) from `initial`, writes it to `out`, reports it; returns it with the decision vector
// of the re-read file (the start of the next gait).
BuiltGait buildOne(const Rabbit& rabbit, const GaitLibraryJob& job, double L, double dh, const std::string& out,
                   const std::optional<Eigen::VectorXd>& initial, const std::string& from,
                   const GaitBuildProgress& progress, std::optional<Eigen::VectorXd>& next) {
  GaitOptimizerSettings s = job.design;
  s.step_length = L;
  s.step_height = dh;
  s.initial = initial;
  LineBuffer buffer(progress.line);
  std::ostream log(&buffer);
  GaitOptimizerResult r = optimizeGait(rabbit, s, progress.line ? &log : nullptr);
  if (!r.feasible && r.parameters.size() > 0) {  // SLSQP restarted once from where it stopped
    s.initial = r.parameters;
    GaitOptimizerResult again = optimizeGait(rabbit, s, progress.line ? &log : nullptr);
    again.seconds += r.seconds;
    again.evaluations += r.evaluations;
    if (again.feasible || again.max_violation < r.max_violation) r = std::move(again);
    s.initial = initial;
  }
  std::string step = "step " + shortNumber(L) + " m";
  if (dh != 0.0) step += ", height " + shortNumber(dh) + " m";
  const std::string how = job.command + " (" + step + ", degree " + std::to_string(s.degree) +
                          (from.empty() ? ", built-in initial guess" : ", started from " + from) + ")";
  const GaitFile f = gaitFile(r, s, rabbit, job.model_file, how);
  if (const fs::path parent = fs::path(out).parent_path(); !parent.empty()) fs::create_directories(parent);
  saveGait(f, out);
  BuiltGait b;
  b.path = out;
  b.step_length = L;
  b.step_height = dh;
  b.feasible = r.feasible;
  b.max_violation = r.max_violation;
  b.objective = r.objective;
  b.evaluations = r.evaluations;
  b.seconds = r.seconds;
  b.started_from = from;
  b.properties = f.properties;
  b.constraints = r.constraints;
  if (progress.gait) progress.gait(b);
  try {
    const GaitFile g = loadGait(out);
    next = gaitParameters(g.gait, g.properties.dtheta_plus);
  } catch (const rcbf::InputError&) {  // no orbit (theta+' = 0): nothing to start the next gait from
    next.reset();
  }
  return b;
}

std::optional<Eigen::VectorXd> parametersOf(const std::string& path) {
  const GaitFile g = loadGait(path);
  return gaitParameters(g.gait, g.properties.dtheta_plus);
}

}  // namespace

int StepGrid::closest(double length) const {
  int best = 0;
  for (int k = 1; k < count; ++k)
    if (std::abs(this->length(k) - length) < std::abs(this->length(best) - length)) best = k;
  return best;
}

void StepGrid::validate() const {
  if (!(first > 0.0 && std::isfinite(first)))
    throw rcbf::InputError("step grid: first: expected a step length > 0 m, got " + shortNumber(first));
  if (!(spacing > 0.0 && std::isfinite(spacing)))
    throw rcbf::InputError("step grid: spacing: expected > 0 m, got " + shortNumber(spacing));
  if (count < 1) throw rcbf::InputError("step grid: count: expected >= 1, got " + std::to_string(count));
}

double HeightGrid::height(int k) const { return std::nearbyint((first + spacing * k) * 1e9) / 1e9; }

int HeightGrid::flat() const {
  for (int k = 0; k < count; ++k)
    if (height(k) == 0.0) return k;
  return -1;
}

void HeightGrid::validate() const {
  if (!(spacing > 0.0 && std::isfinite(spacing)))
    throw rcbf::InputError("height grid: spacing: expected > 0 m, got " + shortNumber(spacing));
  if (count < 1) throw rcbf::InputError("height grid: count: expected >= 1, got " + std::to_string(count));
  if (flat() < 0)
    throw rcbf::InputError("height grid: expected the height 0 among first + spacing k, got first " +
                           shortNumber(first) + ", spacing " + shortNumber(spacing));
}

std::string libraryFileName(double step_length, double step_height) {
  std::ostringstream name;
  name << "rabbit_" << std::fixed << std::setprecision(2) << step_length;
  if (step_height != 0.0) name << '_' << std::showpos << step_height;
  name << ".yaml";
  return name.str();
}

std::vector<BuiltGait> buildGaitLibrary(const Rabbit& rabbit, const GaitLibraryJob& job, const StepGrid& steps,
                                        const std::string& dir, const GaitBuildProgress& progress,
                                        const std::vector<std::optional<Eigen::VectorXd>>& initial) {
  steps.validate();
  std::vector<BuiltGait> built;
  const int mid = steps.closest(0.45);
  std::optional<Eigen::VectorXd> from_mid;
  std::string mid_name;
  for (int dir_sign : {-1, +1}) {
    std::optional<Eigen::VectorXd> init = dir_sign < 0 ? std::nullopt : from_mid;
    std::string from = dir_sign < 0 ? "" : mid_name;
    for (int k = dir_sign < 0 ? mid : mid + 1; k >= 0 && k < steps.count; k += dir_sign) {
      const double L = steps.length(k);
      const std::string name = libraryFileName(L);
      const std::string out = (fs::path(dir) / name).string();
      const bool given = static_cast<std::size_t>(k) < initial.size() && initial[static_cast<std::size_t>(k)];
      if (given) init = initial[static_cast<std::size_t>(k)], from = "the neighbouring load's " + name;
      std::optional<Eigen::VectorXd> next;
      built.push_back(buildOne(rabbit, job, L, 0.0, out, init, from, progress, next));
      init = next;
      from = name;
      if (k == mid) from_mid = init, mid_name = from;
    }
  }
  return built;
}

std::vector<BuiltGait> buildGaitGrid(const std::string& model_path, const GaitLibraryJob& job,
                                     const GaitGridSpec& grid, const std::string& dir,
                                     const GaitBuildProgress& progress) {
  grid.steps.validate();
  const auto& masses = grid.masses;
  const auto& positions = grid.positions;
  if (masses.empty()) throw rcbf::InputError("gait grid: masses: expected at least one mass");
  if (positions.empty()) throw rcbf::InputError("gait grid: positions: expected at least one position");
  for (std::size_t i = 0; i < masses.size(); ++i)
    if (!(masses[i] >= 0.0 && masses[i] <= 100.0 && (i == 0 || masses[i] > masses[i - 1])))
      throw rcbf::InputError("gait grid: masses: expected increasing values in [0, 100] kg, got " +
                             shortNumber(masses[i]));
  for (std::size_t i = 0; i < positions.size(); ++i)
    if (!(positions[i] >= 0.0 && (i == 0 || positions[i] > positions[i - 1])))
      throw rcbf::InputError("gait grid: positions: expected increasing values >= 0 m, got " +
                             shortNumber(positions[i]));
  const int n = grid.steps.count;
  std::vector<BuiltGait> built;
  bool unloaded_done = false;
  // Each position's cells in increasing mass, each gait started from the same step length one mass below.
  for (double d : positions) {
    std::vector<std::optional<Eigen::VectorXd>> previous(static_cast<std::size_t>(n));
    for (double m : masses) {
      const std::string cell = (fs::path(dir) / GaitGrid::cellName(m, d)).string();
      if (m == 0.0 && unloaded_done) {
        for (int k = 0; k < n; ++k)
          previous[static_cast<std::size_t>(k)] =
              parametersOf((fs::path(cell) / libraryFileName(grid.steps.length(k))).string());
        continue;
      }
      Options o;
      o.load_mass = m;
      o.load_position = d;
      const Rabbit rabbit = Rabbit::load(model_path, o);
      if (progress.line) progress.line("gait grid: cell " + GaitGrid::cellName(m, d));
      GaitLibraryJob cell_job = job;
      cell_job.command = job.command + " (load " + shortNumber(m) + " kg at " + shortNumber(d) + " m)";
      const std::vector<BuiltGait> lib = buildGaitLibrary(rabbit, cell_job, grid.steps, cell, progress, previous);
      built.insert(built.end(), lib.begin(), lib.end());
      for (int k = 0; k < n; ++k)
        previous[static_cast<std::size_t>(k)] =
            parametersOf((fs::path(cell) / libraryFileName(grid.steps.length(k))).string());
      if (m == 0.0) unloaded_done = true;
    }
  }
  return built;
}

std::vector<BuiltGait> buildHeightGaitLibrary(const Rabbit& rabbit, const GaitLibraryJob& job, const StepGrid& steps,
                                              const HeightGrid& heights, const std::string& dir,
                                              const GaitBuildProgress& progress) {
  steps.validate();
  heights.validate();
  std::vector<BuiltGait> built = buildGaitLibrary(rabbit, job, steps, dir, progress);
  const int flat = heights.flat();
  for (int k = 0; k < steps.count; ++k) {
    const double L = steps.length(k);
    const std::string flat_name = libraryFileName(L);
    const std::optional<Eigen::VectorXd> flat_p = parametersOf((fs::path(dir) / flat_name).string());
    for (int dir_sign : {+1, -1}) {
      std::optional<Eigen::VectorXd> init = flat_p;
      std::string from = flat_name;
      for (int j = flat + dir_sign; j >= 0 && j < heights.count; j += dir_sign) {
        const double dh = heights.height(j);
        const std::string name = libraryFileName(L, dh);
        std::optional<Eigen::VectorXd> next;
        const std::string out = (fs::path(dir) / name).string();
        const std::string aside = (fs::path(dir) / "infeasible" / name).string();
        built.push_back(buildOne(rabbit, job, L, dh, out, init, from, progress, next));
        // Further starts: the same height one step length shorter, then the fallback folder's same gait.
        std::vector<fs::path> starts;
        if (k > 0) starts.push_back(fs::path(dir) / libraryFileName(steps.length(k - 1), dh));
        if (!job.fallback_folder.empty()) starts.push_back(fs::path(job.fallback_folder) / name);
        for (const fs::path& from_path : starts) {
          if (built.back().feasible || !fs::exists(from_path)) continue;
          const double seconds = built.back().seconds;
          built.back() = buildOne(rabbit, job, L, dh, out, parametersOf(from_path.string()),
                                  from_path.parent_path() == fs::path(dir) ? from_path.filename().string()
                                                                           : from_path.string(),
                                  progress, next);
          built.back().seconds += seconds;
        }
        if (built.back().feasible) {
          init = next;
          from = name;
        } else {  // kept aside (not a library gait); the next height starts from the last feasible one
          fs::create_directories(fs::path(aside).parent_path());
          fs::rename(out, aside);
          built.back().path = aside;
        }
      }
    }
  }
  // A last pass: each gait still aside starts once more from the same height one step length longer.
  for (BuiltGait& b : built) {
    if (b.feasible || b.step_height == 0.0) continue;
    const int k = steps.closest(b.step_length);
    if (k + 1 >= steps.count) continue;
    const std::string longer = libraryFileName(steps.length(k + 1), b.step_height);
    if (!fs::exists(fs::path(dir) / longer)) continue;
    const std::string name = libraryFileName(b.step_length, b.step_height);
    const std::string out = (fs::path(dir) / name).string();
    std::optional<Eigen::VectorXd> next;
    BuiltGait again = buildOne(rabbit, job, b.step_length, b.step_height, out,
                               parametersOf((fs::path(dir) / longer).string()), longer, progress, next);
    again.seconds += b.seconds;
    if (again.feasible) {
      fs::remove(b.path);
    } else {
      fs::rename(out, b.path);
      again.path = b.path;
    }
    b = std::move(again);
  }
  return built;
}

std::vector<BuiltGait> buildStepHeightGrid(const std::string& model_path, const GaitLibraryJob& job,
                                           const StepGrid& steps, const HeightGrid& heights,
                                           const std::vector<double>& masses, std::optional<double> position,
                                           const std::string& dir, const GaitBuildProgress& progress) {
  if (masses.empty()) throw rcbf::InputError("step-height grid: masses: expected at least one mass");
  for (std::size_t i = 0; i < masses.size(); ++i)
    if (!(masses[i] >= 0.0 && masses[i] <= 100.0 && (i == 0 || masses[i] > masses[i - 1])))
      throw rcbf::InputError("step-height grid: masses: expected increasing values in [0, 100] kg, got " +
                             shortNumber(masses[i]));
  const int n = static_cast<int>(masses.size()), middle = (n - 1) / 2;
  std::vector<int> order{middle};
  for (int d = 1; d < n; ++d)
    for (int i : {middle - d, middle + d})
      if (i >= 0 && i < n) order.push_back(i);
  std::vector<BuiltGait> built;
  for (int i : order) {
    const double m = masses[static_cast<std::size_t>(i)];
    Options o;
    o.load_mass = m;
    if (position) o.load_position = *position;
    const Rabbit rabbit = Rabbit::load(model_path, o);
    GaitLibraryJob cell_job = job;
    cell_job.command = job.command + " (load " + shortNumber(m) + " kg)";
    cell_job.fallback_folder.clear();
    if (i != middle) {
      const int toward = i < middle ? i + 1 : i - 1;
      cell_job.fallback_folder =
          (fs::path(dir) / StepHeightGrid::cellName(masses[static_cast<std::size_t>(toward)])).string();
    }
    if (progress.line) progress.line("step-height grid: load " + shortNumber(m) + " kg");
    const std::vector<BuiltGait> lib = buildHeightGaitLibrary(
        rabbit, cell_job, steps, heights, (fs::path(dir) / StepHeightGrid::cellName(m)).string(), progress);
    built.insert(built.end(), lib.begin(), lib.end());
  }
  return built;
}

std::string feasibilityTable(const std::vector<BuiltGait>& gaits, const GaitOptimizerSettings& design) {
  std::vector<const BuiltGait*> rows;
  for (const auto& g : gaits) rows.push_back(&g);
  std::stable_sort(rows.begin(), rows.end(), [](const BuiltGait* a, const BuiltGait* b) {
    return a->step_height != b->step_height ? a->step_height < b->step_height : a->step_length < b->step_length;
  });
  std::ostringstream t;
  t << "# step_length_m step_height_m max_abs_u_Nm (limit " << design.torque_limit << ") min_N_mg (limit "
    << design.min_normal_fraction << ") max_abs_F_over_N (limit " << design.friction
    << ") max_violation feasible seconds file\n";
  for (const BuiltGait* g : rows) {
    const GaitProperties& P = g->properties;
    t << std::fixed << std::setprecision(2) << g->step_length << ' ' << std::showpos << g->step_height
      << std::noshowpos << ' ' << std::setprecision(1) << P.max_abs_torque << ' ' << std::setprecision(3)
      << P.min_normal_force << ' ' << P.max_friction_ratio << ' ' << std::scientific << std::setprecision(2)
      << g->max_violation << ' ' << (g->feasible ? "yes" : "NO") << ' ' << std::fixed << std::setprecision(1)
      << g->seconds << ' ' << fs::path(g->path).filename().string() << '\n';
  }
  return t.str();
}

}  // namespace rcbf::walking

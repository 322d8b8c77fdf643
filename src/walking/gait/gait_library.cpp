#include "rcbf/walking/gait/gait_library.hpp"

#include "rcbf/core/input_error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace rcbf::walking {

Gait blendGaits(const std::vector<std::pair<double, const GaitFile*>>& parts, double& dtheta_plus) {
  if (parts.empty()) throw std::invalid_argument("blendGaits: no gaits");
  Gait g = parts.front().second->gait;
  g.alpha.setZero();
  g.phase.theta_plus = g.phase.theta_minus = 0.0;
  dtheta_plus = 0.0;
  for (const auto& [w, f] : parts) {
    if (f->gait.degree() != g.degree()) throw std::invalid_argument("blendGaits: gaits of different degrees");
    g.alpha += w * f->gait.alpha;
    g.phase.theta_plus += w * f->gait.phase.theta_plus;
    g.phase.theta_minus += w * f->gait.phase.theta_minus;
    dtheta_plus += w * f->properties.dtheta_plus;
  }
  return g;
}

Gait restrictGait(const Gait& gait, double theta_from) {
  const double s0 = (theta_from - gait.phase.theta_plus) / gait.phase.range();
  if (!(s0 > 0.0 && s0 < 1.0))
    throw std::invalid_argument("restrictGait: theta_from must lie inside (theta+, theta-)");
  const int M = gait.degree();
  Gait g = gait;
  // de Casteljau: level j holds P^(j)_i, i = 0..M-j; the right part's k-th point is P^(M-k)_k.
  Eigen::Matrix<double, kNu, Eigen::Dynamic> P = gait.alpha;
  g.alpha.col(M) = P.col(M);
  for (int j = 1; j <= M; ++j) {
    for (int i = 0; i <= M - j; ++i) P.col(i) = (1.0 - s0) * P.col(i) + s0 * P.col(i + 1);
    g.alpha.col(M - j) = P.col(M - j);
  }
  g.phase.theta_plus = theta_from;
  return g;
}

GaitLibrary::GaitLibrary(std::vector<GaitFile> gaits) : gaits_(std::move(gaits)) {
  if (gaits_.empty()) throw std::invalid_argument("gait library: expected at least one gait");
  std::stable_sort(gaits_.begin(), gaits_.end(), [](const GaitFile& a, const GaitFile& b) {
    return a.properties.step_length < b.properties.step_length;
  });
}

int GaitLibrary::closest(double distance) const {
  int best = 0;
  for (int i = 1; i < static_cast<int>(gaits_.size()); ++i)
    if (std::abs(gaits_[i].properties.step_length - distance) <
        std::abs(gaits_[best].properties.step_length - distance))
      best = i;
  return best;
}

std::vector<std::pair<double, int>> GaitLibrary::weights(double distance) const {
  const int n = static_cast<int>(gaits_.size());
  int lo = -1;
  for (int i = 0; i + 1 < n; ++i)
    if (gaits_[i].properties.step_length <= distance && distance <= gaits_[i + 1].properties.step_length) lo = i;
  if (lo < 0 || gaits_[lo].gait.degree() != gaits_[lo + 1].gait.degree()) return {{1.0, closest(distance)}};
  const GaitFile& a = gaits_[static_cast<std::size_t>(lo)];
  const GaitFile& b = gaits_[static_cast<std::size_t>(lo + 1)];
  const double l = (distance - a.properties.step_length) / (b.properties.step_length - a.properties.step_length);
  return {{1.0 - l, lo}, {l, lo + 1}};
}

Gait GaitLibrary::gaitFor(double distance, double& dtheta_plus) const {
  const auto w = weights(distance);
  if (w.size() == 1) {
    const GaitFile& g = gaits_[static_cast<std::size_t>(w[0].second)];
    dtheta_plus = g.properties.dtheta_plus;
    return g.gait;
  }
  const GaitFile& a = gaits_[static_cast<std::size_t>(w[0].second)];
  const GaitFile& b = gaits_[static_cast<std::size_t>(w[1].second)];
  const double l = w[1].first;
  Gait g = a.gait;
  g.alpha = (1.0 - l) * a.gait.alpha + l * b.gait.alpha;
  g.phase.theta_plus = (1.0 - l) * a.gait.phase.theta_plus + l * b.gait.phase.theta_plus;
  g.phase.theta_minus = (1.0 - l) * a.gait.phase.theta_minus + l * b.gait.phase.theta_minus;
  dtheta_plus = (1.0 - l) * a.properties.dtheta_plus + l * b.properties.dtheta_plus;
  return g;
}

namespace {

void checkAxis(const std::vector<double>& v, const char* name) {
  if (v.empty()) throw rcbf::InputError(std::string("gait grid: ") + name + ": expected at least one value");
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1]))
      throw rcbf::InputError(std::string("gait grid: ") + name + ": expected increasing values");
}

// Index i and weight t of the interval [v[i], v[i+1]] holding x (clamped to the axis): x ~ (1-t) v[i] + t v[i+1].
std::pair<int, double> bracket(const std::vector<double>& v, double x) {
  const int n = static_cast<int>(v.size());
  if (n == 1 || x <= v.front()) return {0, 0.0};
  if (x >= v.back()) return {n - 2, 1.0};
  int i = 0;
  while (i + 2 < n && x > v[static_cast<std::size_t>(i + 1)]) ++i;
  return {i, (x - v[static_cast<std::size_t>(i)]) / (v[static_cast<std::size_t>(i + 1)] - v[static_cast<std::size_t>(i)])};
}

}  // namespace

namespace {

// The index of v within 1e-9 of x, appended if none.
int axisIndex(std::vector<double>& v, double x) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i] - x) <= 1e-9) return static_cast<int>(i);
  v.push_back(x);
  return static_cast<int>(v.size()) - 1;
}

}  // namespace

StepHeightLibrary::StepHeightLibrary(std::vector<GaitFile> gaits) {
  if (gaits.empty()) throw rcbf::InputError("step-height library: expected at least one gait");
  for (const auto& g : gaits) {
    axisIndex(lengths_, g.properties.step_length);
    axisIndex(heights_, g.properties.step_height);
  }
  std::sort(lengths_.begin(), lengths_.end());
  std::sort(heights_.begin(), heights_.end());
  const std::size_t nl = lengths_.size(), nh = heights_.size();
  if (gaits.size() != nl * nh)
    throw rcbf::InputError("step-height library: expected one gait per (step length, step height) of a grid " +
                           std::to_string(nl) + " x " + std::to_string(nh) + ", got " + std::to_string(gaits.size()) +
                           " gaits");
  std::vector<int> slot(nl * nh, -1);
  for (std::size_t k = 0; k < gaits.size(); ++k) {
    const auto i = static_cast<std::size_t>(axisIndex(lengths_, gaits[k].properties.step_length));
    const auto j = static_cast<std::size_t>(axisIndex(heights_, gaits[k].properties.step_height));
    if (slot[i * nh + j] >= 0)
      throw rcbf::InputError("step-height library: two gaits for step length " +
                             std::to_string(lengths_[i]) + " m, height " + std::to_string(heights_[j]) + " m");
    if (gaits[k].gait.degree() != gaits.front().gait.degree())
      throw rcbf::InputError("step-height library: gaits of different degrees");
    slot[i * nh + j] = static_cast<int>(k);
  }
  gaits_.reserve(nl * nh);
  for (int k : slot) gaits_.push_back(std::move(gaits[static_cast<std::size_t>(k)]));
}

StepHeightLibrary StepHeightLibrary::load(const std::string& folder, double min_height, double max_height) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder))
    throw rcbf::InputError(folder + ": step-height library not found (make it with `rcbf gait library --height-spacing`)");
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("rabbit_", 0) == 0 && e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  std::vector<GaitFile> gaits;
  for (const auto& f : files) {
    GaitFile g = loadGait(f);
    const double h = g.properties.step_height;
    if (h >= min_height - 1e-9 && h <= max_height + 1e-9) gaits.push_back(std::move(g));
  }
  return StepHeightLibrary(std::move(gaits));
}

const GaitFile& StepHeightLibrary::gait(int i, int j) const {
  return gaits_.at(static_cast<std::size_t>(i) * heights_.size() + static_cast<std::size_t>(j));
}


GaitGrid::GaitGrid(std::vector<double> masses, std::vector<double> positions, std::vector<GaitLibrary> cells)
    : masses_(std::move(masses)), positions_(std::move(positions)), cells_(std::move(cells)) {
  checkAxis(masses_, "masses");
  checkAxis(positions_, "positions");
  if (cells_.size() != masses_.size() * positions_.size())
    throw rcbf::InputError("gait grid: expected one library per (mass, position) cell");
}

std::string GaitGrid::cellName(double mass, double position) {
  if (mass == 0.0) return "m0";
  std::ostringstream s;
  s << 'm' << mass << "_d" << position;
  return s.str();
}

GaitGrid GaitGrid::load(const std::string& folder, std::vector<double> masses, std::vector<double> positions) {
  namespace fs = std::filesystem;
  std::vector<GaitLibrary> cells;
  for (double m : masses)
    for (double d : positions) {
      const fs::path dir = fs::path(folder) / cellName(m, d);
      if (!fs::is_directory(dir))
        throw rcbf::InputError(dir.string() + ": gait grid cell not found (make it with `rcbf gait grid`)");
      std::vector<std::string> files;
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("rabbit_", 0) == 0 && e.path().extension() == ".yaml") files.push_back(e.path().string());
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) throw rcbf::InputError(dir.string() + ": no gait files rabbit_*.yaml");
      std::vector<GaitFile> gaits;
      for (const auto& f : files) gaits.push_back(loadGait(f));
      cells.emplace_back(std::move(gaits));
    }
  return GaitGrid(std::move(masses), std::move(positions), std::move(cells));
}

const GaitLibrary& GaitGrid::cell(int i, int j) const {
  return cells_.at(static_cast<std::size_t>(i) * positions_.size() + static_cast<std::size_t>(j));
}

Gait StepHeightLibrary::gaitFor(double distance, double height, double& dtheta_plus) const {
  const auto [i, tl] = bracket(lengths_, distance);
  const auto [j, th] = bracket(heights_, height);
  const int i1 = std::min(i + 1, static_cast<int>(lengths_.size()) - 1);
  const int j1 = std::min(j + 1, static_cast<int>(heights_.size()) - 1);
  const std::pair<double, std::pair<int, int>> corners[4] = {{(1 - tl) * (1 - th), {i, j}},
                                                             {(1 - tl) * th, {i, j1}},
                                                             {tl * (1 - th), {i1, j}},
                                                             {tl * th, {i1, j1}}};
  std::vector<std::pair<double, const GaitFile*>> parts;
  for (const auto& [w, c] : corners)
    if (w != 0.0) parts.emplace_back(w, &gait(c.first, c.second));
  return blendGaits(parts, dtheta_plus);
}

Gait GaitGrid::gaitFor(double distance, double mass, double position, double& dtheta_plus) const {
  const auto [i, tm] = bracket(masses_, mass);
  const auto [j, tp] = bracket(positions_, position);
  const int i1 = std::min(i + 1, static_cast<int>(masses_.size()) - 1);
  const int j1 = std::min(j + 1, static_cast<int>(positions_.size()) - 1);
  const std::pair<double, std::pair<int, int>> corners[4] = {{(1 - tm) * (1 - tp), {i, j}},
                                                             {(1 - tm) * tp, {i, j1}},
                                                             {tm * (1 - tp), {i1, j}},
                                                             {tm * tp, {i1, j1}}};
  Gait g;
  dtheta_plus = 0.0;
  bool first = true;
  for (const auto& [w, c] : corners) {
    if (w == 0.0) continue;
    double dp = 0.0;
    const Gait gc = cell(c.first, c.second).gaitFor(distance, dp);
    if (first) {
      g = gc;
      g.alpha *= w;
      g.phase.theta_plus *= w;
      g.phase.theta_minus *= w;
      first = false;
    } else {
      if (gc.degree() != g.degree()) throw rcbf::InputError("gait grid: cells of different gait degrees");
      g.alpha += w * gc.alpha;
      g.phase.theta_plus += w * gc.phase.theta_plus;
      g.phase.theta_minus += w * gc.phase.theta_minus;
    }
    dtheta_plus += w * dp;
  }
  return g;
}


StepHeightGrid::StepHeightGrid(std::vector<double> masses, std::vector<StepHeightLibrary> libraries)
    : masses_(std::move(masses)), libraries_(std::move(libraries)) {
  checkAxis(masses_, "masses");
  if (libraries_.size() != masses_.size())
    throw rcbf::InputError("step-height grid: expected one library per mass");
}

std::string StepHeightGrid::cellName(double mass) {
  std::ostringstream s;
  s << 'm' << mass;
  return s.str();
}

StepHeightGrid StepHeightGrid::load(const std::string& folder, std::vector<double> masses, double min_height,
                                    double max_height) {
  std::vector<StepHeightLibrary> libraries;
  for (double m : masses)
    libraries.push_back(
        StepHeightLibrary::load((std::filesystem::path(folder) / cellName(m)).string(), min_height, max_height));
  return StepHeightGrid(std::move(masses), std::move(libraries));
}

Gait StepHeightGrid::gaitFor(double distance, double height, double mass, double& dtheta_plus) const {
  const auto [i, t] = bracket(masses_, mass);
  double dp0 = 0.0;
  Gait g = library(i).gaitFor(distance, height, dp0);
  dtheta_plus = dp0;
  const int i1 = std::min(i + 1, static_cast<int>(masses_.size()) - 1);
  if (t == 0.0 || i1 == i) return g;
  double dp1 = 0.0;
  const Gait g1 = library(i1).gaitFor(distance, height, dp1);
  if (g1.degree() != g.degree()) throw rcbf::InputError("step-height grid: libraries of different gait degrees");
  g.alpha = (1.0 - t) * g.alpha + t * g1.alpha;
  g.phase.theta_plus = (1.0 - t) * g.phase.theta_plus + t * g1.phase.theta_plus;
  g.phase.theta_minus = (1.0 - t) * g.phase.theta_minus + t * g1.phase.theta_minus;
  dtheta_plus = (1.0 - t) * dp0 + t * dp1;
  return g;
}

}  // namespace rcbf::walking

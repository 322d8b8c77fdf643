// Gaits for stones at different heights (gait_optimizer.hpp step_height, gait_library.hpp StepHeightLibrary): the
// pre-impact configuration puts the swing foot at (L, dh); at dh = 0 the optimiser's rows are the flat ones and
// the file has no step_height; the committed library gaits/heights meets its boundary conditions at its height
// (foot at (L, dh), hybrid invariance, periodicity) and blends exactly at its nodes, bilinearly between.
#include "../../common/data_root.hpp"
#include "rcbf/core/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/gait/gait_library.hpp"
#include "rcbf/walking/gait/gait_library_build.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

namespace {

using namespace rcbf::walking;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(defaultModelPath());
  return r;
}

const StepHeightLibrary& heights() {
  // The full grid of the committed library: every step length is feasible at heights -0.15..+0.10 m
  // (gaits/heights/feasibility.txt).
  static const StepHeightLibrary lib = StepHeightLibrary::load(rcbf::resolveDataPath("gaits/heights"), -0.15, 0.10);
  return lib;
}

Vec2 swingFootAt(RabbitWorkspace& ws, const Vec5& q) {
  Vec10 x;
  x << q, Vec5::Zero();
  return swingFoot(rabbit(), ws, x).p;
}

TEST(StepHeight, PreImpactConfigurationPutsTheSwingFootAtLengthAndHeight) {
  RabbitWorkspace ws(rabbit());
  for (double dh : {-0.2, -0.05, 0.0, 0.1, 0.2})
    for (double L : {0.3, 0.45, 0.65}) {
      const Vec5 q = preImpactConfiguration(rabbit(), L, 0.1, 0.25, 0.1, dh);
      const Vec2 p = swingFootAt(ws, q);
      EXPECT_NEAR(p(0), L, 1e-12) << L << " " << dh;
      EXPECT_NEAR(p(1), dh, 1e-12) << L << " " << dh;
    }
  // dh = 0 is the flat formula itself.
  const Vec5 a = preImpactConfiguration(rabbit(), 0.45, 0.1, 0.25, 0.1);
  const Vec5 b = preImpactConfiguration(rabbit(), 0.45, 0.1, 0.25, 0.1, 0.0);
  EXPECT_EQ((a - b).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(preImpactConfiguration(rabbit(), 0.45, 0.1, 0.25, 0.1, 1.0), std::invalid_argument);
}

TEST(StepHeight, FlatSettingsHaveTodaysRowsAndNoStepHeightInTheFile) {
  RabbitWorkspace ws(rabbit());
  const GaitFile flat = loadGait(rcbf::resolveDataPath("gaits/library/rabbit_0.45.yaml"));
  GaitOptimizerSettings s;
  s.step_length = 0.45;
  s.clearance_floor = 0.06;
  const Eigen::VectorXd p = gaitParameters(flat.gait, flat.properties.dtheta_plus);
  const GaitEvaluation e = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  const Gait g = gaitFromParameters(rabbit(), ws, s, p);
  const ZeroDynamics zd = integrateZeroDynamics(rabbit(), ws, g, {s.steps, s.samples});
  const Orbit o = evaluateStep(rabbit(), ws, g, zd, p(p.size() - 1) * p(p.size() - 1), s.samples);
  int clearance = 0;
  for (const auto& r : e.rows) {
    EXPECT_EQ(r.name.rfind("corner", 0), std::string::npos) << r.name;
    if (r.name.rfind("clearance[", 0) == 0) {
      const OrbitSample& S = o.samples[static_cast<std::size_t>(++clearance)];
      EXPECT_EQ(r.value, (s.clearance_floor * 4.0 * S.s * (1.0 - S.s) - S.swing_foot(1)) / s.clearance_mid);
    }
  }
  EXPECT_EQ(clearance, s.samples - 2);
  GaitOptimizerResult res;
  res.gait = g;
  res.orbit = o;
  const std::string text = gaitToYaml(gaitFile(res, s, rabbit(), "models/rabbit.yaml", "test"));
  EXPECT_EQ(text.find("step_height"), std::string::npos);
  EXPECT_EQ(parseGait(text, "flat").properties.step_height, 0.0);
  s.step_height = 0.1;
  const GaitFile up = parseGait(gaitToYaml(gaitFile(res, s, rabbit(), "models/rabbit.yaml", "test")), "up");
  EXPECT_EQ(up.properties.step_height, 0.1);
  const GaitEvaluation eu = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  int corners = 0;
  for (const auto& r : eu.rows) corners += r.name.rfind("corner", 0) == 0;
  EXPECT_EQ(corners, 2);
}

TEST(StepHeight, HeightGridAndFileNames) {
  const HeightGrid h;
  ASSERT_EQ(h.count, 9);
  EXPECT_EQ(h.flat(), 4);
  EXPECT_EQ(h.height(4), 0.0);
  EXPECT_EQ(h.height(7), 0.15);
  EXPECT_EQ(h.height(0), -0.2);
  EXPECT_EQ(libraryFileName(0.45, 0.1), "rabbit_0.45_+0.10.yaml");
  EXPECT_EQ(libraryFileName(0.30, -0.2), "rabbit_0.30_-0.20.yaml");
  EXPECT_EQ(libraryFileName(0.45, 0.0), "rabbit_0.45.yaml");
  EXPECT_THROW((HeightGrid{0.05, 0.05, 3}).validate(), rcbf::InputError);  // no height 0
  EXPECT_THROW((HeightGrid{-0.1, 0.05, 0}).validate(), rcbf::InputError);
}

TEST(StepHeightLibrary, EveryGaitMeetsItsBoundaryConditionsAtItsHeight) {
  namespace fs = std::filesystem;
  EXPECT_EQ(heights().lengths().size(), 8u);
  EXPECT_EQ(heights().heights().size(), 6u);
  EXPECT_THROW(StepHeightLibrary::load(rcbf::resolveDataPath("gaits/heights")), rcbf::InputError);  // holes
  RabbitWorkspace ws(rabbit());
  int n = 0;
  for (const auto& e : fs::directory_iterator(rcbf::resolveDataPath("gaits/heights"))) {
    if (e.path().extension() != ".yaml") continue;
    const GaitFile f = loadGait(e.path().string());
    const std::string at = e.path().filename().string();
    ++n;
    // The swing foot at (L, dh) at theta-, the stance foot at the origin (the foot positions are relative to it).
    const Vec5 q_minus = surfacePoint(f.gait, f.gait.phase.theta_minus).q;
    const Vec2 foot = swingFootAt(ws, q_minus);
    EXPECT_NEAR(foot(0), f.properties.step_length, 1e-9) << at;
    EXPECT_NEAR(foot(1), f.properties.step_height, 1e-9) << at;
    EXPECT_EQ(at, libraryFileName(std::round(f.properties.step_length * 100) / 100, f.properties.step_height));
    // Hybrid invariance: the impact of the end of Z lands on Z.
    EXPECT_LT(hybridInvarianceResidual(rabbit(), ws, f.gait), 1e-9) << at;
    // Periodicity: delta^2 w(theta-) = w+ (the optimiser's equality, 10 x its tolerance 1e-6, at its 100 steps).
    const ZeroDynamics zd = integrateZeroDynamics(rabbit(), ws, f.gait, {100, 26});
    const double w_plus = f.properties.dtheta_plus * f.properties.dtheta_plus;
    EXPECT_LT(std::abs(zd.periodicityDefect(w_plus)) / w_plus, 1e-5) << at;
    bool feasible = false;
    for (const auto& [k, v] : f.provenance) feasible = feasible || (k == "feasible" && v == "true");
    EXPECT_TRUE(feasible) << at;
  }
  EXPECT_EQ(n, 60);  // 72 built, 12 infeasible kept aside in gaits/heights/infeasible
}

TEST(StepHeightLibrary, BlendIsTheGaitAtANodeAndBilinearBetween) {
  const StepHeightLibrary& lib = heights();
  double dp = 0.0;
  for (int i : {0, 3, 7})
    for (int j : {0, 3, 5}) {
      const GaitFile& f = lib.gait(i, j);
      const Gait g = lib.gaitFor(lib.lengths()[i], lib.heights()[j], dp);
      EXPECT_EQ((g.alpha - f.gait.alpha).cwiseAbs().maxCoeff(), 0.0) << i << " " << j;
      EXPECT_EQ(g.phase.theta_plus, f.gait.phase.theta_plus);
      EXPECT_EQ(g.phase.theta_minus, f.gait.phase.theta_minus);
      EXPECT_EQ(dp, f.properties.dtheta_plus);
    }
  const double L = 0.25 * lib.lengths()[2] + 0.75 * lib.lengths()[3];
  const double h = 0.5 * (lib.heights()[3] + lib.heights()[4]);
  const Gait g = lib.gaitFor(L, h, dp);
  Eigen::MatrixXd expected = 0.25 * 0.5 * (lib.gait(2, 3).gait.alpha + lib.gait(2, 4).gait.alpha) +
                             0.75 * 0.5 * (lib.gait(3, 3).gait.alpha + lib.gait(3, 4).gait.alpha);
  EXPECT_LT((g.alpha - expected).cwiseAbs().maxCoeff(), 1e-12);
  // Outside the grid: clamped to the nearest edge.
  const Gait far = lib.gaitFor(2.0, 1.0, dp);
  EXPECT_EQ((far.alpha - lib.gait(7, 5).gait.alpha).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace

namespace {

// The speed band's rows (gait_optimizer.hpp speed_min, speed_max) are (v_min - v) / v_min and (v - v_max) / v_max of
// the orbit's speed v, absent when unset; a band above a gait's own speed moves the optimum into it.
TEST(SpeedBand, RowsAreTheRelativeDistanceToTheBandAndTheOptimumMeetsIt) {
  RabbitWorkspace ws(rabbit());
  const GaitFile flat = loadGait(rcbf::resolveDataPath("gaits/library/rabbit_0.45.yaml"));
  GaitOptimizerSettings s;
  s.step_length = 0.45;
  s.clearance_floor = 0.06;
  s.descent_rate = 0.1;
  const Eigen::VectorXd p = gaitParameters(flat.gait, flat.properties.dtheta_plus);
  auto row = [](const GaitEvaluation& e, const std::string& name) -> std::optional<double> {
    for (const auto& r : e.rows)
      if (r.name == name) return r.value;
    return std::nullopt;
  };
  const GaitEvaluation free = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  EXPECT_FALSE(row(free, "speed_min"));
  EXPECT_FALSE(row(free, "speed_max"));
  const Gait g = gaitFromParameters(rabbit(), ws, s, p);
  const ZeroDynamics zd = integrateZeroDynamics(rabbit(), ws, g, {s.steps, s.samples});
  const double v = evaluateStep(rabbit(), ws, g, zd, p(p.size() - 1) * p(p.size() - 1), s.samples).properties.speed;
  ASSERT_GT(v, 0.3);
  s.speed_min = v + 0.05;
  s.speed_max = v + 0.15;
  const GaitEvaluation band = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  ASSERT_TRUE(row(band, "speed_min") && row(band, "speed_max"));
  EXPECT_DOUBLE_EQ(*row(band, "speed_min"), (*s.speed_min - v) / *s.speed_min);
  EXPECT_DOUBLE_EQ(*row(band, "speed_max"), (v - *s.speed_max) / *s.speed_max);
  EXPECT_GT(*row(band, "speed_min"), 0.0);  // the gait is below the band: the row is violated
  s.initial = p;
  s.max_seconds = 30.0;
  const GaitOptimizerResult r = optimizeGait(rabbit(), s);
  ASSERT_TRUE(r.feasible) << r.max_violation;
  EXPECT_GE(r.orbit.properties.speed, *s.speed_min * (1.0 - 1e-5));
  EXPECT_LE(r.orbit.properties.speed, *s.speed_max * (1.0 + 1e-5));
  s.speed_max = s.speed_min;
  EXPECT_THROW(s.validate(), rcbf::InputError);
}

}  // namespace

namespace {

// The committed grid of step-height libraries by design load (gaits/heights_grid): a node mass gives that
// library's blend exactly, a mass between two nodes their linear blend, a mass outside the axis the end library.
TEST(StepHeightGrid, BlendIsTheLibraryAtANodeMassAndLinearBetween) {
  const StepHeightGrid grid =
      StepHeightGrid::load(rcbf::resolveDataPath("gaits/heights_grid"), {0, 5, 10, 15, 20}, -0.15, 0.10);
  ASSERT_EQ(grid.masses().size(), 5u);
  EXPECT_EQ(StepHeightGrid::cellName(7.5), "m7.5");
  EXPECT_EQ(StepHeightGrid::cellName(0), "m0");
  double dp = 0.0, d5 = 0.0, d10 = 0.0, d20 = 0.0;
  const Gait at5 = grid.library(1).gaitFor(0.47, 0.03, d5), at10 = grid.library(2).gaitFor(0.47, 0.03, d10);
  EXPECT_EQ(grid.gaitFor(0.47, 0.03, 5.0, dp).alpha, at5.alpha);
  EXPECT_EQ(dp, d5);
  const Gait mid = grid.gaitFor(0.47, 0.03, 6.0, dp);
  EXPECT_LT((mid.alpha - (0.8 * at5.alpha + 0.2 * at10.alpha)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(mid.phase.theta_minus, 0.8 * at5.phase.theta_minus + 0.2 * at10.phase.theta_minus, 1e-15);
  EXPECT_NEAR(dp, 0.8 * d5 + 0.2 * d10, 1e-15);
  const Gait heavy = grid.library(4).gaitFor(0.47, 0.03, d20);
  EXPECT_EQ(grid.gaitFor(0.47, 0.03, 30.0, dp).alpha, heavy.alpha);
  // The libraries differ: a load changes the gait.
  EXPECT_GT((at5.alpha - heavy.alpha).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_THROW(StepHeightGrid::load(rcbf::resolveDataPath("gaits/heights_grid"), {0, 7.5}, -0.15, 0.10),
               rcbf::InputError);
  EXPECT_THROW(StepHeightGrid({5, 0}, {grid.library(0), grid.library(1)}), rcbf::InputError);
}

}  // namespace

namespace {

// The reach row (gait_optimizer.hpp reach_R1): at every sample (|r - (-R1, dh)| - (R1 + L + w/2 - inset)) /
// clearance_mid of the swing foot r, the distance outside the footstep barrier's circle O1; absent when unset.
TEST(ReachRow, IsTheDistanceOutsideTheBarriersCircleO1) {
  RabbitWorkspace ws(rabbit());
  const GaitFile g = loadGait(rcbf::resolveDataPath("gaits/heights_grid/m10/rabbit_0.45_+0.05.yaml"));
  GaitOptimizerSettings s;
  s.step_length = 0.45;
  s.step_height = 0.05;
  s.clearance_floor = 0.06;
  s.descent_rate = 0.1;
  const Eigen::VectorXd p = gaitParameters(g.gait, g.properties.dtheta_plus);
  for (const auto& r : evaluateGaitParameters(rabbit(), ws, s, p, s.steps).rows)
    EXPECT_NE(r.name.rfind("reach", 0), 0u) << r.name;
  s.reach_R1 = 0.5;
  const GaitEvaluation e = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  const Gait gait = gaitFromParameters(rabbit(), ws, s, p);
  const ZeroDynamics zd = integrateZeroDynamics(rabbit(), ws, gait, {s.steps, s.samples});
  const Orbit o = evaluateStep(rabbit(), ws, gait, zd, p(p.size() - 1) * p(p.size() - 1), s.samples);
  const double l_max = 0.45 + 0.025 - 0.005;
  int n = 0;
  double worst = -1e9;
  for (const auto& r : e.rows) {
    if (r.name.rfind("reach[", 0) != 0) continue;
    const OrbitSample& S = o.samples[static_cast<std::size_t>(n++)];
    const double want = (std::hypot(S.swing_foot(0) + 0.5, S.swing_foot(1) - 0.05) - (0.5 + l_max)) / s.clearance_mid;
    EXPECT_NEAR(r.value, want, 1e-15);
    worst = std::max(worst, r.value);
  }
  EXPECT_EQ(n, s.samples);
  // The library gait was designed with the row: inside O1 at every sample, on its wall at touch-down at most.
  EXPECT_LE(worst, 1e-5);
  EXPECT_GT(worst, -0.5);
}

}  // namespace

namespace {

// The soft-contact pull row (gait_optimizer.hpp contact_pull_mass): at every sample (m_c a_c - N) / (m g), a_c the
// stance foot's velocity-product acceleration (stanceFootPull) and N the orbit's normal force; absent when unset.
// The committed libraries built with it (gaits/heights_grid_pull, m_c = 200 kg) record it as met, every gait in the
// band the MuJoCo scenarios load (-0.15..+0.10 m) feasible.
TEST(ContactPullRow, IsTheNormalForceShortOfTheLegsPull) {
  namespace fs = std::filesystem;
  RabbitWorkspace ws(rabbit());
  const GaitFile g = loadGait(rcbf::resolveDataPath("gaits/heights_grid_pull/m10/rabbit_0.45_-0.10.yaml"));
  GaitOptimizerSettings s;
  s.step_length = 0.45;
  s.step_height = -0.10;
  s.clearance_floor = 0.06;
  s.descent_rate = 0.1;
  const Eigen::VectorXd p = gaitParameters(g.gait, g.properties.dtheta_plus);
  for (const auto& r : evaluateGaitParameters(rabbit(), ws, s, p, s.steps).rows)
    EXPECT_NE(r.name.rfind("contact_pull", 0), 0u) << r.name;
  s.contact_pull_mass = 200.0;
  const GaitEvaluation e = evaluateGaitParameters(rabbit(), ws, s, p, s.steps);
  // The orbit the optimiser evaluates: the gait of p on this model (hybrid invariance imposed on it).
  const Gait gp = gaitFromParameters(rabbit(), ws, s, p);
  const ZeroDynamics zd = integrateZeroDynamics(rabbit(), ws, gp, {s.steps, s.samples});
  const Orbit o = evaluateStep(rabbit(), ws, gp, zd, g.properties.dtheta_plus * g.properties.dtheta_plus, s.samples);
  const double mg = rabbit().description().totalMass() * rabbit().description().gravity;
  int k = 0;
  for (const auto& r : e.rows) {
    if (r.name.rfind("contact_pull", 0) != 0) continue;
    const OrbitSample& S = o.samples[k++];
    EXPECT_NEAR(r.value, (200.0 * stanceFootPull(rabbit(), S.q, S.dq) - S.lambda(1)) / mg, 1e-12) << r.name;
  }
  EXPECT_EQ(k, s.samples);
  int n = 0;
  for (const char* m : {"m0", "m5", "m10", "m15", "m20"})
    for (const auto& f : fs::directory_iterator(rcbf::resolveDataPath(std::string("gaits/heights_grid_pull/") + m))) {
      if (f.path().extension() != ".yaml") continue;
      const GaitFile gf = loadGait(f.path().string());
      if (gf.properties.step_height < -0.15 - 1e-9 || gf.properties.step_height > 0.10 + 1e-9) continue;
      ++n;
      std::string feasible, pull, mass;
      for (const auto& [key, v] : gf.provenance) {
        if (key == "feasible") feasible = v;
        if (key == "constraint.contact_pull") pull = v;
        if (key == "settings.contact_pull_mass") mass = v;
      }
      EXPECT_EQ(feasible, "true") << m << "/" << f.path().filename();
      EXPECT_EQ(mass, "200") << m << "/" << f.path().filename();
      ASSERT_FALSE(pull.empty()) << m << "/" << f.path().filename();
      EXPECT_LT(std::stod(pull), 1e-5) << m << "/" << f.path().filename();
    }
  EXPECT_EQ(n, 5 * 8 * 6);
}

}  // namespace

// The declared uncertainty set (experiment_config.hpp, uncertainty_set.hpp): parsing (old and new keys, base
// configs, exit-2 messages naming the field), draws (the paper's draw unchanged, ranges, reproducible, independent
// of J), per-link errors in the models (masses, the mirror of an asymmetric robot), and runs.csv repeating a
// run's truth and outcome exactly.
#include "../../common/data_root.hpp"
#include "../../common/files.hpp"
#include "rcbf/walking/robot/model_file.hpp"
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/gait/gait.hpp"
#include "rcbf/walking/robot/rabbit.hpp"
#include "rcbf/walking/robot/rabbit_system.hpp"
#include "rcbf/walking/gait/virtual_constraints.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/walk/walk_setup.hpp"
#include "rcbf/walking/walk/walk.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/walk/walk_output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <stdexcept>

using namespace rcbf::walking;
namespace fs = std::filesystem;

namespace {

std::string errorOf(const std::string& yaml) {
  try {
    parseExperimentConfig(yaml, "x.yaml");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const char* kAll = R"(
uncertainty:
  load: {min: 0, max: 20}
  load_position: {min: 0, max: 0.63}
  links: {mass: 0.1, inertia: 0.1, com: 0.1}
  terrain: {stones: 3, step_min: 0.30, step_max: 0.60, width: 0.05}
)";

}  // namespace

TEST(UncertaintySet, ParsesTheSectionAndKeepsTheOldKeys) {
  const ExperimentConfig c = parseExperimentConfig(kAll, "x.yaml");
  EXPECT_EQ(c.load_min, 0.0);
  EXPECT_EQ(c.load_max, 20.0);
  ASSERT_TRUE(c.load_position && c.load_position_max);
  EXPECT_EQ(*c.load_position, 0.0);
  EXPECT_EQ(*c.load_position_max, 0.63);
  EXPECT_EQ(c.link_errors.mass, 0.1);
  EXPECT_EQ(c.link_errors.com, 0.1);
  EXPECT_EQ(c.terrain.stones, 3);
  EXPECT_EQ(c.terrain.step_max, 0.60);
  // Round trip through YAML.
  ExperimentConfig back = parseExperimentConfig(toYaml(c), "back.yaml");
  back.source = c.source;
  EXPECT_EQ(toJson(back), toJson(c));
  // Old keys: the paper's set; min = max fixes a value; a fixed position range is a fixed position.
  const ExperimentConfig old = parseExperimentConfig("load: {min: 2, max: 9, position: 0.3}\n", "o.yaml");
  EXPECT_EQ(old.load_min, 2.0);
  EXPECT_EQ(*old.load_position, 0.3);
  EXPECT_FALSE(old.load_position_max);
  EXPECT_FALSE(old.link_errors.any());
  const ExperimentConfig fixed =
      parseExperimentConfig("uncertainty: {load: 7.5, load_position: {min: 0.5, max: 0.5}}\n", "f.yaml");
  EXPECT_EQ(fixed.load_min, 7.5);
  EXPECT_EQ(fixed.load_max, 7.5);
  EXPECT_EQ(*fixed.load_position, 0.5);
  EXPECT_FALSE(fixed.load_position_max);
  // The paper's config records no new keys (its campaign identity and summary stay as they were).
  EXPECT_EQ(toJson(ExperimentConfig{}).find("uncertainty"), std::string::npos);
  EXPECT_EQ(toJson(ExperimentConfig{}).find("position_max"), std::string::npos);
}

TEST(UncertaintySet, BadValuesNameTheField) {
  EXPECT_EQ(errorOf("uncertainty: {load: {min: 5, max: 3}}\n"),
            "x.yaml: uncertainty.load.max: expected a value >= min (5), got 3");
  EXPECT_EQ(errorOf("uncertainty: {load: {min: -1, max: 3}}\n"),
            "x.yaml: uncertainty.load.min: expected a value in [0, 100] kg, got -1");
  // Beyond the torso of the config's model file: refused when the model is read (a walk's setup), naming the key.
  EXPECT_EQ(errorOf("uncertainty: {load_position: {min: 0.1, max: 0.9}}\n"), "");
  try {
    loadWalkSetup(parseExperimentConfig("uncertainty: {load_position: {min: 0.1, max: 0.9}}\n", "x.yaml"), {});
    ADD_FAILURE() << "no throw";
  } catch (const rcbf::InputError& e) {
    EXPECT_STREQ(e.what(), "x.yaml: uncertainty.load_position.max: expected a value in [0, 0.63] m (along the torso "
                           "of models/rabbit.yaml from the hip), got 0.9");
  }
  EXPECT_EQ(errorOf("uncertainty: {links: {mass: 0.7}}\n"),
            "x.yaml: uncertainty.links.mass: expected a relative error in [0, 0.5] (e.g. 0.1 for +-10 %), got 0.7");
  EXPECT_EQ(errorOf("uncertainty: {links: {mass: ten}}\n"),
            "x.yaml: uncertainty.links.mass: expected a number, got 'ten'");
  EXPECT_EQ(errorOf("uncertainty: {terrain: {step_min: 0.5, step_max: 0.4}}\n"),
            "x.yaml: uncertainty.terrain.step_max: expected a value >= step_min (0.5), got 0.4");
  EXPECT_EQ(errorOf("uncertainty: {load: {min: 1}}\n"),
            "x.yaml: uncertainty.load: expected a number or a mapping with min and max");
  EXPECT_NE(errorOf("uncertainty: {lode: 3}\n").find("x.yaml: uncertainty.lode: unknown key"), std::string::npos);
  EXPECT_NE(errorOf("load: {min: 1, max: 2}\nuncertainty: {load: 3}\n").find("uncertainty.load: expected the load in one place"),
            std::string::npos);
  EXPECT_NE(errorOf("base: nowhere.yaml\n").find("x.yaml: base: cannot open the base config 'nowhere.yaml'"),
            std::string::npos);
}

TEST(UncertaintySet, BaseConfigsMergeKeyByKey) {
  const fs::path dir = rcbf::testing::tempDir("rcbf_test_uset_", "base");
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "base.yaml") << "controller: {gamma: 700, eps: 0.2}\nload: {min: 1, max: 2}\n"
                                      "terrain: {stones: 4}\n";
  std::ofstream(dir / "sub" / "s.yaml") << "base: ../base.yaml\ncontroller: {gamma: 900}\n"
                                           "uncertainty: {load: {min: 0, max: 20}}\n";
  const ExperimentConfig c = loadExperimentConfig((dir / "sub" / "s.yaml").string());
  EXPECT_EQ(c.controller.gamma, 900.0);  // overridden
  EXPECT_EQ(c.controller.eps, 0.2);      // kept from the base
  EXPECT_EQ(c.terrain.stones, 4);
  EXPECT_EQ(c.load_min, 0.0);            // uncertainty.load replaces the base's load
  EXPECT_EQ(c.load_max, 20.0);
  // The shipped scenarios: heavy is the experiment config with a 0-20 kg load and nothing else changed.
  ExperimentConfig heavy = loadExperimentConfig(rcbf::resolveDataPath("config/scenarios/heavy.yaml"));
  ExperimentConfig paper = loadExperimentConfig(rcbf::resolveDataPath("config/experiment.yaml"));
  EXPECT_EQ(heavy.load_max, 20.0);
  heavy.load_min = paper.load_min;
  heavy.load_max = paper.load_max;
  heavy.source = paper.source;
  EXPECT_EQ(toJson(heavy), toJson(paper));
  ExperimentConfig p2 = loadExperimentConfig(rcbf::resolveDataPath("config/scenarios/paper.yaml"));
  p2.source = paper.source;
  EXPECT_EQ(toJson(p2), toJson(paper));
}

TEST(UncertaintySet, ThePapersDrawIsUnchangedAndTheRangesHold) {
  const ExperimentConfig paper;
  const ExperimentConfig all = parseExperimentConfig(kAll, "x.yaml");
  double pos_lo = 1, pos_hi = 0, err_hi = 0;
  std::set<std::uint64_t> hashes;
  for (int i = 0; i < 500; ++i) {
    const std::uint64_t seed = deriveSeed(11, static_cast<std::uint64_t>(i));
    // The paper's campaign draw, written out independently.
    std::mt19937_64 rng(deriveSeed(seed, 1));
    const double load = 5.0 + 10.0 * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
    const TruthDraw p = drawTruth(seed, paper);
    EXPECT_EQ(p.load, load);
    EXPECT_FALSE(p.load_position);
    EXPECT_FALSE(p.link_errors.any());
    const TruthDraw a = drawTruth(seed, all);
    EXPECT_GE(a.load, 0.0);
    EXPECT_LT(a.load, 20.0);
    ASSERT_TRUE(a.load_position);
    pos_lo = std::min(pos_lo, *a.load_position);
    pos_hi = std::max(pos_hi, *a.load_position);
    EXPECT_LE(a.link_errors.maxAbs(), 0.1);
    err_hi = std::max(err_hi, a.link_errors.maxAbs());
    hashes.insert(linkErrorsHash(a.link_errors));
    // Reproducible, and the same draw as the campaign's run i.
    const RunDraw d = drawRun(11, i, all);
    EXPECT_EQ(d.seed, seed);
    EXPECT_EQ(d.load, a.load);
    EXPECT_EQ(*d.load_position, *a.load_position);
    EXPECT_EQ(linkErrorsHash(d.link_errors), linkErrorsHash(a.link_errors));
  }
  EXPECT_LT(pos_lo, 0.01);
  EXPECT_GT(pos_hi, 0.62);
  EXPECT_GT(err_hi, 0.099);
  EXPECT_EQ(hashes.size(), 500u);
  EXPECT_EQ(linkErrorsHash({}), linkErrorsHash(drawTruth(1, paper).link_errors));
}

TEST(UncertaintySet, LinkErrorsPerturbTheTruthAndTheMirrorSwapsTheLegs) {
  const rcbf::walking::Description d = rcbf::walking::loadModel(rcbf::resolveDataPath("models/rabbit.yaml"));
  const TruthDraw t = drawTruth(deriveSeed(3, 0), parseExperimentConfig(kAll, "x.yaml"));
  rcbf::walking::Options o;
  o.link_errors = t.link_errors;
  const Rabbit r(d, o);
  double m = 0;
  const rcbf::walking::LinkParams* base[] = {&d.torso, &d.femur, &d.femur, &d.tibia, &d.tibia};
  for (int i = 0; i < 5; ++i) m += base[i]->mass * (1.0 + t.link_errors.links[static_cast<std::size_t>(i)].mass);
  EXPECT_NEAR(r.totalMass(), m, 1e-12);
  EXPECT_NEAR(r.pinned().totalMass(), m, 1e-12);
  EXPECT_GT(std::abs(r.totalMass() - d.totalMass()), 1e-6);
  // The mirrored robot (legs' errors exchanged) in the leg-swapped configuration is the same robot: on the
  // floating tree M_mirror(P q) = P M(q) P' with P exchanging the hip and knee coordinates of the two legs.
  o.link_errors = t.link_errors.mirrored();
  const Rabbit mr(d, o);
  Vec7 q;
  q << 0.1, 0.75, 0.05, 0.3, -0.25, 0.2, 0.4;  // [x_hip, z_hip, q_torso, q_hip1, q_hip2, q_knee1, q_knee2]
  Mat7 P = Mat7::Zero();
  const int perm[] = {0, 1, 2, 4, 3, 6, 5};
  for (int i = 0; i < 7; ++i) P(i, perm[i]) = 1.0;
  rcbf::model::Workspace w1(r.floating()), w2(mr.floating());
  const Mat7 M1 = rcbf::model::massMatrix(r.floating(), w1, q);
  const Mat7 M2 = rcbf::model::massMatrix(mr.floating(), w2, P * q);
  EXPECT_LT((P * M1 * P.transpose() - M2).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((M1 - rcbf::model::massMatrix(mr.floating(), w2, q)).cwiseAbs().maxCoeff(), 1e-4);  // asymmetric
}

// J = 1 and J = 2 record the same draws; what runs.csv records (the seed) repeats each run's truth and outcome.
TEST(UncertaintySet, RunsCsvRepeatsTheRunExactly) {
  const ExperimentConfig cfg = parseExperimentConfig(kAll, "all.yaml");
  const fs::path a = rcbf::testing::tempDir("rcbf_test_uset_", "j1"), b = rcbf::testing::tempDir("rcbf_test_uset_", "j2");
  CampaignSettings s;
  s.runs = 3;
  s.seed = 4;
  s.controllers = {ControllerKind::Robust};
  s.out_dir = a.string();
  s.jobs = 1;
  runCampaign(s, cfg, walkWorkers(cfg, s.controllers));
  s.out_dir = b.string();
  s.jobs = 2;
  runCampaign(s, cfg, walkWorkers(cfg, s.controllers));
  EXPECT_EQ(rcbf::testing::sortedLines(a / "runs.csv"), rcbf::testing::sortedLines(b / "runs.csv"));
  const std::vector<RunRecord> runs = readRuns((a / "runs.csv").string());
  ASSERT_EQ(runs.size(), 3u);
  Walker walker(cfg);
  for (const RunRecord& rec : runs) {
    const TruthDraw t = drawTruth(rec.seed, cfg);  // from the recorded seed alone
    EXPECT_EQ(t.load, rec.load);
    EXPECT_EQ(*t.load_position, rec.load_position);
    EXPECT_EQ(t.link_errors.maxAbs(), rec.link_error_max);
    EXPECT_EQ(linkErrorsHash(t.link_errors), rec.link_hash);
    EXPECT_GT(rec.link_error_max, 0.0);
    WalkOptions o;
    o.controller = ControllerKind::Robust;
    o.load = t.load;
    o.load_position = t.load_position;
    o.link_errors = t.link_errors;
    o.seed = rec.seed;
    const WalkResult r = walker.walk(o);
    EXPECT_EQ(formatRunLine(toRunRecord(r, drawRun(s.seed, rec.run, cfg))), formatRunLine(rec));
    // A different link draw (the mirror) changes the run: the record pins the draw down.
    o.link_errors = t.link_errors.mirrored();
    EXPECT_NE(walker.walk(o).sim_time, rec.sim_time);
  }
}

// The asymmetric plant: each valid impact hands the stance role to the other leg, so RabbitSystem switches to the
// mirrored model and back; its flow then uses that model's dynamics.
TEST(UncertaintySet, AsymmetricPlantSwitchesModelsAtEveryValidImpact) {
  const rcbf::walking::Description d = rcbf::walking::loadModel(rcbf::resolveDataPath("models/rabbit.yaml"));
  const TruthDraw t = drawTruth(deriveSeed(5, 1), parseExperimentConfig(kAll, "x.yaml"));
  rcbf::walking::Options o;
  o.link_errors = t.link_errors;
  const Rabbit a(d, o);
  o.link_errors = t.link_errors.mirrored();
  const Rabbit b(d, o);
  RabbitSystem sys(a, {}, &b);
  const GaitFile g = loadGait(rcbf::resolveDataPath("gaits/library/rabbit_0.45.yaml"));
  const Vec10 x_minus = surfaceState(g.gait, g.gait.phase.theta_minus, g.properties.dtheta_plus);
  EXPECT_EQ(&sys.rabbit(), &a);
  Eigen::VectorXd xa(10), xb(10);
  const Vec4 u(10.0, -5.0, 3.0, 1.0);
  sys.flow(0.0, x_minus, u, xa);
  const auto r1 = sys.reset(0, 0.0, x_minus);
  ASSERT_TRUE(r1.valid) << r1.reason;
  EXPECT_EQ(&sys.rabbit(), &b);
  sys.flow(0.0, x_minus, u, xb);
  RabbitWorkspace wb(b);
  EXPECT_LT((xb.tail<5>() - acceleration(b, wb, x_minus, u)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((xb - xa).cwiseAbs().maxCoeff(), 1e-6);
  ASSERT_TRUE(sys.reset(0, 0.0, x_minus).valid);
  EXPECT_EQ(&sys.rabbit(), &a);
  // Without a mirror nothing switches.
  RabbitSystem plain(a);
  ASSERT_TRUE(plain.reset(0, 0.0, x_minus).valid);
  EXPECT_EQ(&plain.rabbit(), &a);
}

// The contact of the MuJoCo plant as part of the uncertainty set (uncertainty.contact): the draw is a function of the
// run seed on its own stream (reproducible per (seed, run), inside its ranges, the other draws unchanged), a walk
// runs on the drawn contact exactly as on a config that fixes those values, runs.csv records it, and the rigid plant
// ignores it.
#include "../../common/data_root.hpp"
#include "../../common/files.hpp"
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/batch/walk_worker.hpp"
#include "rcbf/walking/config/uncertainty_set.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/walk/walk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <sstream>

using namespace rcbf::walking;

namespace {

const char* kContact = R"(
plant: {kind: mujoco}
uncertainty:
  load: {min: 5, max: 15}
  load_position: {min: 0, max: 0.63}
  contact:
    time_constant: {min: 0.002, max: 0.02}
    damping_ratio: {min: 0.5, max: 2}
    friction: {min: 0.6, max: 1.2}
    foot_radius: {min: 0.01, max: 0.03}
)";

double u01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// The first `n` comma-separated cells of a runs.csv line.
std::string firstCells(const std::string& line, int n) {
  std::stringstream ss(line);
  std::string cell, out;
  for (int i = 0; i < n && std::getline(ss, cell, ','); ++i) out += cell + ",";
  return out;
}

}  // namespace

TEST(ContactDraw, ReproducibleInsideItsRangesAndOnItsOwnStream) {
  const ExperimentConfig c = parseExperimentConfig(kContact, "contact.yaml");
  ExperimentConfig without = c;
  without.contact = {};
  // Only friction declared: its draw is the same as with all four declared (each parameter its own U).
  ExperimentConfig friction_only = without;
  friction_only.contact.friction = c.contact.friction;
  double lo[4] = {1, 1, 1, 1}, hi[4] = {0, 0, 0, 0};
  for (int i = 0; i < 500; ++i) {
    const RunDraw d = drawRun(5, i, c);
    ASSERT_TRUE(d.contact);
    // Reproducible per (campaign seed, run), and the run seed's draw.
    const RunDraw again = drawRun(5, i, c);
    EXPECT_EQ(again.contact->timeconst, d.contact->timeconst);
    EXPECT_EQ(again.contact->friction, d.contact->friction);
    EXPECT_EQ(drawOfSeed(d.seed, c).contact->dampratio, d.contact->dampratio);
    // Written out independently: stream 21 of the run seed, four U in order.
    std::mt19937_64 rng(deriveSeed(d.seed, 21));
    const double u[4] = {u01(rng), u01(rng), u01(rng), u01(rng)};
    EXPECT_EQ(d.contact->timeconst, 0.002 + (0.02 - 0.002) * u[0]);
    EXPECT_EQ(d.contact->dampratio, 0.5 + (2.0 - 0.5) * u[1]);
    EXPECT_EQ(d.contact->friction, 0.6 + (1.2 - 0.6) * u[2]);
    EXPECT_EQ(d.contact->foot_radius, 0.01 + (0.03 - 0.01) * u[3]);
    const double v[4] = {d.contact->timeconst, d.contact->dampratio, d.contact->friction, d.contact->foot_radius};
    for (int k = 0; k < 4; ++k) lo[k] = std::min(lo[k], v[k]), hi[k] = std::max(hi[k], v[k]);
    EXPECT_GE(v[0], 0.002);
    EXPECT_LT(v[0], 0.02);
    EXPECT_GE(v[1], 0.5);
    EXPECT_LT(v[1], 2.0);
    EXPECT_GE(v[2], 0.6);
    EXPECT_LT(v[2], 1.2);
    EXPECT_GE(v[3], 0.01);
    EXPECT_LT(v[3], 0.03);
    // The other draws do not move: load, position, terrain seed as without the contact.
    const RunDraw w = drawRun(5, i, without);
    EXPECT_FALSE(w.contact);
    EXPECT_EQ(w.seed, d.seed);
    EXPECT_EQ(w.load, d.load);
    EXPECT_EQ(*w.load_position, *d.load_position);
    const RunDraw f = drawRun(5, i, friction_only);
    ASSERT_TRUE(f.contact);
    EXPECT_EQ(f.contact->friction, d.contact->friction);
    // The undeclared parameters keep the plant's values.
    EXPECT_EQ(f.contact->timeconst, 0.005);
    EXPECT_EQ(f.contact->dampratio, 1.0);
    EXPECT_EQ(f.contact->foot_radius, 0.02);
  }
  // The draws fill their ranges.
  EXPECT_LT(lo[0], 0.0022);
  EXPECT_GT(hi[0], 0.0198);
  EXPECT_LT(lo[1], 0.52);
  EXPECT_GT(hi[1], 1.98);
  EXPECT_LT(lo[2], 0.61);
  EXPECT_GT(hi[2], 1.19);
  EXPECT_NE(drawRun(5, 0, c).contact->timeconst, drawRun(5, 1, c).contact->timeconst);
  EXPECT_NE(drawRun(5, 0, c).contact->timeconst, drawRun(6, 0, c).contact->timeconst);
}

// A run on a drawn contact is the walk of a config whose plant: section fixes those values, bit for bit; runs.csv
// records the drawn values and reads them back exactly.
TEST(ContactDraw, TheWalkRunsOnTheDrawnContactAndRunsCsvRecordsIt) {
  ExperimentConfig c = parseExperimentConfig(kContact, "contact.yaml");
  c.contact.foot_radius.reset();  // the foot radius stays the plant's (0.02 m) here
  c.terrain.stones = 3;
  const auto dir = rcbf::testing::tempDir("rcbf_test_contact_", "campaign");
  CampaignSettings s;
  s.runs = 2;
  s.seed = 9;
  s.controllers = {ControllerKind::Robust};
  s.out_dir = dir.string();
  runCampaign(s, c, walkWorkers(c, s.controllers));
  const std::vector<RunRecord> runs = readRuns((dir / "runs.csv").string());
  ASSERT_EQ(runs.size(), 2u);
  for (const RunRecord& rec : runs) {
    const RunDraw d = drawRun(s.seed, rec.run, c);
    EXPECT_EQ(rec.contact.timeconst, d.contact->timeconst);
    EXPECT_EQ(rec.contact.dampratio, d.contact->dampratio);
    EXPECT_EQ(rec.contact.friction, d.contact->friction);
    EXPECT_EQ(rec.contact.foot_radius, 0.02);
    EXPECT_EQ(parseRunLine(formatRunLine(rec), "line").contact.dampratio, rec.contact.dampratio);
    // The same walk with the contact fixed in plant: instead of drawn.
    ExperimentConfig fixed = c;
    fixed.contact = {};
    applyContact(fixed.plant.mujoco, *d.contact);
    Walker walker(fixed);
    WalkOptions o = walkOptions(d, ControllerKind::Robust);
    o.contact.reset();
    const WalkResult r = walker.walk(o);
    EXPECT_EQ(formatRunLine(toRunRecord(r, d)), formatRunLine(rec));
    // And not the walk of the plant's own contact (the draw is used).
    Walker plain(c);
    WalkOptions p = walkOptions(d, ControllerKind::Robust);
    p.contact.reset();
    const WalkResult q = plain.walk(p);
    EXPECT_EQ(q.contact.timeconst, 0.005);
    EXPECT_FALSE(q.sim_time == r.sim_time && q.extremes.max_slip == r.extremes.max_slip &&
                 q.extremes.min_normal_ratio == r.extremes.min_normal_ratio);
  }
}

// The rigid plant has no contact parameters: a declared contact changes nothing of a rigid run but the recorded
// contact columns.
TEST(ContactDraw, TheRigidPlantIgnoresIt) {
  ExperimentConfig c = parseExperimentConfig(kContact, "contact.yaml");
  c.plant.kind = PlantKind::Rigid;
  c.terrain.stones = 3;
  ExperimentConfig without = c;
  without.contact = {};
  Walker a(c), b(without);
  for (int i = 0; i < 2; ++i) {
    const RunDraw d = drawRun(2, i, c), w = drawRun(2, i, without);
    const RunRecord ra = toRunRecord(a.walk(walkOptions(d, ControllerKind::Robust)), d);
    const RunRecord rb = toRunRecord(b.walk(walkOptions(w, ControllerKind::Robust)), w);
    EXPECT_EQ(firstCells(formatRunLine(ra), 26), firstCells(formatRunLine(rb), 26));
    EXPECT_EQ(ra.contact.timeconst, d.contact->timeconst);  // recorded as drawn
    EXPECT_EQ(rb.contact.timeconst, 0.005);                  // the plant's value when not drawn
  }
}

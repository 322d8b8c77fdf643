// Shards and merge with the cheap deterministic worker of test_campaign.cpp's kind: three shards merged equal the
// whole campaign (runs.csv rows, campaign.json and summary.json byte for byte), --resume works per shard, the
// Wilson interval in summary.json is wilson.hpp's for the counts, and merge refuses a foreign shard, a gap, an
// overlap and an unfinished shard with one line naming what is wrong.
#include "../../common/fake_worker.hpp"
#include "../../common/files.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/batch/campaign.hpp"
#include "rcbf/walking/plant/terrain.hpp"
#include "rcbf/walking/batch/wilson.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using namespace rcbf::walking;
namespace fs = std::filesystem;

namespace {

using rcbf::testing::FakeWorker;
inline WorkerFactory fake() { return rcbf::testing::fakeWorkers(); }

fs::path tempDir(const std::string& name) { return rcbf::testing::tempDir("rcbf_test_shards_", name); }
using rcbf::testing::sortedLines;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

CampaignSettings settings(const std::string& dir, int index = 0, int count = 1, std::uint64_t seed = 11) {
  CampaignSettings s;
  s.runs = 40;
  s.seed = seed;
  s.jobs = 2;
  s.out_dir = tempDir(dir).string();
  s.shard.index = index;
  s.shard.count = count;
  return s;
}

// The message of the InputError that `f` throws ("" if none).
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const rcbf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(CampaignShards, ShardTextParsesAndBadValuesNameTheFlag) {
  const Shard s = parseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(toString(s), "2/5");
  EXPECT_TRUE(s.holds(7));
  EXPECT_FALSE(s.holds(8));
  // Run counts of the slices of 0..12 with K = 5: 3, 3, 3, 2, 2.
  for (int i = 0; i < 5; ++i) EXPECT_EQ((Shard{i, 5}.runs(13)), i < 3 ? 3 : 2) << i;
  for (const char* bad : {"5/5", "1/0", "0/0", "a/b", "1", "-1/3", "1/-3", "1/3/4", "/3", "1/", " 1/3", "1.0/3"}) {
    const std::string what = inputError([&] { parseShard(bad); });
    EXPECT_NE(what.find("--shard"), std::string::npos) << bad << ": " << what;
  }
  CampaignSettings c = settings("bad");
  c.runs = 4;
  c.shard = {0, 5};  // more shards than runs: an empty shard
  EXPECT_NE(inputError([&] { c.validate(); }).find("--shard"), std::string::npos);
  c.shard = {4, 4};
  EXPECT_NE(inputError([&] { c.validate(); }).find("--shard"), std::string::npos);
}

TEST(CampaignShards, ThreeShardsMergedEqualTheWholeCampaign) {
  const ExperimentConfig cfg;
  const CampaignSettings whole = settings("whole");
  const CampaignResult all = runCampaign(whole, cfg, fake());
  ASSERT_TRUE(all.complete);
  std::vector<std::string> dirs;
  for (int i = 0; i < 3; ++i) {
    const CampaignSettings s = settings("s" + std::to_string(i), i, 3);
    const CampaignResult r = runCampaign(s, cfg, fake());
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.records.size(), 2u * (i == 0 ? 14 : 13));  // 40 runs: 14, 13, 13
    for (const auto& rec : r.records) EXPECT_EQ(rec.run % 3, i);
    std::ifstream in(fs::path(s.out_dir) / "summary.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["shard"], nlohmann::json({{"index", i}, {"count", 3}}));
    EXPECT_EQ(j["runs"].get<int>(), 40);
    EXPECT_EQ(j["controllers"]["robust"]["runs"].get<int>(), i == 0 ? 14 : 13);
    dirs.push_back(s.out_dir);
  }
  const fs::path merged = tempDir("merged");
  const CampaignResult m = mergeCampaigns({dirs[2], dirs[0], dirs[1]}, merged.string());  // any order
  EXPECT_TRUE(m.complete);
  ASSERT_EQ(m.records.size(), all.records.size());
  for (std::size_t i = 0; i < all.records.size(); ++i)
    EXPECT_EQ(formatRunLine(m.records[i]), formatRunLine(all.records[i]));
  // The unsharded runs.csv is in completion order, the merged one sorted by (run, controller): same rows.
  EXPECT_EQ(sortedLines(merged / "runs.csv"), sortedLines(fs::path(whole.out_dir) / "runs.csv"));
  std::ifstream rin(merged / "runs.csv");
  std::string line;
  std::getline(rin, line);
  for (const auto& r : all.records) {
    ASSERT_TRUE(std::getline(rin, line));
    EXPECT_EQ(line, formatRunLine(r));
  }
  // campaign.json and summary.json are the unsharded campaign's, byte for byte (same binary, same config).
  EXPECT_EQ(slurp(merged / "campaign.json"), slurp(fs::path(whole.out_dir) / "campaign.json"));
  EXPECT_EQ(slurp(merged / "summary.json"), slurp(fs::path(whole.out_dir) / "summary.json"));
  // So the merged folder is a finished campaign to --resume: nothing left to run.
  CampaignSettings again = whole;
  again.out_dir = merged.string();
  again.resume = true;
  const CampaignResult none = runCampaign(again, cfg, fake());
  EXPECT_TRUE(none.complete);
  EXPECT_EQ(none.new_records, 0);
}

TEST(CampaignShards, SummaryCarriesTheWilsonIntervalOfItsCounts) {
  const ExperimentConfig cfg;
  const CampaignSettings s = settings("wilson", 1, 2);
  runCampaign(s, cfg, fake());
  std::ifstream in(fs::path(s.out_dir) / "summary.json");
  const auto j = nlohmann::json::parse(in);
  int checked = 0;
  for (const auto& [name, c] : j["controllers"].items()) {
    const int k = c["successes"].get<int>(), n = c["runs"].get<int>();
    EXPECT_EQ(n, 20);
    const Interval w = wilsonInterval(k, n);
    EXPECT_EQ(c["wilson95"][0].get<double>(), w.lo) << name;
    EXPECT_EQ(c["wilson95"][1].get<double>(), w.hi) << name;
    // The score interval holds the rate strictly inside unless the rate is 0 or 1.
    const double p = c["success_rate"].get<double>();
    EXPECT_LE(w.lo, p);
    EXPECT_GE(w.hi, p);
    EXPECT_GT(w.hi - w.lo, 0.05);  // n = 20 cannot pin a rate closer than that
    ++checked;
  }
  EXPECT_EQ(checked, 2);
  // The fake's robust controller fails above 14 kg, the nominal one above 6 kg.
  EXPECT_GT(j["controllers"]["robust"]["successes"].get<int>(), 0);
  EXPECT_LT(j["controllers"]["nominal"]["successes"].get<int>(), 20);
}

TEST(CampaignShards, ResumeWorksPerShard) {
  const ExperimentConfig cfg;
  const CampaignSettings ref = settings("ref", 1, 3);
  runCampaign(ref, cfg, fake());
  CampaignSettings s = settings("part", 1, 3);
  s.stop_after = 5;
  const CampaignResult part = runCampaign(s, cfg, fake());
  EXPECT_FALSE(part.complete);
  EXPECT_FALSE(fs::exists(fs::path(s.out_dir) / "summary.json"));
  // A merge refuses the unfinished shard.
  EXPECT_NE(inputError([&] { mergeCampaigns({s.out_dir}, tempDir("m_part").string()); }).find("unfinished"),
            std::string::npos);
  s.stop_after = -1;
  s.resume = true;
  CampaignSettings other = s;
  other.shard = {2, 3};  // resuming into the folder of another shard
  EXPECT_NE(inputError([&] { runCampaign(other, cfg, fake()); }).find("shard"), std::string::npos);
  const CampaignResult rest = runCampaign(s, cfg, fake());
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(rest.new_records, 26 - 5);
  EXPECT_EQ(sortedLines(fs::path(s.out_dir) / "runs.csv"), sortedLines(fs::path(ref.out_dir) / "runs.csv"));
  EXPECT_EQ(slurp(fs::path(s.out_dir) / "summary.json"), slurp(fs::path(ref.out_dir) / "summary.json"));
}

TEST(CampaignShards, MergeRefusesForeignShardsGapsAndOverlaps) {
  const ExperimentConfig cfg;
  std::vector<std::string> d;
  for (int i = 0; i < 3; ++i) {
    const CampaignSettings s = settings("r" + std::to_string(i), i, 3);
    runCampaign(s, cfg, fake());
    d.push_back(s.out_dir);
  }
  const std::string out = tempDir("m_out").string();
  // A foreign shard: the same slice of another seed.
  const CampaignSettings f = settings("foreign", 2, 3, 12);
  runCampaign(f, cfg, fake());
  std::string what = inputError([&] { mergeCampaigns({d[0], d[1], f.out_dir}, out); });
  EXPECT_NE(what.find("foreign shard: seed 12, expected 11"), std::string::npos) << what;
  EXPECT_NE(what.find(f.out_dir), std::string::npos) << what;
  // Another plant (a config difference).
  ExperimentConfig mujoco = cfg;
  mujoco.plant.kind = PlantKind::Mujoco;
  const CampaignSettings p = settings("plant", 2, 3);
  runCampaign(p, mujoco, fake());  // the fake worker ignores the plant; campaign.json records it
  what = inputError([&] { mergeCampaigns({d[0], d[1], p.out_dir}, out); });
  EXPECT_NE(what.find("foreign shard: config differs at /plant/kind (another plant)"), std::string::npos) << what;
  // Another run count or controller list.
  CampaignSettings r = settings("runs", 2, 3);
  r.runs = 41;
  runCampaign(r, cfg, fake());
  what = inputError([&] { mergeCampaigns({d[0], d[1], r.out_dir}, out); });
  EXPECT_NE(what.find("foreign shard: runs 41, expected 40"), std::string::npos) << what;
  CampaignSettings c = settings("ctrl", 2, 3);
  c.controllers = {ControllerKind::Robust};
  runCampaign(c, cfg, fake());
  what = inputError([&] { mergeCampaigns({d[0], d[1], c.out_dir}, out); });
  EXPECT_NE(what.find("foreign shard: controllers"), std::string::npos) << what;
  // A gap: shard 1/3 missing.
  what = inputError([&] { mergeCampaigns({d[0], d[2]}, out); });
  EXPECT_NE(what.find("gap: run 1 (nominal) is in none of the 2 folders: shard 1/3 is missing"), std::string::npos)
      << what;
  // An overlap: a shard given twice, and two slicings that share runs (0/2 holds runs 0, 2, 4, ... of 0/3's too).
  what = inputError([&] { mergeCampaigns({d[0], d[1], d[1], d[2]}, out); });
  EXPECT_NE(what.find("overlap: " + d[1] + " is shard 1/3, like " + d[1]), std::string::npos) << what;
  CampaignSettings half = settings("half", 0, 2);
  half.jobs = 1;  // runs.csv in run-major order: its first record is run 0 (nominal)
  runCampaign(half, cfg, fake());
  what = inputError([&] { mergeCampaigns({d[0], d[1], d[2], half.out_dir}, out); });
  EXPECT_NE(what.find("overlap: run 0 (nominal) is in " + d[0] + " and in " + half.out_dir), std::string::npos)
      << what;
  // A tampered record: a run outside its shard's slice.
  {
    std::ofstream(fs::path(d[0]) / "runs.csv", std::ios::app)
        << formatRunLine(FakeWorker().run(drawRun(11, 1, cfg), ControllerKind::Robust)) << '\n';
  }
  what = inputError([&] { mergeCampaigns({d[0], d[1], d[2]}, out); });
  EXPECT_NE(what.find("run 1 (robust) is not in shard 0/3"), std::string::npos) << what;
  // Not a campaign folder; the output folder one of the shards.
  EXPECT_NE(inputError([&] { mergeCampaigns({out + "_none"}, out); }).find("campaign folder"), std::string::npos);
  EXPECT_NE(inputError([&] { mergeCampaigns({d[1], d[2]}, d[1]); }).find("--out"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));  // every refusal came before anything was written
}

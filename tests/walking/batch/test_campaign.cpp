// Campaign machinery with a cheap deterministic worker: draws, J-independence, resume, partial-line recovery,
// summary counts. (The real walking pipeline is exercised by tests/apps/test_cli_campaign.cpp.)
#include "../../common/data_root.hpp"
#include "../../common/fake_worker.hpp"
#include "../../common/files.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/batch/campaign.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <memory>
#include <mutex>
#include <filesystem>
#include <fstream>
#include <set>

using namespace rcbf::walking;
namespace fs = std::filesystem;

namespace {

using rcbf::testing::FakeWorker;
inline WorkerFactory fake() { return rcbf::testing::fakeWorkers(); }

fs::path tempDir(const std::string& name) { return rcbf::testing::tempDir("rcbf_test_campaign_", name); }
using rcbf::testing::sortedLines;


TEST(CampaignSettings, UnknownControllerIsAnInputError) {
  try {
    parseControllerList("robust,magic", "--controllers");
    FAIL() << "no throw";
  } catch (const rcbf::InputError& e) {
    EXPECT_STREQ(e.what(), "--controllers: expected nominal, robust, clf, robust-clf or adaptive, got 'magic'");
  }
}

}  // namespace

TEST(Campaign, DrawsAreDeterministicAndInTheLoadRange) {
  const ExperimentConfig cfg;
  double lo = 100, hi = 0;
  std::set<std::uint64_t> seeds;
  for (int i = 0; i < 1000; ++i) {
    const RunDraw d = drawRun(7, i, cfg);
    EXPECT_EQ(d.seed, drawRun(7, i, cfg).seed);
    EXPECT_EQ(d.load, drawRun(7, i, cfg).load);
    lo = std::min(lo, d.load);
    hi = std::max(hi, d.load);
    seeds.insert(d.seed);
  }
  EXPECT_GE(lo, 5.0);
  EXPECT_LT(hi, 15.0);
  EXPECT_LT(lo, 5.1);
  EXPECT_GT(hi, 14.9);
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(drawRun(7, 0, cfg).seed, drawRun(8, 0, cfg).seed);
}

TEST(Campaign, RunLineRoundTripsExactly) {
  RunRecord r = FakeWorker().run(drawRun(3, 5, ExperimentConfig()), ControllerKind::Robust);
  r.fail_margin = -0.0123456789012345;
  r.qp_fallbacks = 17;
  const RunRecord s = parseRunLine(formatRunLine(r), "line");
  EXPECT_EQ(formatRunLine(s), formatRunLine(r));
  EXPECT_EQ(s.seed, r.seed);
  EXPECT_EQ(s.load, r.load);
  EXPECT_EQ(s.fail_margin, r.fail_margin);
  EXPECT_THROW(parseRunLine("1,2,3", "bad"), std::invalid_argument);
}

// The progress goes to the caller's callback (the library prints nothing): one Record report a record, in order,
// done 1..total, the live counts ending at the summary's, the ETA 0 at the end.
TEST(Campaign, ReportsEveryRecordThroughTheProgressCallback) {
  const ExperimentConfig cfg;
  CampaignSettings s;
  s.runs = 12;
  s.seed = 11;
  s.jobs = 2;
  s.out_dir = tempDir("progress").string();
  std::vector<Progress> reports;
  s.on_progress = [&reports](const Progress& p) { reports.push_back(p); };
  const CampaignResult r = runCampaign(s, cfg, fake());
  ASSERT_EQ(reports.size(), 24u);
  for (std::size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].kind, Progress::Kind::Record);
    EXPECT_EQ(reports[k].done, static_cast<int>(k) + 1);
    EXPECT_EQ(reports[k].total, 24);
    EXPECT_EQ(reports[k].label, "");
    EXPECT_GE(reports[k].eta_s, 0.0);
  }
  EXPECT_EQ(reports.back().eta_s, 0.0);
  for (const auto& [name, c] : r.controllers) {
    EXPECT_EQ(reports.back().live.at(name).runs, c.runs) << name;
    EXPECT_EQ(reports.back().live.at(name).successes, c.successes) << name;
  }
}

TEST(Campaign, ResultsDoNotDependOnTheNumberOfJobs) {
  const ExperimentConfig cfg;
  CampaignSettings s;
  s.runs = 40;
  s.seed = 11;
  s.out_dir = tempDir("j1").string();
  s.jobs = 1;
  const CampaignResult a = runCampaign(s, cfg, fake());
  s.out_dir = tempDir("j2").string();
  s.jobs = 2;
  const CampaignResult b = runCampaign(s, cfg, fake());
  ASSERT_TRUE(a.complete && b.complete);
  EXPECT_EQ(a.records.size(), 80u);
  EXPECT_EQ(sortedLines(fs::temp_directory_path() / "rcbf_test_campaign_j1" / "runs.csv"),
            sortedLines(fs::path(s.out_dir) / "runs.csv"));
  std::ifstream ja(fs::temp_directory_path() / "rcbf_test_campaign_j1" / "summary.json");
  std::ifstream jb(fs::path(s.out_dir) / "summary.json");
  const auto sa = nlohmann::json::parse(ja), sb = nlohmann::json::parse(jb);
  EXPECT_EQ(sa["controllers"], sb["controllers"]);
  // Summary counts agree with the records.
  int robust_ok = 0;
  for (const auto& r : a.records) robust_ok += r.controller == ControllerKind::Robust && r.success;
  EXPECT_EQ(sa["controllers"]["robust"]["successes"].get<int>(), robust_ok);
  EXPECT_EQ(sa["controllers"]["robust"]["success_rate"].get<double>(), robust_ok / 40.0);
  const int nominal_fail = 40 - sa["controllers"]["nominal"]["successes"].get<int>();
  EXPECT_EQ(sa["controllers"]["nominal"]["failures"]["outside_stone"].get<int>(), nominal_fail);
}

// Two campaigns (another seed each) run as one pool (CampaignRun + joinQueues + runOnThreads with a factory each, as
// the stress suite runs its scenarios): items come campaign by campaign, each record reaches its own runs.csv, and
// every folder equals its campaign run alone; a thread makes at most one worker per campaign.
TEST(Campaign, JoinedCampaignsEqualEachRunAlone) {
  const ExperimentConfig cfg;
  std::vector<CampaignSettings> settings(2);
  for (int c = 0; c < 2; ++c) {
    settings[c].runs = 30;
    settings[c].seed = 11 + static_cast<std::uint64_t>(c);
    settings[c].jobs = 1;
    settings[c].out_dir = tempDir("alone" + std::to_string(c)).string();
    ASSERT_TRUE(runCampaign(settings[c], cfg, fake()).complete);
  }
  std::vector<std::unique_ptr<CampaignRun>> runs;
  std::vector<WorkQueue> queues;
  std::vector<fs::path> dirs;
  for (int c = 0; c < 2; ++c) {
    CampaignSettings s = settings[c];
    dirs.push_back(tempDir("joined" + std::to_string(c)));
    s.out_dir = dirs.back().string();
    runs.push_back(std::make_unique<CampaignRun>(s, cfg));
    queues.push_back(runs.back()->queue());
  }
  EXPECT_EQ(runs[0]->pending(), 60);
  const WorkQueue joined = joinQueues(queues);
  std::mutex mutex;
  std::vector<int> order;
  std::array<int, 2> made{0, 0};
  WorkQueue watched = joined;
  watched.next = [&]() -> std::optional<WorkItem> {
    std::lock_guard<std::mutex> lock(mutex);
    std::optional<WorkItem> item = joined.next();
    if (item) order.push_back(item->campaign);
    return item;
  };
  std::vector<WorkerFactory> factories;
  for (int c = 0; c < 2; ++c)
    factories.push_back([&, c] {
      std::lock_guard<std::mutex> lock(mutex);
      ++made[c];
      return fake()();
    });
  runOnThreads(3, factories, watched);
  ASSERT_EQ(order.size(), 120u);
  EXPECT_TRUE(std::is_sorted(order.begin(), order.end()));  // campaign 0's items first
  EXPECT_EQ(std::count(order.begin(), order.end(), 1), 60);
  EXPECT_LE(made[0], 3);
  EXPECT_LE(made[1], 3);
  EXPECT_GE(made[1], 1);
  for (int c = 0; c < 2; ++c) {
    const CampaignResult r = runs[c]->finish();
    ASSERT_TRUE(r.complete);
    EXPECT_EQ(r.new_records, 60);
    EXPECT_EQ(sortedLines(dirs[c] / "runs.csv"), sortedLines(fs::path(settings[c].out_dir) / "runs.csv"));
    EXPECT_EQ(sortedLines(dirs[c] / "runs.csv").size(), 61u);
    EXPECT_EQ(sortedLines(dirs[c] / "summary.json"), sortedLines(fs::path(settings[c].out_dir) / "summary.json"));
  }
  EXPECT_THROW(joined.deliver(2, RunRecord()), std::logic_error);
}

TEST(Campaign, ResumeAfterAnInterruptionGivesTheSameResults) {
  const ExperimentConfig cfg;
  CampaignSettings s;
  s.runs = 30;
  s.seed = 5;
  s.jobs = 2;
  s.out_dir = tempDir("full").string();
  const CampaignResult full = runCampaign(s, cfg, fake());

  s.out_dir = tempDir("resumed").string();
  s.stop_after = 13;
  const CampaignResult part = runCampaign(s, cfg, fake());
  EXPECT_FALSE(part.complete);
  EXPECT_EQ(part.new_records, 13);
  EXPECT_FALSE(fs::exists(fs::path(s.out_dir) / "summary.json"));
  // Simulate a kill in the middle of a write: a partial last line.
  { std::ofstream(fs::path(s.out_dir) / "runs.csv", std::ios::app) << "14,123,7.5,0.4"; }
  s.stop_after = -1;
  s.resume = true;
  const CampaignResult rest = runCampaign(s, cfg, fake());
  EXPECT_TRUE(rest.complete);
  EXPECT_EQ(rest.new_records, 60 - 13);
  EXPECT_EQ(sortedLines(fs::path(s.out_dir) / "runs.csv"), sortedLines(fs::temp_directory_path() / "rcbf_test_campaign_full" / "runs.csv"));
  ASSERT_EQ(rest.records.size(), full.records.size());
  for (std::size_t i = 0; i < full.records.size(); ++i)
    EXPECT_EQ(formatRunLine(rest.records[i]), formatRunLine(full.records[i]));
}

TEST(Campaign, ResumeRefusesADifferentCampaign) {
  const ExperimentConfig cfg;
  CampaignSettings s;
  s.runs = 4;
  s.seed = 1;
  s.out_dir = tempDir("other").string();
  runCampaign(s, cfg, fake());
  s.seed = 2;
  s.resume = true;
  EXPECT_THROW(runCampaign(s, cfg, fake()), std::invalid_argument);
}

TEST(Campaign, BadSettingsAreRejected) {
  CampaignSettings s;
  s.out_dir = tempDir("bad").string();
  s.jobs = 0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.jobs = 1;
  s.controllers = {ControllerKind::Robust, ControllerKind::Robust};
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.controllers = {};
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s.controllers = {ControllerKind::Robust};
  s.runs = 0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
}

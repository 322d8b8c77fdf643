// runs.csv as --resume reads it: the findings of the fuzz targets fuzz_runs and fuzz_resume (docs/reliability.md),
// each as the behaviour it must keep: every number formatRunLine writes reads back, an integer column outside int is
// bad input (not undefined behaviour), a bad plant column is bad input (exit 2, not 3), and a resumed runs.csv
// must hold only this campaign's records, each once, refused before anything is rewritten.
#include "../../common/data_root.hpp"
#include "../../common/fake_worker.hpp"
#include "../../common/files.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/batch/campaign.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>

using namespace rcbf::walking;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The message of the rcbf::InputError that f throws ("" if none).
template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const rcbf::InputError& e) {
    return e.what();
  }
  return "";
}

RunRecord sample() { return rcbf::testing::FakeWorker().run(drawRun(3, 5, ExperimentConfig()), ControllerKind::Robust); }

// The line of `r` with column `col` (0-based) replaced by `value`.
std::string withColumn(const RunRecord& r, int col, const std::string& value) {
  std::string line = formatRunLine(r);
  std::size_t a = 0;
  for (int i = 0; i < col; ++i) a = line.find(',', a) + 1;
  const std::size_t b = line.find(',', a);
  return line.replace(a, b == std::string::npos ? std::string::npos : b - a, value);
}

}  // namespace

TEST(RunsCsv, SubnormalAndExtremeNumbersReadBackBitForBit) {
  RunRecord r = sample();
  r.max_slip = std::numeric_limits<double>::denorm_min();  // 4.9406564584124654e-324: std::stod refused it
  r.fail_margin = -2.2250738585072009e-308;
  r.max_abs_u = std::numeric_limits<double>::max();
  const RunRecord s = parseRunLine(formatRunLine(r), "line");
  EXPECT_EQ(s.max_slip, r.max_slip);
  EXPECT_EQ(s.fail_margin, r.fail_margin);
  EXPECT_EQ(s.max_abs_u, r.max_abs_u);
  EXPECT_EQ(formatRunLine(s), formatRunLine(r));
  // A number past the largest double (overflow) is still refused, naming its column.
  EXPECT_NE(inputError([&] { parseRunLine(withColumn(r, 2, "1e999"), "runs.csv:2"); })
                .find("runs.csv:2: column load: expected a number, got '1e999'"),
            std::string::npos);
}

TEST(RunsCsv, IntegerColumnsOutsideIntOrWithAFractionAreInputErrors) {
  const RunRecord r = sample();
  // run, fail_step, steps, qp_fallbacks: columns 0, 8, 11, 18.
  for (const auto& [col, name] : {std::pair{0, "run"}, {8, "fail_step"}, {11, "steps"}, {18, "qp_fallbacks"}})
    for (const std::string v : {"1e300", "-3e9", "nan", "2.5"}) {
      const std::string e = inputError([&] { parseRunLine(withColumn(r, col, v), "runs.csv:4"); });
      EXPECT_EQ(e, std::string("runs.csv:4: column ") + name + ": expected an integer, got '" + v + "'") << v;
    }
  EXPECT_EQ(parseRunLine(withColumn(r, 0, "2147483647"), "x").run, 2147483647);
}

TEST(RunsCsv, ABadPlantColumnIsAnInputError) {
  EXPECT_EQ(inputError([&] { parseRunLine(withColumn(sample(), 23, "water"), "runs.csv:2"); }),
            "runs.csv:2: column plant: expected rigid or mujoco, got 'water'");
}

TEST(Resume, RefusesRecordsThatAreNotThisCampaignsBeforeRewritingAnything) {
  const ExperimentConfig cfg;
  CampaignSettings s;
  s.runs = 3;
  s.seed = 1;
  s.out_dir = rcbf::testing::tempDir("rcbf_test_resume_checks", "").string();
  const CampaignResult full = runCampaign(s, cfg, rcbf::testing::fakeWorkers());
  ASSERT_EQ(full.records.size(), 6u);
  const fs::path runs = fs::path(s.out_dir) / "runs.csv";
  const std::string good = slurp(runs);
  RunRecord foreign_run = full.records[0], foreign_seed = full.records[0], foreign_controller = full.records[0];
  foreign_run.run = 7;
  foreign_seed.seed += 1;
  foreign_controller.controller = ControllerKind::Clf;
  const std::string line0 = formatRunLine(full.records[0]);
  const std::vector<std::pair<std::string, std::string>> cases{
      {formatRunLine(foreign_run), ": run 7 controller '" + std::string(toString(foreign_run.controller)) +
                                       "': expected a run of this campaign (0..2); remove it or drop --resume"},
      {formatRunLine(foreign_seed), "is not the draw's (campaign seed 1)"},
      {formatRunLine(foreign_controller), ": run 0 controller 'clf': expected one of the campaign's controllers"},
      {line0, ": run 0 controller '" + std::string(toString(full.records[0].controller)) + "': expected once, found twice"},
  };
  s.resume = true;
  for (const auto& [line, message] : cases) {
    // Appended after the complete records, then a partial line (a kill mid-write) that a resume would drop.
    const std::string bad = good + line + "\n" + "2,7,1.5";
    { std::ofstream(runs, std::ios::binary | std::ios::trunc) << bad; }
    const std::string e = inputError([&] { runCampaign(s, cfg, rcbf::testing::fakeWorkers()); });
    EXPECT_EQ(e.rfind(runs.string(), 0), 0u) << e;
    EXPECT_NE(e.find(message), std::string::npos) << e;
    EXPECT_EQ(slurp(runs), bad) << "runs.csv was rewritten before the refusal";
  }
  // The same folder with only its own records resumes to the same file.
  { std::ofstream(runs, std::ios::binary | std::ios::trunc) << good; }
  const CampaignResult again = runCampaign(s, cfg, rcbf::testing::fakeWorkers());
  EXPECT_TRUE(again.complete);
  EXPECT_EQ(again.new_records, 0);
  EXPECT_EQ(slurp(runs), good);
}

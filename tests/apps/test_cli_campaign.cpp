// `rcbf campaign` / `rcbf walk` end to end with the real walking pipeline: outputs exist and parse, counts are
// right, J = 1 and J = 2 give the same runs, --resume after an interruption gives the same runs, and bad flags or
// configs get a one-line error and exit code 2.
#include "../common/command.hpp"
#include "../common/files.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <mujoco/mujoco.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Output = rcbf::testing::CommandOutput;

Output runRcbf(const std::string& args) {
  return rcbf::testing::runCommand(std::string(RCBF_BINARY_DIR) + "/rcbf " + args);
}

fs::path tempDir(const std::string& name) { return rcbf::testing::tempDir("rcbf_test_cli_", name); }
using rcbf::testing::sortedLines;

int countLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(CliCampaign, FourRunsProduceCompleteParseableOutputs) {
  const fs::path dir = tempDir("four");
  const Output o = runRcbf("campaign --runs 4 --seed 21 --jobs 2 --no-plots --no-progress --out " + dir.string());
  ASSERT_EQ(o.code, 0) << o.text;
  const auto lines = sortedLines(dir / "runs.csv");
  ASSERT_EQ(lines.size(), 1u + 8u);  // header + 4 runs x 2 controllers
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* c : {"nominal", "robust"}) {
    const auto& s = j["controllers"][c];
    EXPECT_EQ(s["runs"].get<int>(), 4);
    int failures = 0;
    for (const auto& [reason, n] : s["failures"].items()) failures += n.get<int>();
    EXPECT_EQ(s["successes"].get<int>() + failures, 4);
    EXPECT_DOUBLE_EQ(s["success_rate"].get<double>(), s["successes"].get<int>() / 4.0);
  }
  EXPECT_EQ(j["seed"].get<int>(), 21);
  EXPECT_TRUE(j.contains("version"));
  EXPECT_TRUE(j.at("qp_kernel") == "generic" || j.at("qp_kernel") == "avx2-fma") << j.at("qp_kernel");
  EXPECT_TRUE(j["config"].contains("controller"));
}

TEST(CliCampaign, OneAndTwoJobsGiveIdenticalRuns) {
  const fs::path a = tempDir("j1"), b = tempDir("j2");
  ASSERT_EQ(runRcbf("campaign --runs 3 --seed 5 --jobs 1 --no-plots --no-progress --out " + a.string()).code, 0);
  ASSERT_EQ(runRcbf("campaign --runs 3 --seed 5 --jobs 2 --no-plots --no-progress --out " + b.string()).code, 0);
  EXPECT_EQ(sortedLines(a / "runs.csv"), sortedLines(b / "runs.csv"));
}

TEST(CliCampaign, ResumeAfterAnInterruptionGivesTheSameRuns) {
  const fs::path full = tempDir("full"), part = tempDir("part");
  ASSERT_EQ(runRcbf("campaign --runs 3 --seed 9 --jobs 2 --no-plots --no-progress --out " + full.string()).code, 0);
  const Output stopped =
      runRcbf("campaign --runs 3 --seed 9 --jobs 2 --no-plots --no-progress --stop-after 2 --out " + part.string());
  ASSERT_EQ(stopped.code, 0) << stopped.text;
  EXPECT_NE(stopped.text.find("incomplete"), std::string::npos);
  EXPECT_EQ(sortedLines(part / "runs.csv").size(), 1u + 2u);
  EXPECT_FALSE(fs::exists(part / "summary.json"));
  const Output resumed = runRcbf("campaign --runs 3 --seed 9 --jobs 2 --no-plots --no-progress --resume --out " + part.string());
  ASSERT_EQ(resumed.code, 0) << resumed.text;
  EXPECT_NE(resumed.text.find("4 new runs"), std::string::npos) << resumed.text;
  EXPECT_EQ(sortedLines(part / "runs.csv"), sortedLines(full / "runs.csv"));
  std::ifstream ia(full / "summary.json"), ib(part / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(ia)["controllers"], nlohmann::json::parse(ib)["controllers"]);
}

TEST(CliCampaign, BadFlagsAndConfigsGetOneLineErrors) {
  const fs::path dir = tempDir("bad");
  struct Case {
    std::string args, needle;
  };
  fs::create_directories(dir);
  { std::ofstream(dir / "bad.yaml") << "controller: {eps: 2}\n"; }
  { std::ofstream(dir / "loose.yaml") << "failure: {friction: 0.95}\n"; }
  { std::ofstream(dir / "plant.yaml") << "plant: {kind: mujoco, friction: 7}\n"; }
  { std::ofstream(dir / "solref.yaml") << "plant: {solref: [0.0001, 1]}\n"; }
  const std::vector<Case> cases{
      {"campaign --runs 0 --out " + dir.string(), "--runs"},
      {"campaign --runs 2 --jobs 0 --out " + dir.string(), "--jobs"},
      {"campaign --runs 2 --controllers robust,magic --out " + dir.string(), "magic"},
      {"campaign --runs 2 --config " + (dir / "bad.yaml").string() + " --out " + dir.string(), "controller.eps"},
      {"campaign --runs 2 --config " + (dir / "loose.yaml").string() + " --out " + dir.string(), "never loosened"},
      {"campaign --runs 2 --config /nonexistent.yaml --out " + dir.string(), "/nonexistent.yaml"},
      {"campaign --runs 2 --config " + (dir / "plant.yaml").string() + " --out " + dir.string(), "plant.friction"},
      {"model --mjcf " + (dir / "m.xml").string() + " --config " + (dir / "solref.yaml").string(), "plant.solref"},
      {"walk --controller fast --out " + dir.string(), "controller"},
      {"walk --load -3 --out " + dir.string(), "--load"},
      {"bounds --load-max -1 --out " + (dir / "b.yaml").string(), "--load-max"},
      {"bounds --method guess --out " + (dir / "b.yaml").string(), "--method"},
      {"bounds --max-delta2 1 --out " + (dir / "b.yaml").string(), "--max-delta2"},
      {"bounds --robust-passes 11 --out " + (dir / "b.yaml").string(), "--robust-passes"},
      {"gait optimize --clearance-floor -0.1 --out " + (dir / "g.yaml").string(), "--clearance-floor"},
      {"bench qp --kernel sse9 --walking-problems 0", "--kernel"},
  };
  for (const auto& c : cases) {
    const Output o = runRcbf(c.args);
    EXPECT_EQ(o.code, 2) << c.args << "\n" << o.text;
    EXPECT_EQ(countLines(o.text), 1) << c.args << "\n" << o.text;
    EXPECT_NE(o.text.find(c.needle), std::string::npos) << c.args << "\n" << o.text;
  }
}

// `rcbf model --mjcf FILE` writes a model MuJoCo loads, with the load and the four motors.
TEST(CliModel, MjcfExportLoadsInMujoco) {
  const fs::path dir = tempDir("mjcf");
  fs::create_directories(dir);
  const std::string file = (dir / "rabbit.xml").string();
  const Output o = runRcbf("model --load 15 --load-position 0.5 --mjcf " + file);
  ASSERT_EQ(o.code, 0) << o.text;
  char error[1000] = "";
  mjModel* m = mj_loadXML(file.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nq, 7);
  EXPECT_EQ(m->nu, 4);
  const int load = mj_name2id(m, mjOBJ_BODY, "load");
  ASSERT_GE(load, 0);
  EXPECT_EQ(m->body_mass[load], 15.0);
  EXPECT_EQ(m->body_pos[3 * load + 2], 0.5);
  EXPECT_NEAR(mj_getTotalmass(m), 47.0, 1e-12);
  mj_deleteModel(m);
}

// A small `rcbf bench qp`: one JSON object with the kernel it ran, the three random classes, and our solutions
// against ALGLIB's (no timing is asserted: only that the fields exist and are positive).
TEST(CliBenchQp, SmallRunRecordsKernelAndAgreesWithAlglib) {
  const Output o = runRcbf("bench qp --problems 30 --alglib-problems 5 --passes 1 --walking-problems 0 --kernel generic");
  ASSERT_EQ(o.code, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text.substr(o.text.find('{')));
  EXPECT_EQ(j.at("kernel"), "generic");
  EXPECT_GT(j.at("timer_overhead_us").get<double>(), 0.0);
#if defined(__x86_64__)
  // The clock estimate is a physical quantity: a core between 0.3 and 10 GHz.
  EXPECT_GT(j.at("clock_ghz_end").get<double>(), 0.3);
  EXPECT_LT(j.at("clock_ghz_end").get<double>(), 10.0);
#endif
  ASSERT_EQ(j.at("classes").size(), 3u);
  for (const auto& c : j.at("classes")) {
    EXPECT_EQ(c.at("ours").at("kernel"), "generic");
    EXPECT_EQ(c.at("ours").at("solved"), 30) << c.at("name");
    EXPECT_EQ(c.at("alglib").at("not_both_solved"), 0) << c.at("name");
    EXPECT_LT(c.at("max_solution_diff_rel").get<double>(), 1e-6) << c.at("name");
    EXPECT_GT(c.at("ours").at("median_us").get<double>(), 0.0);
    EXPECT_TRUE(c.at("ours").contains("clock_ghz")) << c.at("name");
    EXPECT_GT(c.at("ratio_median").get<double>(), 0.0);
  }
}

// `rcbf bench control --parts`: the budget's fields (no timing asserted: each part is >= 0, the walk is the robust
// 15 kg walk, which succeeds, and the plant's counters are Dormand-Prince's: >= 6 flow evaluations a step).
TEST(CliBenchControl, PartsHaveEveryPartOfTheStepAndTheSample) {
  const Output o = runRcbf("bench control --parts");
  ASSERT_EQ(o.code, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text.substr(o.text.find('{')));
  for (const char* kind : {"nominal", "robust"}) {
    const auto& k = j.at("control_step_parts_us").at(kind);
    for (const char* part : {"dynamics", "factorisation", "outputs", "swing_foot", "contact_rows", "barriers_and_copy"})
      EXPECT_GE(k.at("model").at(part).get<double>(), 0.0) << kind << " " << part;
    for (const char* phase : {"validate", "terms", "qp_build", "qp_solve", "finish"})
      EXPECT_GT(k.at("controller").at(phase).get<double>(), 0.0) << kind << " " << phase;
  }
  for (const char* kind : {"nominal", "robust", "clf", "robust-clf", "adaptive"})
    EXPECT_GT(j.at("control_step_walk_us").at(kind).at("samples").get<long>(), 0) << kind;
  const auto& w = j.at("walk_sample_parts");
  EXPECT_TRUE(w.at("walk").at("success").get<bool>());
  EXPECT_EQ(w.at("walk").at("steps"), 10);
  const auto& p = w.at("plant_us");
  EXPECT_GE(p.at("flow_evaluations_per_sample").get<double>(), 6.0 * p.at("integrator_steps_per_sample").get<double>());
  EXPECT_GE(p.at("integrator_steps_per_sample").get<double>(), 0.99);
}

// `rcbf bench stress`: the suite on 1 and 2 threads runs the same walks (every scenario x controller x run).
TEST(CliBenchStress, BothThreadCountsRunTheWholeSuite) {
  const Output o = runRcbf("bench stress --runs 1");
  ASSERT_EQ(o.code, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text.substr(o.text.find('{')));
  const auto& one = j.at("threads_1");
  const auto& two = j.at("threads_2");
  EXPECT_EQ(one.at("walks").get<long>(), 6 * 3);  // config/scenarios: 6 scenarios, 3 controllers, 1 run
  EXPECT_EQ(two.at("walks"), one.at("walks"));
  EXPECT_EQ(two.at("walks_per_scenario"), one.at("walks_per_scenario"));
  EXPECT_GT(one.at("walks_per_s").get<double>(), 0.0);
  EXPECT_GT(j.at("peak_rss_mb").get<double>(), 1.0);
}

TEST(CliWalk, WritesTheRunFilesAndFigures) {
  const fs::path dir = tempDir("walk");
  const Output o = runRcbf("walk --controller robust --load 15 --seed 3 --out " + dir.string());
  ASSERT_TRUE(o.code == 0 || o.code == 1) << o.text;
  for (const char* f : {"trajectory.csv", "impacts.csv", "summary.json"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["success"].get<bool>(), o.code == 0);
  EXPECT_EQ(j["controller"], "robust");
  EXPECT_EQ(j["load_kg"].get<double>(), 15.0);
  EXPECT_EQ(j["landings"].size(), j["steps"].get<std::size_t>());
  EXPECT_LE(j["max_abs_u"].get<double>(), 150.0 + 1e-9);  // torque limits are hard rows (Remark 2)
  if (j["success"].get<bool>()) {
    EXPECT_EQ(j["steps"].get<int>(), 10);
    for (const auto& l : j["landings"]) EXPECT_TRUE(l["inside"].get<bool>());
    EXPECT_GE(j["min_normal_ratio"].get<double>(), 0.1);
    EXPECT_LE(j["max_friction_ratio"].get<double>(), 0.8);
  }
  // Figures, when /usr/bin/python3 has matplotlib.
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    for (const char* f : {"fig1_stick.png", "fig2_cbf.png", "fig3_contact.png"}) EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
}

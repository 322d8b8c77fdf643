// Building gait libraries (gait_library_build.hpp): the step grid's lengths and file names, a small library build
// (two gaits, the second warm-started from the first) whose files load with the right step lengths and record how
// they were made, and the bad inputs of the grids.
#include "../../common/data_root.hpp"
#include "rcbf/core/input_error.hpp"
#include "rcbf/walking/gait/gait_library_build.hpp"
#include "rcbf/walking/robot/model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

using namespace rcbf::walking;
namespace fs = std::filesystem;

const Rabbit& rabbit() {
  static const Rabbit r = Rabbit::load(defaultModelPath());
  return r;
}

std::string provenance(const GaitFile& f, const std::string& key) {
  for (const auto& [k, v] : f.provenance)
    if (k == key) return v;
  return "";
}

TEST(StepGrid, LengthsAreFirstPlusSpacingTimesK) {
  const StepGrid g;  // the paper's library 0.30..0.60 m
  ASSERT_EQ(g.count, 7);
  const double expected[] = {0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60};
  for (int k = 0; k < g.count; ++k) EXPECT_NEAR(g.length(k), expected[k], 1e-15) << k;
  EXPECT_EQ(g.length(3), 0.30 + 0.05 * 3);  // the formula of the committed libraries, bit for bit
  EXPECT_EQ(g.closest(0.45), 3);
  EXPECT_EQ((StepGrid{0.40, 0.05, 2}).closest(0.45), 1);
  EXPECT_EQ((StepGrid{0.30, 0.05, 8}).length(7), 0.30 + 0.05 * 7);
  EXPECT_EQ(libraryFileName(0.30 + 0.05 * 3), "rabbit_0.45.yaml");
  EXPECT_EQ(libraryFileName(0.30 + 0.05 * 0), "rabbit_0.30.yaml");
}

TEST(StepGrid, BadGridsAreInputErrors) {
  EXPECT_THROW((StepGrid{0.30, 0.05, 0}).validate(), rcbf::InputError);
  EXPECT_THROW((StepGrid{0.30, 0.05, -2}).validate(), rcbf::InputError);
  EXPECT_THROW((StepGrid{0.30, 0.0, 3}).validate(), rcbf::InputError);
  EXPECT_THROW((StepGrid{-0.1, 0.05, 3}).validate(), rcbf::InputError);
  EXPECT_NO_THROW((StepGrid{0.30, 0.05, 1}).validate());
  GaitGridSpec spec;
  EXPECT_EQ(spec.masses, (std::vector<double>{0, 5, 10, 15, 20}));
  EXPECT_EQ(spec.positions, (std::vector<double>{0, 0.21, 0.42, 0.63}));
  spec.masses = {5, 5};
  GaitLibraryJob job;
  EXPECT_THROW(buildGaitGrid(defaultModelPath(), job, spec, (fs::temp_directory_path() / "rcbf_no_grid").string()),
               rcbf::InputError);
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "rcbf_no_grid"));
}

TEST(StepGrid, TooLongAStepIsAnInputError) {
  EXPECT_DOUBLE_EQ(maxStepSpan(rabbit()), kMaxStepSpanFraction * 2.0 * 0.8);  // femur + tibia = 0.8 m
  GaitOptimizerSettings s;
  s.step_length = 5.0;
  EXPECT_THROW(optimizeGait(rabbit(), s), rcbf::InputError);
}

TEST(GaitLibraryBuild, TwoGaitsFromTheMiddleOutwardsLoadWithTheirStepLengths) {
  const fs::path dir = fs::temp_directory_path() / "rcbf_test_gait_library_build";
  fs::remove_all(dir);
  GaitLibraryJob job;
  job.design.max_seconds = 4.0;  // a short budget: the test checks the build, not the optimum
  job.design.clearance_floor = 0.06;
  job.design.descent_rate = 0.1;
  job.model_file = "models/rabbit.yaml";
  job.command = "test build";
  std::vector<BuiltGait> reported;
  int lines = 0;
  GaitBuildProgress progress{[&](const std::string& l) { lines += l.rfind("gait optimize:", 0) == 0; },
                             [&](const BuiltGait& b) { reported.push_back(b); }};
  const std::vector<BuiltGait> built = buildGaitLibrary(rabbit(), job, StepGrid{0.40, 0.05, 2}, dir.string(), progress);
  ASSERT_EQ(built.size(), 2u);
  ASSERT_EQ(reported.size(), 2u);
  EXPECT_GT(lines, 0);
  // 0.45 m (closest to 0.45) first from the built-in guess, then 0.40 m from it.
  EXPECT_EQ(built[0].path, (dir / "rabbit_0.45.yaml").string());
  EXPECT_EQ(built[0].started_from, "");
  EXPECT_EQ(built[1].path, (dir / "rabbit_0.40.yaml").string());
  EXPECT_EQ(built[1].started_from, "rabbit_0.45.yaml");
  for (const BuiltGait& b : built) {
    const GaitFile f = loadGait(b.path);
    EXPECT_NEAR(f.properties.step_length, b.step_length, 1e-9);
    EXPECT_EQ(f.properties.step_length, b.properties.step_length);
    EXPECT_EQ(f.model_file, "models/rabbit.yaml");
    EXPECT_EQ(provenance(f, "feasible"), b.feasible ? "true" : "false");
    EXPECT_EQ(f.gait.degree(), 5);
  }
  EXPECT_NEAR(built[0].step_length, 0.45, 1e-15);
  EXPECT_NEAR(built[1].step_length, 0.40, 1e-15);
  EXPECT_EQ(provenance(loadGait(built[1].path), "command"),
            "test build (step 0.4 m, degree 5, started from rabbit_0.45.yaml)");
  EXPECT_EQ(provenance(loadGait(built[0].path), "command"), "test build (step 0.45 m, degree 5, built-in initial guess)");
  fs::remove_all(dir);
}

}  // namespace

namespace {

// The step-height grid: one library per load in DIR/m<load>, the middle load first, every other one with its
// neighbour towards the middle as its fallback folder; each gait's model carries its load.
TEST(GaitLibraryBuild, StepHeightGridBuildsEachLoadFromTheMiddleOutwards) {
  const fs::path dir = fs::temp_directory_path() / "rcbf_test_step_height_grid";
  fs::remove_all(dir);
  GaitLibraryJob job;
  job.design.max_seconds = 4.0;
  job.design.clearance_floor = 0.06;
  job.design.descent_rate = 0.1;
  job.model_file = "models/rabbit.yaml";
  job.command = "test grid";
  std::vector<std::string> lines;
  GaitBuildProgress progress{[&](const std::string& l) {
                               if (l.rfind("step-height grid:", 0) == 0) lines.push_back(l);
                             },
                             {}};
  const std::vector<BuiltGait> built =
      buildStepHeightGrid(defaultModelPath(), job, StepGrid{0.45, 0.05, 1}, HeightGrid{0.0, 0.05, 2},
                          {0.0, 5.0, 10.0}, std::nullopt, dir.string(), progress);
  ASSERT_EQ(built.size(), 6u);  // 3 loads x (flat + 0.05 m)
  EXPECT_EQ(lines, (std::vector<std::string>{"step-height grid: load 5 kg", "step-height grid: load 0 kg",
                                             "step-height grid: load 10 kg"}));
  for (const char* cell : {"m0", "m5", "m10"}) {
    EXPECT_TRUE(fs::exists(dir / cell / "rabbit_0.45.yaml") || fs::exists(dir / cell / "infeasible")) << cell;
  }
  const GaitFile g10 = loadGait((dir / "m10" / "rabbit_0.45.yaml").string());
  EXPECT_EQ(g10.load_mass, 10.0);
  EXPECT_EQ(provenance(g10, "command").rfind("test grid (load 10 kg)", 0), 0u);
  EXPECT_EQ(loadGait((dir / "m5" / "rabbit_0.45.yaml").string()).load_mass, 5.0);
  EXPECT_THROW(buildStepHeightGrid(defaultModelPath(), job, StepGrid{0.45, 0.05, 1}, HeightGrid{0.0, 0.05, 2},
                                   {5.0, 0.0}, std::nullopt, dir.string()),
               rcbf::InputError);
  fs::remove_all(dir);
}

}  // namespace

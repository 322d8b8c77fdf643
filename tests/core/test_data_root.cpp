// The data folder resolver: set / environment / nothing, the search above a program's folder, and the resolution
// of relative data paths (current folder first, then the data folder, else one error naming the path).
#include "rcbf/core/data_root.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// A fake checkout: ROOT/models/rabbit.yaml, ROOT/config/experiment.yaml, ROOT/gaits/g.yaml, ROOT/build/python.
struct FakeCheckout {
  fs::path root;
  FakeCheckout() {
    root = fs::temp_directory_path() / ("rcbf_data_root_" + std::to_string(::getpid()));
    fs::remove_all(root);
    for (const char* d : {"models", "config", "gaits", "build/python"}) fs::create_directories(root / d);
    for (const char* f : {"models/rabbit.yaml", "config/experiment.yaml", "gaits/g.yaml"}) std::ofstream(root / f) << "x";
  }
  ~FakeCheckout() { fs::remove_all(root); }
};

std::string errorOf(const std::string& path) {
  try {
    rcbf::resolveDataPath(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DataRoot, FoundAboveTheProgramsFolderAndNowhereElse) {
  const FakeCheckout c;
  EXPECT_EQ(rcbf::findDataRoot(c.root / "build" / "python"), fs::weakly_canonical(c.root));
  EXPECT_EQ(rcbf::findDataRoot(c.root), fs::weakly_canonical(c.root));
  fs::remove(c.root / "config" / "experiment.yaml");  // models/ alone is not a checkout
  EXPECT_FALSE(rcbf::findDataRoot(c.root / "build" / "python").has_value());
}

TEST(DataRoot, RelativePathsResolveAgainstTheCurrentFolderFirstThenTheDataFolder) {
  const FakeCheckout c;
  rcbf::setDataRoot(c.root);
  EXPECT_EQ(rcbf::dataRoot(), c.root);
  EXPECT_EQ(rcbf::dataPath("models/rabbit.yaml"), (c.root / "models/rabbit.yaml").string());
  EXPECT_EQ(rcbf::resolveDataPath("gaits/g.yaml"), (c.root / "gaits/g.yaml").string());
  const fs::path cwd = fs::current_path();
  fs::current_path(c.root / "build");
  std::ofstream("local.yaml") << "x";
  EXPECT_EQ(rcbf::resolveDataPath("local.yaml"), "local.yaml");
  fs::current_path(cwd);
  // absolute paths are returned as given, present or not (the reader reports a missing one)
  EXPECT_EQ(rcbf::resolveDataPath("/nonexistent/x.yaml"), "/nonexistent/x.yaml");
}

TEST(DataRoot, AMissingFileIsOneLineNamingThePathAndBothFolders) {
  const FakeCheckout c;
  rcbf::setDataRoot(c.root);
  const std::string e = errorOf("gaits/missing.yaml");
  EXPECT_EQ(e.rfind("gaits/missing.yaml: no such file", 0), 0u) << e;
  EXPECT_NE(e.find(c.root.string()), std::string::npos) << e;
  EXPECT_NE(e.find(fs::current_path().string()), std::string::npos) << e;
  EXPECT_NE(e.find("RCBF_DATA_DIR"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(DataRoot, SettingAFolderThatDoesNotExistIsRejected) {
  EXPECT_THROW(rcbf::setDataRoot("/nonexistent/rcbf_data"), std::invalid_argument);
}

}  // namespace

TEST(DataRoot, ASettingSetsAnExistingFolderAndDefersTheErrorOfAnyOther) {
  const FakeCheckout c;
  EXPECT_FALSE(rcbf::setDataRootFromSetting("", "RCBF_DATA_DIR"));  // no value: nothing changes
  EXPECT_TRUE(rcbf::setDataRootFromSetting(c.root.string(), "RCBF_DATA_DIR"));
  EXPECT_EQ(rcbf::dataRoot(), c.root);
  EXPECT_TRUE(rcbf::setDataRootFromSetting("/nonexistent/rcbf_data", "RCBF_DATA_DIR"));
  rcbf::setDataRoot(c.root);  // the deferred message applies only while no folder is set
  EXPECT_EQ(rcbf::dataRoot(), c.root);
}

// The CLI's QP kernel: RCBF_QP_KERNEL (read by the CLI, not the library) sets the process-wide default
// (qp::setDefaultKernel) that result files record; a bad value is one line, exit 2.
#include "../common/command.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

namespace {

using Output = rcbf::testing::CommandOutput;

Output run(const std::string& env, const std::string& args) {
  return rcbf::testing::runCommand(env + " '" + std::string(RCBF_BINARY_DIR) + "/rcbf' " + args);
}

const std::string kSmallBench = "bench qp --problems 5 --alglib-problems 1 --passes 1 --walking-problems 0";

}  // namespace

TEST(CliQpKernel, TheEnvironmentSetsTheDefaultKernelThatIsRecorded) {
  const Output o = run("RCBF_QP_KERNEL=generic", kSmallBench);
  ASSERT_EQ(o.code, 0) << o.text;
  const auto j = nlohmann::json::parse(o.text.substr(o.text.find('{')));
  EXPECT_EQ(j.at("kernel"), "generic");
  for (const auto& c : j.at("classes")) EXPECT_EQ(c.at("ours").at("kernel"), "generic") << c.at("name");
}

TEST(CliQpKernel, ABadValueIsOneLineExitTwo) {
  const Output o = run("RCBF_QP_KERNEL=sse4", "version");
  EXPECT_EQ(o.code, 2) << o.text;
  EXPECT_EQ(o.text, "rcbf: RCBF_QP_KERNEL: expected auto, generic or avx2-fma, got 'sse4'\n");
}

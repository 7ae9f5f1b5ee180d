// runProcess: an argument vector reaches the program unchanged, without a shell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tamp/common/process.h"

namespace tamp::common {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Process, PassesEachArgumentAsIsAndReturnsTheExitCode) {
  const std::string out = ::testing::TempDir() + "/process_out.txt";
  const std::string tricky = "it's; touch PWNED_BY_PROCESS_TEST $(id) `id` \"q\"";
  const ProcessResult r = runProcess({"printf", "%s|%s", tricky, "second"}, out);
  ASSERT_TRUE(r.started);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(slurp(out), tricky + "|second");
  EXPECT_FALSE(std::filesystem::exists("PWNED_BY_PROCESS_TEST"));
  EXPECT_EQ(runProcess({"false"}).exit_code, 1);
}

TEST(Process, AProgramNotOnThePathDoesNotStart) {
  EXPECT_FALSE(runProcess({"tamp-no-such-program-anywhere"}).started);
  EXPECT_FALSE(runProcess({}).started);
}

}  // namespace
}  // namespace tamp::common

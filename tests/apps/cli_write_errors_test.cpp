// A write that fails (a full disk: /dev/full) is an error of the command, never a silent exit 0
// with a short file: every command that writes a file or stdout.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "cli_runner.h"
#include "tamp/common/process.h"

namespace {

using tamp::test::runTamp;

const std::string kHanoiSpec = TAMP_DOMAINS_DIR "/hanoi/hanoi.graph.yaml";

TEST(CliWriteErrors, AFullDiskAsOutputFileExitsThree) {
  for (const std::string& args :
       {"graph dot " + kHanoiSpec + " -o /dev/full", std::string("demo --no-svg --out /dev/full"),
        std::string("run --world symbolic --objects 4 --out /dev/full"),
        std::string("compare --world symbolic --objects 4 --seeds 1 "
                    "--planners idan --out /dev/full"),
        std::string("pddl-write hanoi -o /dev/full")}) {
    const auto r = runTamp(args);
    EXPECT_EQ(r.exit_code, 3) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << args << "\n" << r.err;
  }
}

TEST(CliWriteErrors, AFullDiskAsStdoutExitsThree) {
  if (access("/dev/full", W_OK) != 0) GTEST_SKIP() << "no /dev/full";
  const std::string hanoi = TAMP_DOMAINS_DIR "/hanoi/pddl/hanoi-classic.pddl";
  const std::vector<std::vector<std::string>> commands = {
      {"graph", "dot", kHanoiSpec},
      {"graph", "check", kHanoiSpec},
      {"run", "--world", "symbolic", "--objects", "4"},
      {"compare", "--world", "symbolic", "--objects", "4", "--seeds", "1", "--planners", "idan"},
      {"demo", "--no-svg", "--out", ::testing::TempDir() + "/full_demo.dot"},
  };
  for (std::vector<std::string> argv : commands) {
    argv.insert(argv.begin(), TAMP_BINARY);
    const std::string err = ::testing::TempDir() + "/full_stdout.err";
    const auto r = tamp::common::runProcess(argv, "/dev/full", err);
    ASSERT_TRUE(r.started);
    EXPECT_EQ(r.exit_code, 3) << argv[1] << " " << argv[2] << "\n" << tamp::test::slurp(err);
    EXPECT_NE(tamp::test::slurp(err).find("stdout: cannot write"), std::string::npos)
        << tamp::test::slurp(err);
  }
}

}  // namespace

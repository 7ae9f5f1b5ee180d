#pragma once
// Runs the `tamp` binary (TAMP_BINARY) in a shell for end-to-end CLI tests: exit code, stdout
// and stderr. Output files are per test, since ctest runs tests in parallel.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace tamp::test {

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline CliRun runTamp(const std::string& args) {
  const std::string dir = ::testing::TempDir();
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out = dir + "/tamp_cli_" + name + ".out",
                    err = dir + "/tamp_cli_" + name + ".err";
  const int status =
      std::system((std::string(TAMP_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

}  // namespace tamp::test

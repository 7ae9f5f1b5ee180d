#pragma once
// Runs the `tamp` binary (TAMP_BINARY) for end-to-end CLI tests: exit code, stdout and stderr.
// The binary is spawned from an argument vector, no shell in between. Output files are per test
// and process, since ctest runs tests in parallel.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tamp/common/process.h"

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

/// Runs `tamp` with exactly these arguments.
inline CliRun runTamp(const std::vector<std::string>& args) {
  const std::string dir = ::testing::TempDir();
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  // The process id too: two builds' suites may run the same test at once on one machine.
  const std::string stem = dir + "/tamp_cli_" + name + "_" + std::to_string(getpid());
  const std::string out = stem + ".out", err = stem + ".err";
  std::vector<std::string> argv{TAMP_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const common::ProcessResult r = common::runProcess(argv, out, err);
  return {r.started ? r.exit_code : -1, slurp(out), slurp(err)};
}

/// Runs `tamp` with `args` split into words at spaces; '...' and "..." quote a word as a shell
/// would, but nothing else is interpreted.
inline CliRun runTamp(const std::string& args) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (char c : args) {
    if (quote) {
      if (c == quote)
        quote = 0;
      else
        word.push_back(c);
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word.push_back(c);
      in_word = true;
    }
  }
  if (in_word) words.push_back(word);
  return runTamp(words);
}

}  // namespace tamp::test

// `tamp run --trace` and `tamp render` end to end on a symbolic run: the files they write, and the
// exit codes and one-line errors of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using tamp::test::runTamp;

fs::path workDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tamp_render_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(RenderCli, TraceThenPictures) {
  const fs::path dir = workDir("pictures");
  const std::string trace = (dir / "t.json").string();
  const auto run = runTamp({"run", "--world", "symbolic", "--objects", "12", "--seed", "3", "--out",
                            (dir / "r.jsonl").string(), "--trace", trace});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_TRUE(fs::exists(trace));
  const auto render = runTamp({"render", trace, "--out", (dir / "pics").string()});
  ASSERT_EQ(render.exit_code, 0) << render.err;
  for (const char* name : {"start.svg", "end.svg", "network.dot"})
    EXPECT_TRUE(fs::exists(dir / "pics" / name)) << name;
  EXPECT_NE(render.out.find("end.svg"), std::string::npos);
}

TEST(RenderCli, BadTraceIsExitThreeNamingTheFile) {
  const fs::path dir = workDir("bad");
  const std::string bad = (dir / "bad.json").string();
  std::ofstream(bad) << "{\"trace_version\": 1, \"domain\": \"clutter\"}";
  const auto r = runTamp({"render", bad, "--out", (dir / "pics").string()});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto missing = runTamp({"render", (dir / "none.json").string(), "--out", dir.string()});
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
}

TEST(RenderCli, UsageErrorsAreExitTwo) {
  EXPECT_EQ(runTamp(std::vector<std::string>{"render", "--out", "x"}).exit_code, 2);
  EXPECT_EQ(runTamp(std::vector<std::string>{"render", "t.json"}).exit_code, 2);
  EXPECT_EQ(runTamp({"render", "t.json", "--scene", "s.json", "--out", "x"}).exit_code, 2);
}

}  // namespace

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

TEST(RenderCli, HanoiAndMultiClutterTracesThenPictures) {
  const fs::path dir = workDir("domains");
  const std::vector<std::pair<std::vector<std::string>, std::vector<const char*>>> runs = {
      {{"--domain", "hanoi", "--objects", "3"}, {"start.svg", "end.svg", "network.dot"}},
      {{"--domain", "hanoi", "--objects", "3", "--planner", "lama"}, {"start.svg", "end.svg"}},
      {{"--domain", "multi_clutter", "--objects", "12", "--targets", "2"},
       {"start.svg", "end.svg", "network_1.dot", "network_2.dot"}}};
  int n = 0;
  for (const auto& [options, pictures] : runs) {
    const fs::path out = dir / std::to_string(++n);
    const std::string trace = (out / "t.json").string();
    fs::create_directories(out);
    std::vector<std::string> args = {
        "run", "--world", "symbolic", "--out", (out / "r.jsonl").string(), "--trace", trace};
    args.insert(args.end(), options.begin(), options.end());
    const auto run = runTamp(args);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto render = runTamp({"render", trace, "--out", (out / "pics").string()});
    ASSERT_EQ(render.exit_code, 0) << render.err;
    for (const char* name : pictures) EXPECT_TRUE(fs::exists(out / "pics" / name)) << name;
    EXPECT_FALSE(fs::exists(out / "pics" / "network_3.dot"));
  }
}

TEST(RenderCli, SceneFileAlone) {
  const fs::path dir = workDir("scene");
  const std::string scene = (dir / "scene.json").string();
  std::ofstream(scene)
      << R"({"fixed": [{"name": "table", "shape": {"type": "box", "size": [0.8, 1.2, 0.05]},
      "pose": {"xyz": [0.7, 0, -0.2]}}],
    "movable": [{"name": "can", "shape": {"type": "cylinder", "radius": 0.03, "length": 0.12},
      "pose": {"xyz": [0.6, 0.1, -0.11]}, "target": true},
      {"name": "box", "shape": {"type": "box", "size": [0.05, 0.05, 0.1]},
      "pose": {"xyz": [0.5, 0.0, -0.12], "rpy": [0, 0, 0.5]}}],
    "regions": [{"name": "storage", "pose": {"xyz": [0.5, -0.5, -0.175]}, "size": [0.2, 0.2]}]})";
  const auto r = runTamp({"render", "--scene", scene, "--out", (dir / "pics").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = tamp::test::slurp((dir / "pics" / "scene.svg").string());
  EXPECT_NE(svg.find("<circle"), std::string::npos) << "the can";
  EXPECT_NE(svg.find("#d62728"), std::string::npos) << "the target's colour";
  EXPECT_NE(svg.find(">storage</text>"), std::string::npos);
  std::ofstream(dir / "bad.json") << R"({"fixed": 3})";
  const auto bad =
      runTamp({"render", "--scene", (dir / "bad.json").string(), "--out", dir.string()});
  EXPECT_EQ(bad.exit_code, 3);
  EXPECT_NE(bad.err.find("bad.json: fixed"), std::string::npos) << bad.err;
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

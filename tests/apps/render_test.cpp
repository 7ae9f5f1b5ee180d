// Pictures and the replay page of a symbolic run's trace (apps/render): frames, the top-down
// SVGs and the page's assembly. The page in a browser: test_replay_page_browser.py.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "render/replay_frames.h"
#include "render/replay_page.h"
#include "render/top_down_svg.h"
#include "tamp/common/data_dir.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/hanoi/hanoi_trace.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/run_trace_recorder.h"

namespace tamp::apps::render {
namespace {

using namespace tamp::domains;

RunTrace symbolicTrace(std::size_t objects, std::uint64_t seed) {
  clutter::ClutterRunConfig config;
  config.instance.objects = objects;
  config.instance.seed = seed;
  config.failures = true;
  const clutter::ClutterProblem problem =
      clutter::makeClutterProblem(WorldKind::kSymbolic, config.instance);
  domains::RunTraceRecorder recorder(clutter::traceSceneOf(problem));
  config.observer = &recorder;
  return recorder.finish(clutter::runClutterIdan(problem, config));
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Render, FramesOneAStepWithoutPathsAndTheStart) {
  const RunTrace trace = symbolicTrace(16, 1);
  const ReplayFrames frames = replayFrames(trace, "");
  ASSERT_EQ(frames.frames.size(), trace.steps.size() + 1);
  EXPECT_EQ(frames.after.size(), trace.steps.size());
  EXPECT_TRUE(frames.links.empty());
  for (std::size_t s = 0; s < trace.steps.size(); ++s) {
    EXPECT_EQ(frames.frames[s + 1].step, static_cast<int>(s));
    EXPECT_TRUE(frames.frames[s + 1].end);
  }
  // Objects are where the trace says; those off the table are drawn off it (beside it, or
  // above an arm's base when held).
  const auto& last = trace.steps.back().after;
  const double half_width = trace.scene.fixed.front().shape.size[0] / 2;
  for (std::size_t o = 0; o < last.size(); ++o) {
    const Pose7& p = frames.after.back()[o];
    EXPECT_EQ(p[0], last[o].pose.xyz[0]);
    if (last[o].location != "table") {
      EXPECT_TRUE(std::abs(p[0]) > half_width || p[2] > 0.2)
          << last[o].name << " " << last[o].location;
    }
  }
}

TEST(Render, StartPictureColoursEveryObjectByRole) {
  const RunTrace trace = symbolicTrace(24, 2);
  const std::string svg = topDownSvg(trace, replayFrames(trace, ""), SceneMoment::kStart);
  std::size_t drawn = 0;
  for (const char* role : {"target", "blocking", "large", "other"}) {
    const std::size_t expected = static_cast<std::size_t>(
        std::count_if(trace.scene.objects.begin(), trace.scene.objects.end(),
                      [&](const TraceBody& b) { return b.role == role; }));
    // Each object once, plus the legend's swatch.
    EXPECT_EQ(occurrences(svg, std::string("fill=\"") + roleColour(role) + "\""), expected + 1)
        << role;
    drawn += expected;
  }
  EXPECT_EQ(drawn, trace.scene.objects.size());
  EXPECT_EQ(occurrences(svg, "<svg "), 1u);
  EXPECT_EQ(occurrences(svg, "</svg>"), 1u);
}

TEST(Render, EndPictureNumbersEveryReArrangedObject) {
  const RunTrace trace = symbolicTrace(24, 2);
  const std::string svg = topDownSvg(trace, replayFrames(trace, ""), SceneMoment::kEnd);
  std::size_t moved = 0;
  for (std::size_t o = 0; o < trace.scene.objects.size(); ++o)
    if (trace.steps.back().after[o].location != "table") ++moved;
  ASSERT_GT(moved, 0u);
  EXPECT_EQ(occurrences(svg, "<polyline"), moved);
  for (std::size_t n = 1; n <= moved; ++n)
    EXPECT_NE(svg.find(">" + std::to_string(n) + "</text>"), std::string::npos) << n;
  EXPECT_EQ(svg.find(">" + std::to_string(moved + 1) + "</text>"), std::string::npos);
}

TEST(Render, PageEmbedsTheDataAndThreeJs) {
  const RunTrace trace = symbolicTrace(8, 1);
  const ReplayFrames frames = replayFrames(trace, "");
  const auto dir = std::filesystem::temp_directory_path() / "tamp_render_test_three";
  std::filesystem::create_directories(dir / "examples/js/controls");
  std::ofstream(dir / "three.min.js") << "/* three stand-in */ var THREE = {};";
  std::ofstream(dir / "examples/js/controls/OrbitControls.js") << "/* controls stand-in */";
  const std::string page = replayPage(trace, frames, dir.string());
  EXPECT_NE(page.find("/* three stand-in */"), std::string::npos);
  EXPECT_NE(page.find("/* controls stand-in */"), std::string::npos);
  EXPECT_NE(page.find(replayData(trace, frames)), std::string::npos);
  EXPECT_EQ(page.find("@TRACE_DATA@"), std::string::npos);
  EXPECT_EQ(page.find("@THREE_JS@"), std::string::npos);
  EXPECT_EQ(replayData(trace, frames).find("</"), std::string::npos);
  EXPECT_THROW(replayPage(trace, frames, (dir / "missing").string()), ThreeJsMissing);
  std::filesystem::remove_all(dir);
}

RunTrace hanoiTrace(int disks) {
  hanoi::HanoiRunConfig config;
  config.disks = disks;
  config.depth_limit = 200;
  domains::RunTraceRecorder recorder(hanoi::traceSceneOf(config));
  config.observer = &recorder;
  return recorder.finish(hanoi::runHanoiIdan(config));
}

RunTrace multiClutterTrace() {
  multi_clutter::MultiClutterRunConfig config;
  config.scene.objects = 16;
  config.scene.targets = 2;
  config.scene.seed = 3;
  const multi_clutter::MultiClutterInstance instance =
      multi_clutter::makeMultiClutterInstance(config);
  domains::RunTraceRecorder recorder(multi_clutter::traceSceneOf(instance));
  config.observer = &recorder;
  return recorder.finish(multi_clutter::runMultiClutterIdan(instance, config).record);
}

// How many objects left their place in the start picture by the end.
std::size_t movedObjects(const RunTrace& trace) {
  std::size_t n = 0;
  for (std::size_t o = 0; o < trace.scene.objects.size(); ++o) {
    const auto& a = trace.scene.objects[o].pose.xyz;
    const auto& b = trace.steps.back().after[o].pose.xyz;
    if (std::hypot(a[0] - b[0], a[1] - b[1]) > 0.01) ++n;
  }
  return n;
}

TEST(Render, APushedObjectMovesWithThePushFrameByFrame) {
  // A push in a geometric trace without a robot model: the object's poses at the path's states
  // are the frames'; the last frame shows its pose after the push, one state on, not a jump.
  RunTrace trace;
  trace.scene.world = "geometric";
  const auto at = [](double x) { return TracePose{{x, 0.0, 0.05}, {1.0, 0.0, 0.0, 0.0}}; };
  TraceBody box;
  box.name = "box";
  box.pose = at(0.5);
  trace.scene.objects.push_back(box);
  TraceStep push{"push", "left_arm", "box", true, 1, {}, {{"box", "table", at(0.6)}}};
  for (int i = 1; i <= 10; ++i) push.path.push_back({{}, {}, {{"box", at(0.5 + 0.01 * i)}}});
  trace.steps.push_back(push);
  const ReplayFrames frames = replayFrames(trace, "");
  ASSERT_EQ(frames.frames.size(), 11u);
  double x = frames.initial[0][0];
  for (std::size_t f = 1; f < frames.frames.size(); ++f) {
    const ReplayFrame& frame = frames.frames[f];
    const double now = frame.end ? frames.after[0][0][0] : frame.moving.at(0).second[0];
    EXPECT_LE(std::abs(now - x), 0.0101) << "frame " << f;
    x = now;
  }
  EXPECT_DOUBLE_EQ(x, 0.6);
}

TEST(Render, HanoiPicturesDrawTheRobotRodsAndEveryDiskMoved) {
  const RunTrace trace = hanoiTrace(3);
  ASSERT_EQ(trace.status, "solved");
  const ReplayFrames frames = replayFrames(trace, common::domainsDir() + "/robots");
  EXPECT_FALSE(frames.links.empty()) << "the PR2's links";
  EXPECT_EQ(frames.frames.size(), trace.steps.size() + 1) << "one frame a symbolic step";
  const std::string start = topDownSvg(trace, frames, SceneMoment::kStart);
  // Three disks in the role colour "other" and the legend's swatch; the three rods and pedestals
  // are circles too.
  EXPECT_EQ(occurrences(start, std::string("fill=\"") + roleColour("other") + "\""), 4u);
  EXPECT_GE(occurrences(start, "<circle"), 9u);
  // Every disk went from rod 1 to rod 3: each has its path and its number at the end.
  const std::string end = topDownSvg(trace, frames, SceneMoment::kEnd);
  EXPECT_EQ(movedObjects(trace), 3u);
  EXPECT_EQ(occurrences(end, "<polyline"), 3u);
  for (int n = 1; n <= 3; ++n)
    EXPECT_NE(end.find(">" + std::to_string(n) + "</text>"), std::string::npos) << n;
}

TEST(Render, MultiClutterPicturesNumberEveryObjectOffTheTable) {
  const RunTrace trace = multiClutterTrace();
  ASSERT_EQ(trace.status, "solved");
  ASSERT_GE(trace.networks.size(), 2u);
  const ReplayFrames frames = replayFrames(trace, "");
  const std::string end = topDownSvg(trace, frames, SceneMoment::kEnd);
  std::size_t off = 0;
  for (const TraceObjectState& s : trace.steps.back().after) off += s.location != "table" ? 1 : 0;
  ASSERT_GT(off, 2u);
  EXPECT_EQ(movedObjects(trace), off);
  EXPECT_EQ(occurrences(end, "<polyline"), off);
  EXPECT_NE(end.find(">robot2</text>"), std::string::npos);
}

}  // namespace
}  // namespace tamp::apps::render

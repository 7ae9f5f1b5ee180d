// Rendering a run trace: frames (forward kinematics of every recorded state), the two top-down
// SVGs and the replay page, on a 64-object symbolic run and on a geometric run with its robot.
// External converters (dot, rsvg-convert) are not included: they are separate programs.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "render/replay_frames.h"
#include "render/replay_page.h"
#include "render/top_down_svg.h"
#include "tamp/common/data_dir.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/run_trace_recorder.h"

namespace {

using namespace tamp;
using namespace tamp::apps::render;

domains::RunTrace traceOf(domains::WorldKind world, std::size_t objects) {
  domains::clutter::ClutterRunConfig config;
  config.instance.objects = objects;
  config.instance.seed = 1;
  const auto problem = domains::clutter::makeClutterProblem(world, config.instance);
  domains::RunTraceRecorder recorder(domains::clutter::traceSceneOf(problem));
  config.observer = &recorder;
  return recorder.finish(domains::clutter::runClutterIdan(problem, config));
}

void renderAll(benchmark::State& state, const domains::RunTrace& trace) {
  const std::string robots = common::domainsDir() + "/robots";
  const bool three = std::filesystem::exists(defaultThreeDir() + "/three.min.js");
  std::size_t bytes = 0, frames_count = 0;
  for (auto _ : state) {
    const ReplayFrames frames = replayFrames(trace, robots);
    std::string start = topDownSvg(trace, frames, SceneMoment::kStart);
    std::string end = topDownSvg(trace, frames, SceneMoment::kEnd);
    std::string page =
        three ? replayPage(trace, frames, defaultThreeDir()) : replayData(trace, frames);
    bytes = start.size() + end.size() + page.size();
    frames_count = frames.frames.size();
    benchmark::DoNotOptimize(page.data());
  }
  state.counters["objects"] = static_cast<double>(trace.scene.objects.size());
  state.counters["steps"] = static_cast<double>(trace.steps.size());
  state.counters["frames"] = static_cast<double>(frames_count);
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["page_with_three_js"] = three ? 1 : 0;
}

void BM_RenderSymbolic64(benchmark::State& state) {
  static const domains::RunTrace trace = traceOf(domains::WorldKind::kSymbolic, 64);
  renderAll(state, trace);
}
BENCHMARK(BM_RenderSymbolic64)->Unit(benchmark::kMillisecond);

// A geometric trace of 64 objects takes many minutes of motion planning to make; 8 objects give
// the robot's frames at a size a benchmark can set up (the cost per object is the symbolic one's).
void BM_RenderGeometric8(benchmark::State& state) {
  static const domains::RunTrace trace = traceOf(domains::WorldKind::kGeometric, 8);
  renderAll(state, trace);
}
BENCHMARK(BM_RenderGeometric8)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// Run traces of symbolic clutter runs: what the recorder writes agrees with the run's record and
// its final state, and the JSON form reads back as written.
#include <gtest/gtest.h>

#include <algorithm>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_trace_recorder.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains::clutter {
namespace {

struct TracedRun {
  RunRecord record;
  std::vector<Location> final_locations;
  RunTrace trace;
};

TracedRun traced(const ClutterProblem& problem, ClutterRunConfig config,
                 const std::string& planner) {
  ClutterTraceRecorder recorder(problem);
  config.observer = &recorder;
  TracedRun run;
  if (planner == "idan") {
    run.record = runClutterIdan(problem, config, &run.final_locations);
  } else {
    PddlPlannerConfig pddl = *parsePddlPlannerName(planner);
    pddl.time_limit_s = 30;
    run.record = runClutterPddl(problem, config, pddl, &run.final_locations);
  }
  run.trace = recorder.finish(run.record);
  return run;
}

std::size_t count(const RunTrace& t, const std::string& type) {
  return static_cast<std::size_t>(std::count_if(
      t.events.begin(), t.events.end(), [&](const TraceEvent& e) { return e.type == type; }));
}

void expectStepsMatchRecord(const TracedRun& run, const ClutterInstance& instance) {
  ASSERT_EQ(run.trace.steps.size(), run.record.executions);
  std::size_t failed = 0;
  for (const TraceStep& s : run.trace.steps) {
    failed += s.succeeded ? 0 : 1;
    ASSERT_EQ(s.after.size(), instance.objects.size());
    EXPECT_TRUE(s.path.empty()) << "the symbolic world commands no paths";
  }
  EXPECT_EQ(failed, run.record.execution_failures);
  ASSERT_FALSE(run.trace.steps.empty());
  const auto& last = run.trace.steps.back().after;
  for (ObjectId o = 0; o < instance.objects.size(); ++o) {
    EXPECT_EQ(last[o].name, instance.objects[o].name);
    EXPECT_EQ(last[o].location, toString(run.final_locations[o])) << last[o].name;
  }
}

TEST(RunTrace, IdanTraceAgreesWithTheRecordWithFailures) {
  const ClutterRunConfig config = testConfig(24, 3, true);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, config.instance);
  const TracedRun run = traced(problem, config, "idan");
  ASSERT_EQ(run.record.status, RunStatus::kSolved);
  expectStepsMatchRecord(run, problem.instance);
  EXPECT_GT(run.record.execution_failures, 0u) << "pick a seed whose run meets failures";
  EXPECT_EQ(count(run.trace, "graph_created"), run.record.depth);
  // A solved network has finished every graph, the last one solved.
  EXPECT_EQ(count(run.trace, "graph_finished"), run.record.depth);
  const auto last_finished =
      std::find_if(run.trace.events.rbegin(), run.trace.events.rend(),
                   [](const TraceEvent& e) { return e.type == "graph_finished"; });
  ASSERT_NE(last_finished, run.trace.events.rend());
  EXPECT_EQ(last_finished->result, "solved");
  EXPECT_EQ(last_finished->graph, run.record.depth);
  EXPECT_EQ(count(run.trace, "transition"), run.record.hyperarcs_evaluated);
  EXPECT_EQ(count(run.trace, "plan"), 0u);
  // Steps carry the graph they ran in, never decreasing, ending in the last one.
  for (std::size_t i = 1; i < run.trace.steps.size(); ++i)
    EXPECT_LE(run.trace.steps[i - 1].depth, run.trace.steps[i].depth);
  EXPECT_EQ(run.trace.steps.back().depth, run.record.depth);
  EXPECT_NE(run.trace.network_dot.find("digraph network"), std::string::npos);
  // Events come in time order.
  for (std::size_t i = 1; i < run.trace.events.size(); ++i)
    EXPECT_LE(run.trace.events[i - 1].before_step, run.trace.events[i].before_step);
}

TEST(RunTrace, PddlTraceHasEveryPlan) {
  const ClutterRunConfig config = testConfig(12, 2, true);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, config.instance);
  const TracedRun run = traced(problem, config, "lama");
  ASSERT_EQ(run.record.status, RunStatus::kSolved);
  expectStepsMatchRecord(run, problem.instance);
  EXPECT_EQ(count(run.trace, "plan"), run.record.plans);
  EXPECT_EQ(count(run.trace, "transition"), 0u);
  EXPECT_TRUE(run.trace.network_dot.empty());
  for (const TraceEvent& e : run.trace.events) EXPECT_FALSE(e.actions.empty());
}

TEST(RunTrace, SceneHasRolesOfTheInstance) {
  const ClutterRunConfig config = testConfig(32, 5, false);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, config.instance);
  const TraceScene scene = traceSceneOf(problem);
  ASSERT_EQ(scene.objects.size(), 32u);
  const auto blocking = blockingSet(problem.instance, problem.instance.target);
  EXPECT_EQ(scene.objects[problem.instance.target].role, "target");
  for (ObjectId o : blocking) EXPECT_EQ(scene.objects[o].role, "blocking");
  const auto blockers = std::count_if(scene.objects.begin(), scene.objects.end(),
                                      [](const TraceBody& b) { return b.role == "blocking"; });
  EXPECT_EQ(static_cast<std::size_t>(blockers), blocking.size());
  EXPECT_TRUE(scene.robots.empty());
  EXPECT_EQ(scene.arm_bases.size(), 2u);
}

TEST(RunTrace, JsonRoundTrip) {
  const ClutterRunConfig config = testConfig(10, 1, true);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kSymbolic, config.instance);
  const TracedRun run = traced(problem, config, "idan");
  const std::string text = runTraceToJson(run.trace);
  const RunTrace back = runTraceFromJson(text, "t.json");
  EXPECT_EQ(runTraceToJson(back), text);
  EXPECT_EQ(back.steps.size(), run.trace.steps.size());
  EXPECT_EQ(back.status, "solved");
}

TEST(RunTrace, BadFilesNameTheFileAndTheProblem) {
  const auto error = [](const std::string& text) {
    try {
      runTraceFromJson(text, "bad.json");
    } catch (const TraceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{").find("bad.json"), std::string::npos);
  EXPECT_NE(error("{\"trace_version\": 1}").find("domain"), std::string::npos);
  EXPECT_NE(error("{\"trace_version\": 7}").find("trace_version 7"), std::string::npos);
  EXPECT_NE(error("[1, 2]").find("bad.json"), std::string::npos);
}

}  // namespace
}  // namespace tamp::domains::clutter

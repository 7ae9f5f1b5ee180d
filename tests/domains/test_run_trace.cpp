// Run traces of symbolic clutter, Hanoi, multi_clutter and kitchen runs: what the recorder writes
// agrees with the run's record and its final state, and the JSON form reads back as written.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/hanoi/hanoi_runs.h"
#include "tamp/domains/hanoi/hanoi_trace.h"
#include "tamp/domains/kitchen/kitchen_runs.h"
#include "tamp/domains/kitchen/kitchen_trace.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/run_trace.h"
#include "tamp/domains/run_trace_recorder.h"

namespace tamp::domains::clutter {
namespace {

struct TracedRun {
  RunRecord record;
  std::vector<Location> final_locations;
  RunTrace trace;
};

TracedRun traced(const ClutterProblem& problem, ClutterRunConfig config,
                 const std::string& planner) {
  RunTraceRecorder recorder(traceSceneOf(problem));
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

// TMP-IDAN: every executed transition says what it was grounded to, and every step is one of
// the primitives of the transition it ran in (the last one asked before it).
void expectStepsAmongTheirTransitionsGrounded(const RunTrace& trace) {
  const TraceEvent* owner = nullptr;
  auto event = trace.events.begin();
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    for (; event != trace.events.end() && event->before_step <= i; ++event)
      if (event->type == "transition") owner = &*event;
    ASSERT_NE(owner, nullptr) << "step " << i << " before any transition";
    const TraceStep& s = trace.steps[i];
    const std::string primitive = s.kind + " " + s.agent + " " + s.object;
    EXPECT_NE(std::find(owner->grounded.begin(), owner->grounded.end(), primitive),
              owner->grounded.end())
        << "step " << i << " " << primitive << " in a transition grounded to "
        << (owner->grounded.empty() ? std::string("nothing") : owner->grounded.front());
  }
  for (const TraceEvent& e : trace.events)
    if (e.type == "transition" && e.result == "executed") {
      EXPECT_FALSE(e.grounded.empty()) << e.arc;
    }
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
  expectStepsAmongTheirTransitionsGrounded(run.trace);
  // Steps carry the graph they ran in, never decreasing, ending in the last one.
  for (std::size_t i = 1; i < run.trace.steps.size(); ++i)
    EXPECT_LE(run.trace.steps[i - 1].depth, run.trace.steps[i].depth);
  EXPECT_EQ(run.trace.steps.back().depth, run.record.depth);
  ASSERT_EQ(run.trace.networks.size(), 1u);
  EXPECT_NE(run.trace.networks[0].dot.find("digraph network"), std::string::npos);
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
  EXPECT_TRUE(run.trace.networks.empty());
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
  EXPECT_NE(error("{\"trace_version\": 2}").find("domain"), std::string::npos);
  EXPECT_NE(error("{\"trace_version\": 7}").find("trace_version 7"), std::string::npos);
  EXPECT_NE(error("[1, 2]").find("bad.json"), std::string::npos);
}

}  // namespace
}  // namespace tamp::domains::clutter

// The same recorder on the other domains: each supplies its scene and its executed primitives.
namespace tamp::domains {
namespace {

RunTrace readBack(const RunTrace& trace) {
  return runTraceFromJson(runTraceToJson(trace), "trace.json");
}

std::size_t countEvents(const RunTrace& t, const std::string& type) {
  return static_cast<std::size_t>(std::count_if(
      t.events.begin(), t.events.end(), [&](const TraceEvent& e) { return e.type == type; }));
}

const TraceObjectState& stateOf(const TraceStep& step, const std::string& object) {
  const auto it = std::find_if(step.after.begin(), step.after.end(),
                               [&](const TraceObjectState& s) { return s.name == object; });
  if (it == step.after.end()) throw std::logic_error("no object " + object + " after a step");
  return *it;
}

RunTrace tracedHanoi(const std::string& planner, std::vector<hanoi::Primitive>& executed) {
  hanoi::HanoiRunConfig config;
  config.disks = 3;
  config.depth_limit = 200;
  const auto run = [&] {
    return planner == "idan" ? hanoi::runHanoiIdan(config)
                             : hanoi::runHanoiPddl(config, *clutter::parsePddlPlannerName(planner));
  };
  const RunRecord unobserved = run();
  config.after_execution = [&](const hanoi::HanoiWorld&, const hanoi::Primitive& p) {
    executed.push_back(p);
  };
  RunTraceRecorder recorder(hanoi::traceSceneOf(config));
  config.observer = &recorder;
  const RunRecord r = run();
  EXPECT_EQ(r.status, RunStatus::kSolved);
  EXPECT_EQ(r.executions, executed.size());
  // Observing changes nothing in the run.
  EXPECT_EQ(r.depth, unobserved.depth);
  EXPECT_EQ(r.plans, unobserved.plans);
  EXPECT_EQ(r.executions, unobserved.executions);
  const RunTrace trace = readBack(recorder.finish(r));
  EXPECT_EQ(trace.depth, r.depth);
  if (planner == "idan") {
    EXPECT_EQ(countEvents(trace, "graph_created"), r.depth);
    EXPECT_EQ(trace.networks.size(), 1u);
  } else {
    EXPECT_EQ(countEvents(trace, "plan"), r.plans);
    EXPECT_TRUE(trace.networks.empty());
  }
  return trace;
}

TracePose at(double x, double y) {
  return {{x, y, 0.05}, {1.0, 0.0, 0.0, 0.0}};
}

TEST(RunTrace, PathStatesKeepTheObjectsOffTheirPosesAfterThePreviousStep) {
  TraceScene scene;
  scene.world = "geometric";
  for (const auto& [name, x] : {std::pair{"still", 0.0}, std::pair{"pushed", 1.0}}) {
    TraceBody body;
    body.name = name;
    body.pose = at(x, 0.0);
    scene.objects.push_back(body);
  }
  RunTraceRecorder recorder(scene);
  // A push: "pushed" moves 5 and 10 cm, "still" drifts half a millimetre (settling).
  for (const double x : {1.05, 1.1})
    recorder.afterWaypoint({{0.0}, {}, {{"still", at(0.0, 0.0005)}, {"pushed", at(x, 0.0)}}});
  recorder.afterExecution({"push",
                           "left_arm",
                           "pushed",
                           true,
                           0,
                           {},
                           {{"still", "table", at(0.0, 0.0)}, {"pushed", "table", at(1.1, 0.0)}}});
  // The next step starts where the push left things: nothing is off its pose.
  recorder.afterWaypoint({{0.0}, {}, {{"still", at(0.0, 0.0)}, {"pushed", at(1.1, 0.0)}}});
  recorder.afterExecution({"grasp",
                           "left_arm",
                           "still",
                           false,
                           0,
                           {},
                           {{"still", "table", at(0.0, 0.0)}, {"pushed", "table", at(1.1, 0.0)}}});
  const RunTrace trace = readBack(recorder.finish(RunRecord{}));
  ASSERT_EQ(trace.steps.size(), 2u);
  ASSERT_EQ(trace.steps[0].path.size(), 2u);
  for (const TraceWaypoint& w : trace.steps[0].path) {
    ASSERT_EQ(w.moved.size(), 1u);
    EXPECT_EQ(w.moved[0].name, "pushed");
  }
  EXPECT_EQ(trace.steps[0].path[1].moved[0].pose.xyz[0], 1.1);
  ASSERT_EQ(trace.steps[1].path.size(), 1u);
  EXPECT_TRUE(trace.steps[1].path[0].moved.empty());
}

TEST(RunTrace, HanoiTraceHasEveryPrimitiveInOrderAndTheDisksWhereTheyAre) {
  for (const std::string planner : {"idan", "lama"}) {
    SCOPED_TRACE(planner);
    std::vector<hanoi::Primitive> executed;
    const RunTrace trace = tracedHanoi(planner, executed);
    EXPECT_EQ(trace.domain, "hanoi");
    // The PR2 scene: the robot, the table with rods and pedestals, the disks stacked on rod 1.
    ASSERT_EQ(trace.scene.robots.size(), 1u);
    EXPECT_EQ(trace.scene.robots[0].start.size(), trace.scene.robots[0].variables.size());
    EXPECT_EQ(trace.scene.fixed.size(), 7u);
    ASSERT_EQ(trace.scene.objects.size(), 3u);
    for (std::size_t k = 1; k < 3; ++k) {
      EXPECT_GT(trace.scene.objects[k].shape.radius, trace.scene.objects[k - 1].shape.radius)
          << "disk1 is the smallest";
      EXPECT_GT(trace.scene.objects[k - 1].pose.xyz[2], trace.scene.objects[k].pose.xyz[2])
          << "the largest at the bottom";
    }
    ASSERT_EQ(trace.steps.size(), executed.size());
    for (std::size_t i = 0; i < executed.size(); ++i) {
      const TraceStep& s = trace.steps[i];
      EXPECT_EQ(s.kind, hanoi::toString(executed[i].kind)) << i;
      EXPECT_EQ(s.agent, std::string(hanoi::toString(executed[i].arm)) + "_arm") << i;
      ASSERT_TRUE(s.succeeded);
      // The disk it names is where the primitive put it.
      const std::string& at = stateOf(s, s.object).location;
      if (executed[i].kind == hanoi::PrimitiveKind::kPick) {
        EXPECT_EQ(at, s.agent.substr(0, s.agent.size() - 4) + "_hand") << i;
      } else if (executed[i].kind == hanoi::PrimitiveKind::kPlace) {
        EXPECT_EQ(at, "rod" + std::to_string(executed[i].rod + 1)) << i;
      }
    }
    for (const TraceObjectState& s : trace.steps.back().after) EXPECT_EQ(s.location, "rod3");
  }
}

TEST(RunTrace, MultiClutterTraceHasEveryExecutionAndANetworkPerTask) {
  namespace mc = multi_clutter;
  for (const std::string planner : {"idan", "lama"}) {
    SCOPED_TRACE(planner);
    mc::MultiClutterRunConfig config;
    config.scene.objects = 16;
    config.scene.targets = 2;
    config.scene.seed = 3;
    config.failures = true;
    const mc::MultiClutterInstance instance = mc::makeMultiClutterInstance(config);
    RunTraceRecorder recorder(mc::traceSceneOf(instance));
    config.observer = &recorder;
    const mc::MultiClutterRun run =
        planner == "idan"
            ? mc::runMultiClutterIdan(instance, config)
            : mc::runMultiClutterPddl(instance, config, *mc::parseMultiClutterPddlPlanner(planner));
    ASSERT_EQ(run.record.status, RunStatus::kSolved);
    const RunTrace trace = readBack(recorder.finish(run.record));
    EXPECT_EQ(trace.scene.arm_bases.size(), 2u);
    EXPECT_EQ(std::count_if(trace.scene.objects.begin(), trace.scene.objects.end(),
                            [](const TraceBody& b) { return b.role == "target"; }),
              2);
    ASSERT_EQ(trace.steps.size(), run.record.executions);
    std::size_t failed = 0;
    std::vector<std::size_t> by_robot(2, 0);
    for (const TraceStep& s : trace.steps) {
      ASSERT_EQ(s.after.size(), instance.numObjects());
      by_robot[s.agent == "robot1" ? 0 : 1]++;
      if (!s.succeeded) {
        ++failed;
        continue;
      }
      // In order: each primitive leaves its object where that primitive puts it.
      const std::string& at = stateOf(s, s.object).location;
      const std::string expected = s.kind == "grasp"   ? "hand_" + s.agent
                                   : s.kind == "store" ? "safe_space_" + s.agent
                                                       : "retrieved_" + s.agent;
      EXPECT_EQ(at, expected) << s.kind << " " << s.object;
    }
    EXPECT_EQ(failed, run.record.execution_failures);
    EXPECT_GT(failed, 0u) << "pick a seed whose run meets failures";
    for (std::size_t r = 0; r < 2; ++r) EXPECT_EQ(by_robot[r], run.robots[r].executions);
    for (std::size_t o = 0; o < instance.numObjects(); ++o)
      EXPECT_EQ(trace.steps.back().after[o].location.substr(0, 4),
                std::string(mc::toString(run.final_locations[o].kind)).substr(0, 4));
    if (planner == "idan") {
      // One network per allotted task, its graphs numbered on from the previous network's.
      ASSERT_EQ(trace.networks.size(), run.allocation->steps.size());
      EXPECT_EQ(trace.networks.front().first_graph, 1u);
      for (std::size_t n = 0; n < trace.networks.size(); ++n) {
        if (n > 0) {
          EXPECT_GT(trace.networks[n].first_graph, trace.networks[n - 1].first_graph);
        }
        EXPECT_EQ(trace.networks[n].name.rfind("robot", 0), 0u) << trace.networks[n].name;
        EXPECT_NE(trace.networks[n].dot.find("digraph network"), std::string::npos);
      }
      EXPECT_EQ(countEvents(trace, "graph_created"), run.record.depth);
      EXPECT_EQ(countEvents(trace, "graph_finished"), run.record.depth);
      for (std::size_t i = 1; i < trace.steps.size(); ++i)
        EXPECT_LE(trace.steps[i - 1].depth, trace.steps[i].depth);
      EXPECT_EQ(trace.steps.back().depth, run.record.depth);
      clutter::expectStepsAmongTheirTransitionsGrounded(trace);
    } else {
      EXPECT_EQ(countEvents(trace, "plan"), run.record.plans);
    }
  }
}

TEST(RunTrace, KitchenTraceHasEveryPrimitiveInOrderAndTheTableSetAtTheEnd) {
  for (const std::string planner : {"idan", "lama"}) {
    SCOPED_TRACE(planner);
    kitchen::KitchenRunConfig config;  // the paper's problem: two diners, two radishes
    const auto run = [&] {
      return planner == "idan" ? kitchen::runKitchenIdan(config)
                               : kitchen::runKitchenPddl(config, *parsePddlPlannerName(planner));
    };
    const RunRecord unobserved = run().record;
    std::vector<kitchen::Primitive> executed;
    config.after_execution = [&](const kitchen::KitchenWorld&, const kitchen::Primitive& p) {
      executed.push_back(p);
    };
    const kitchen::KitchenLayout layout = kitchen::makeKitchenLayout(config);
    RunTraceRecorder recorder(kitchen::traceSceneOf(layout));
    config.observer = &recorder;
    const RunRecord r = run().record;
    ASSERT_EQ(r.status, RunStatus::kSolved);
    EXPECT_EQ(r.executions, unobserved.executions) << "observing changes nothing";
    const RunTrace trace = readBack(recorder.finish(r));
    EXPECT_EQ(trace.domain, "kitchen");
    // Furniture, and the items: 2 cabbages, 2 radishes, 2 glasses; the cabbages behind a
    // radish are the targets.
    EXPECT_EQ(trace.scene.fixed.size(), 4u);
    ASSERT_EQ(trace.scene.objects.size(), 6u);
    for (const TraceBody& b : trace.scene.objects) {
      if (b.name.rfind("radish", 0) == 0) {
        EXPECT_EQ(b.role, "blocking") << b.name;
      }
    }
    ASSERT_EQ(trace.steps.size(), executed.size());
    for (std::size_t i = 0; i < executed.size(); ++i) {
      const TraceStep& s = trace.steps[i];
      EXPECT_EQ(s.kind, kitchen::toString(executed[i].kind)) << i;
      EXPECT_EQ(s.agent, executed[i].agent()) << i;
      if (!s.succeeded) continue;
      if (executed[i].kind == kitchen::PrimitiveKind::kPick) {
        EXPECT_EQ(stateOf(s, s.object).location, s.agent.substr(0, s.agent.size() - 4) + "_hand")
            << i;
      } else if (executed[i].kind == kitchen::PrimitiveKind::kPlace) {
        EXPECT_EQ(stateOf(s, s.object).location, kitchen::toString(executed[i].place)) << i;
      }
    }
    // At the end: every radish at its initial pose, the cabbages on plates, the glasses in cups,
    // each item drawn where its place is.
    for (const TraceObjectState& st : trace.steps.back().after) {
      const std::string kind = st.name.substr(0, st.name.find_first_of("0123456789"));
      const std::string expected = kind == "radish"    ? "radish_home"
                                   : kind == "cabbage" ? "plate"
                                                       : "cup";
      EXPECT_EQ(st.location.rfind(expected, 0), 0u) << st.name << " at " << st.location;
    }
    const TraceObjectState& radish = stateOf(trace.steps.back(), "radish1");
    const TraceBody& radish_start =
        *std::find_if(trace.scene.objects.begin(), trace.scene.objects.end(),
                      [](const TraceBody& b) { return b.name == "radish1"; });
    for (int k = 0; k < 3; ++k)
      EXPECT_DOUBLE_EQ(radish.pose.xyz[k], radish_start.pose.xyz[k]) << "put back where it was";
  }
}

}  // namespace
}  // namespace tamp::domains

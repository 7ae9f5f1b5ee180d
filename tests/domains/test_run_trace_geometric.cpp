// The trace of a geometric clutter run: the robot by its URDF name, executed paths of the robot's
// states, held objects riding along, and object poses after each step equal the simulator's.
#include <gtest/gtest.h>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_backend.h"
#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/domains/run_trace_recorder.h"

namespace tamp::domains::clutter {
namespace {

TEST(RunTraceGeometric, PathsAndPosesOfAFourObjectRun) {
  ClutterRunConfig config = testConfig(4, 1, false);
  const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, config.instance);
  RunTraceRecorder recorder(traceSceneOf(problem));
  config.observer = &recorder;
  // What the simulator says after every execution, to compare with the trace.
  std::vector<std::vector<geometry::ObjectState>> simulated;
  config.after_execution = [&](const ClutterWorld& world, const Primitive&, bool) {
    simulated.push_back(
        dynamic_cast<const GeometricClutterWorld&>(world).simulator().objectStates());
  };
  const RunRecord record = runClutterIdan(problem, config);
  const RunTrace trace = recorder.finish(record);
  ASSERT_EQ(record.status, RunStatus::kSolved);
  ASSERT_EQ(trace.scene.robots.size(), 1u);
  const TraceRobot& robot = trace.scene.robots.front();
  EXPECT_EQ(robot.name, "baxter");
  EXPECT_EQ(robot.variables.size(), robot.start.size());
  ASSERT_EQ(trace.steps.size(), record.executions);
  ASSERT_EQ(simulated.size(), trace.steps.size());
  bool some_path = false, some_held = false;
  for (std::size_t s = 0; s < trace.steps.size(); ++s) {
    const TraceStep& step = trace.steps[s];
    if (step.kind != "lift" && step.succeeded) {
      EXPECT_FALSE(step.path.empty()) << step.kind;
    }
    for (const TraceWaypoint& w : step.path) {
      ASSERT_EQ(w.q.size(), robot.variables.size());
      some_path = true;
      for (const TraceHeld& h : w.held) {
        some_held = true;
        EXPECT_TRUE(h.agent == "left_arm" || h.agent == "right_arm") << h.agent;
      }
    }
    ASSERT_EQ(step.after.size(), simulated[s].size());
    for (std::size_t o = 0; o < step.after.size(); ++o) {
      EXPECT_EQ(step.after[o].name, simulated[s][o].name);
      const Eigen::Vector3d p = simulated[s][o].pose.translation();
      EXPECT_DOUBLE_EQ(step.after[o].pose.xyz[0], p.x());
      EXPECT_DOUBLE_EQ(step.after[o].pose.xyz[1], p.y());
      EXPECT_DOUBLE_EQ(step.after[o].pose.xyz[2], p.z());
    }
  }
  EXPECT_TRUE(some_path);
  EXPECT_TRUE(some_held) << "a grasp lifts its object: it is held at the lift's states";
  EXPECT_EQ(trace.scene.objects.size(), 4u);
  EXPECT_FALSE(trace.scene.regions.empty());
}

}  // namespace
}  // namespace tamp::domains::clutter

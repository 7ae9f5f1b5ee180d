// multi_clutter end to end in the symbolic world: TMP-IDAN with the utility allocation, the joint
// PDDL problem and the allocate-then-plan-per-robot variant.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "scripted_obstruction.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"

namespace tamp::domains::multi_clutter {
namespace {

MultiClutterRunConfig config(std::size_t objects, std::size_t targets, std::uint64_t seed,
                             bool failures = false) {
  MultiClutterRunConfig c;
  c.scene.objects = objects;
  c.scene.targets = targets;
  c.scene.seed = seed;
  c.failures = failures;
  c.time_limit_s = 0;  // tests assert outcomes, never time
  return c;
}

// Every object is in exactly one place that makes sense for it: targets retrieved or held by a
// robot, re-arranged objects in a safe space or still in the hand that took them off the table
// (a PDDL plan may end there), the rest on the table; and the record's counts add up to those
// places.
void expectAccountedFor(const MultiClutterRun& run, const MultiClutterInstance& instance) {
  ASSERT_EQ(run.final_locations.size(), instance.numObjects());
  std::size_t stored = 0;
  std::vector<std::size_t> stored_by(instance.numRobots(), 0),
      retrieved_by(instance.numRobots(), 0);
  for (ObjectId o = 0; o < instance.numObjects(); ++o) {
    const Location l = run.final_locations[o];
    if (instance.isTarget(o)) {
      EXPECT_TRUE(l.kind == Location::Kind::kRetrieved || l.kind == Location::Kind::kHand)
          << "target " << o << " is " << toString(l.kind);
      if (l.kind != Location::Kind::kTable) ++retrieved_by.at(l.robot);
      continue;
    }
    EXPECT_NE(l.kind, Location::Kind::kRetrieved) << "object " << o << " is not a target";
    if (l.kind == Location::Kind::kSafeSpace || l.kind == Location::Kind::kHand) {
      ++stored;
      ++stored_by.at(l.robot);
    }
  }
  EXPECT_EQ(run.record.objects_rearranged, stored);
  ASSERT_EQ(run.robots.size(), instance.numRobots());
  std::size_t executions = 0;
  for (RobotId r = 0; r < instance.numRobots(); ++r) {
    EXPECT_EQ(run.robots[r].objects_rearranged, stored_by[r]);
    EXPECT_EQ(run.robots[r].targets_retrieved, retrieved_by[r]);
    executions += run.robots[r].executions;
  }
  EXPECT_EQ(run.record.executions, executions);
}

void expectRetrievedByAllottedRobot(const MultiClutterRun& run) {
  ASSERT_TRUE(run.allocation);
  ASSERT_TRUE(run.allocation->unallocated.empty());
  for (std::size_t t = 0; t < run.targets; ++t) {
    ASSERT_TRUE(run.retrieved_by[t]) << "target of task " << t;
    EXPECT_EQ(*run.retrieved_by[t], *run.allocation->robot_of_task[t]) << "task " << t;
  }
}

TEST(MultiClutterRuns, IdanRetrievesEachTargetWithItsAllottedRobot) {
  std::size_t rearranged = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    // The size of the end-to-end requirement, and a more cluttered one.
    const auto c = seed <= 6 ? config(8, 2, seed) : config(24, 3, seed);
    const MultiClutterInstance instance = makeMultiClutterInstance(c);
    const MultiClutterRun run = runMultiClutterIdan(instance, c);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << "seed " << seed;
    expectAccountedFor(run, instance);
    expectRetrievedByAllottedRobot(run);
    for (const Location& l : run.final_locations)
      EXPECT_NE(l.kind, Location::Kind::kHand) << "TMP-IDAN stores what it takes";
    // With failures off each re-arrangement is one graph (depth = re-arrangements + one per
    // task), and the run re-arranges exactly the sub-tasks of the decomposition.
    EXPECT_EQ(run.record.depth, run.record.objects_rearranged + instance.numTasks());
    EXPECT_EQ(run.record.objects_rearranged, run.record.blocking_set_size) << "seed " << seed;
    for (RobotId r = 0; r < 2; ++r)
      EXPECT_EQ(run.robots[r].objects_rearranged, run.robots[r].subtasks_planned);
    rearranged += run.record.objects_rearranged;
    std::size_t depth = 0;
    for (const RobotFigures& f : run.robots) depth += f.depth;
    EXPECT_EQ(depth, run.record.depth);
  }
  EXPECT_GT(rearranged, 0u) << "no instance needed a re-arrangement";
}

TEST(MultiClutterRuns, IdanWithExecutionFailures) {
  std::size_t failed = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto c = config(16, 3, seed, true);
    const MultiClutterInstance instance = makeMultiClutterInstance(c);
    const MultiClutterRun run = runMultiClutterIdan(instance, c);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << "seed " << seed;
    expectAccountedFor(run, instance);
    expectRetrievedByAllottedRobot(run);
    failed += run.record.execution_failures;
  }
  EXPECT_GT(failed, 0u) << "the failure model never fired";
}

TEST(MultiClutterRuns, IdanOnALargeTable) {
  const auto c = config(1024, 16, 2);
  const MultiClutterInstance instance = makeMultiClutterInstance(c);
  const MultiClutterRun run = runMultiClutterIdan(instance, c);
  EXPECT_EQ(run.record.status, RunStatus::kSolved);
  expectAccountedFor(run, instance);
  expectRetrievedByAllottedRobot(run);
}

TEST(MultiClutterRuns, JointPddlRetrievesEveryTarget) {
  const auto planner = parseMultiClutterPddlPlanner("astar-ff");
  ASSERT_TRUE(planner);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto c = config(8, 2, seed);
    const MultiClutterInstance instance = makeMultiClutterInstance(c);
    const MultiClutterRun run = runMultiClutterPddl(instance, c, *planner);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << "seed " << seed;
    EXPECT_FALSE(run.allocation);
    expectAccountedFor(run, instance);
    for (std::size_t t = 0; t < run.targets; ++t) EXPECT_TRUE(run.retrieved_by[t]);
    EXPECT_GE(run.record.plans, 1u);
  }
}

TEST(MultiClutterRuns, JointPddlWithFailuresReplans) {
  const auto planner = parseMultiClutterPddlPlanner("gbfs-ff");
  ASSERT_TRUE(planner);
  std::size_t replans = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    auto c = config(16, 3, seed, true);
    c.candidates = 1;  // every failed execution ends the plan
    const MultiClutterInstance instance = makeMultiClutterInstance(c);
    const MultiClutterRun run = runMultiClutterPddl(instance, c, *planner);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << "seed " << seed;
    expectAccountedFor(run, instance);
    replans += run.record.replans;
  }
  EXPECT_GT(replans, 0u);
}

TEST(MultiClutterRuns, AllocatedPddlUsesTheSameAllocationAsIdan) {
  const auto planner = parseMultiClutterPddlPlanner("astar-lmcut+alloc");
  ASSERT_TRUE(planner);
  EXPECT_TRUE(planner->allocate);
  EXPECT_EQ(planner->name(), "astar-lmcut+alloc");
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const auto c = config(8, 2, seed);
    const MultiClutterInstance instance = makeMultiClutterInstance(c);
    const MultiClutterRun pddl = runMultiClutterPddl(instance, c, *planner);
    const MultiClutterRun idan = runMultiClutterIdan(instance, c);
    EXPECT_EQ(pddl.record.status, RunStatus::kSolved) << "seed " << seed;
    expectAccountedFor(pddl, instance);
    expectRetrievedByAllottedRobot(pddl);
    ASSERT_TRUE(idan.allocation);
    EXPECT_EQ(pddl.allocation->robot_of_task, idan.allocation->robot_of_task);
    EXPECT_DOUBLE_EQ(pddl.allocation->combined_utility, idan.allocation->combined_utility);
    // Optimal per-robot plans re-arrange what the decomposition planned.
    EXPECT_EQ(pddl.record.objects_rearranged, idan.record.objects_rearranged) << "seed " << seed;
  }
}

// robot1 at the origin looking up the y axis; the target 60 cm ahead of it, with o2 10 cm
// before it; robot2 behind robot1, reaching o2 (87 cm away: its pre-grasps are within a Panda's
// reach) but not the target (97 cm).
MultiClutterScene aBlockerOnlyTheOtherRobotReaches() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0.2, -0.35}}};
  s.objects = {{"o1", {0, 0.60}, 0.03, true}, {"o2", {0, 0.50}, 0.03, false}};
  s.targets = {0};
  return s;
}

// robot1's only way to its target is past o2, to which the motion level finds robot1 no way in
// and nothing movable in the way; robot2 cannot take the task over (it does not reach the
// target) but reaches o2: it takes o2 off the table for robot1 (a sub-task of robot1's task
// done by the other robot), and robot1 then retrieves its target. Both allocating loops alike.
TEST(MultiClutterRuns, AnotherRobotClearsWhatTheAllottedOneHasNoWayInTo) {
  const MultiClutterInstance instance(aBlockerOnlyTheOtherRobotReaches());
  ASSERT_EQ(*instance.obstacles(0, 0), std::vector<ObjectId>{1});
  ASSERT_FALSE(instance.reachable(1, 0));
  ASSERT_TRUE(instance.reachable(1, 1));
  ASSERT_TRUE(instance.obstacles(1, 1)->empty());
  const auto c = config(2, 1, 1);
  for (const std::string planner : {"idan", "gbfs-ff+alloc"}) {
    SymbolicMultiClutterWorld world(instance, clutter::FailureModel::none(), 1);
    ScriptedObstruction motion(2, {{Primitive::Kind::kGrasp, 1, 0}, {}, {}, {}, {}});
    const MultiClutterRun run =
        planner == "idan" ? runMultiClutterIdan(instance, c, world, motion)
                          : runMultiClutterPddl(instance, c, *parseMultiClutterPddlPlanner(planner),
                                                world, motion);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << planner;
    EXPECT_EQ(run.tasks_taken_over, 0u) << planner;
    EXPECT_EQ(run.clearing_subtasks, 1u) << planner;
    EXPECT_EQ(run.cleared_for_others, 1u) << planner;
    EXPECT_EQ(run.robots.at(1).objects_rearranged, 1u) << planner;
    EXPECT_EQ(run.robots.at(0).objects_rearranged, 0u) << planner;
    EXPECT_EQ(run.retrieved_by.at(0), RobotId{0}) << planner;
    expectAccountedFor(run, instance);
    expectRetrievedByAllottedRobot(run);
  }
}

// robot1 at the origin looking up the y axis, robot2 too far to reach anything; two targets
// robot1 reaches, one nobody does.
MultiClutterScene aTargetNobodyReaches() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0, 50}}};
  s.objects = {{"o1", {0, 0.4}, 0.03, true},
               {"o2", {0.3, 0.3}, 0.03, true},
               {"o3", {0, 3.0}, 0.03, true},
               {"o4", {0.3, 0.1}, 0.03, false}};
  s.targets = {0, 1, 2};
  return s;
}

// A task no robot can do leaves the run unsolvable, and both loops still do every allotted task.
TEST(MultiClutterRuns, AnUnallocatedTaskDoesNotStopTheAllottedOnes) {
  const MultiClutterInstance instance(aTargetNobodyReaches());
  const auto c = config(4, 3, 1);
  const MultiClutterRun idan = runMultiClutterIdan(instance, c);
  const MultiClutterRun alloc =
      runMultiClutterPddl(instance, c, *parseMultiClutterPddlPlanner("gbfs-ff+alloc"));
  for (const MultiClutterRun* run : {&idan, &alloc}) {
    const std::string name = run->record.planner;
    ASSERT_TRUE(run->allocation) << name;
    ASSERT_EQ(run->allocation->unallocated, std::vector<std::size_t>{2}) << name;
    ASSERT_EQ(run->allocation->steps.size(), 2u) << name;
    EXPECT_EQ(run->record.status, RunStatus::kUnsolvable) << name;
    for (const idan::AllocationStep& s : run->allocation->steps) {
      ASSERT_TRUE(run->retrieved_by[s.task]) << name << ": task " << s.task;
      EXPECT_EQ(*run->retrieved_by[s.task], s.robot) << name << ": task " << s.task;
    }
    EXPECT_FALSE(run->retrieved_by[2]) << name;
  }
}

// The robots facing each other across a 1 m table; the target nearer robot1, with nothing in its
// way, while b stands between it and robot2: the utility allots it to robot1.
MultiClutterScene aTargetBothReach() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0.5, -0.15}}, {"robot2", {0.5, 1.15}}};
  s.objects = {{"o1", {0.5, 0.45}, 0.03, true}, {"o2", {0.5, 0.55}, 0.03, false}};
  s.targets = {0};
  return s;
}

// The motion level finds no way in for robot1 to the target and nothing movable in the way: its
// network ends without a feasible transition and robot2, which reaches the target, takes the task
// over, re-arranging b first; the allocation stays the utility's. Both loops alike.
TEST(MultiClutterRuns, TheOtherRobotTakesOverATaskItsRobotHasNoWayInTo) {
  const MultiClutterInstance instance(aTargetBothReach());
  ASSERT_TRUE(instance.obstacles(0, 0)->empty());
  ASSERT_EQ(*instance.obstacles(1, 0), std::vector<ObjectId>{1});
  const auto c = config(2, 1, 1);
  for (const std::string planner : {"idan", "gbfs-ff+alloc"}) {
    SymbolicMultiClutterWorld world(instance, clutter::FailureModel::none(), 1);
    ScriptedObstruction motion(2, {{Primitive::Kind::kGrasp, 0, 0}, {}, {}, {}, {}});
    const MultiClutterRun run =
        planner == "idan" ? runMultiClutterIdan(instance, c, world, motion)
                          : runMultiClutterPddl(instance, c, *parseMultiClutterPddlPlanner(planner),
                                                world, motion);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << planner;
    ASSERT_TRUE(run.allocation) << planner;
    EXPECT_EQ(run.allocation->robot_of_task.at(0), RobotId{0}) << planner;
    EXPECT_EQ(run.tasks_taken_over, 1u) << planner;
    EXPECT_EQ(run.retrieved_by.at(0), RobotId{1}) << planner;
    EXPECT_EQ(run.robots.at(1).objects_rearranged, 1u) << planner;
    EXPECT_EQ(run.robots.at(0).executions, 0u) << planner;
    expectAccountedFor(run, instance);
  }
}

// robot1 at the origin looking up the y axis, robot2 too far to reach anything; two targets
// robot1 reaches with nothing in their way in the plane.
MultiClutterScene twoFreeTargets() {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0, 50}}};
  s.objects = {{"o1", {0, 0.5}, 0.03, true}, {"o2", {0.3, 0.3}, 0.03, true}};
  s.targets = {0, 1};
  return s;
}

// The motion level finds no way in to the first task's target while the second's stands on the
// table (a target is never re-arranged): the first task waits behind the second and is done
// after it. Both allocating loops alike.
TEST(MultiClutterRuns, ATaskBlockedByAnotherTargetWaitsForItsTask) {
  const MultiClutterInstance instance(twoFreeTargets());
  const auto c = config(2, 2, 1);
  for (const std::string planner : {"idan", "gbfs-ff+alloc"}) {
    const idan::Allocation allocation = idan::allocateTasks(instance.allocationProblem(), 1);
    ASSERT_EQ(allocation.steps.size(), 2u);
    const ObjectId first = instance.target(allocation.steps[0].task);
    const ObjectId second = instance.target(allocation.steps[1].task);
    SymbolicMultiClutterWorld world(instance, clutter::FailureModel::none(), 1);
    ScriptedObstruction motion(2, {{Primitive::Kind::kGrasp, first, 0}, {second}, {second}, {}, {}},
                               second);
    const MultiClutterRun run =
        planner == "idan" ? runMultiClutterIdan(instance, c, world, motion)
                          : runMultiClutterPddl(instance, c, *parseMultiClutterPddlPlanner(planner),
                                                world, motion);
    EXPECT_EQ(run.record.status, RunStatus::kSolved) << planner;
    EXPECT_EQ(run.tasks_waited, 1u) << planner;
    EXPECT_EQ(run.tasks_taken_over, 0u) << planner;
    expectAccountedFor(run, instance);
    expectRetrievedByAllottedRobot(run);
  }
}

TEST(MultiClutterRuns, PlannerNames) {
  EXPECT_TRUE(parseMultiClutterPddlPlanner("lama"));
  EXPECT_FALSE(parseMultiClutterPddlPlanner("astar-ff@chain"));
  EXPECT_FALSE(parseMultiClutterPddlPlanner("astar-ff+rel"));
  EXPECT_FALSE(parseMultiClutterPddlPlanner("idan"));
  EXPECT_FALSE(parseMultiClutterPddlPlanner("astar-nosuch+alloc"));
}

TEST(MultiClutterRuns, TheRecordCarriesTheAllocationAndEachRobot) {
  const auto c = config(8, 2, 3);
  const MultiClutterInstance instance = makeMultiClutterInstance(c);
  const MultiClutterRun run = runMultiClutterIdan(instance, c);
  std::ostringstream line;
  writeJsonLine(line, run, instance);
  const auto j = nlohmann::json::parse(line.str());
  EXPECT_EQ(j.at("domain"), "multi_clutter");
  EXPECT_EQ(j.at("targets"), 2);
  EXPECT_EQ(j.at("allocation").at("method"), "utility");
  EXPECT_DOUBLE_EQ(j.at("allocation").at("combined_utility").get<double>(),
                   run.allocation->combined_utility);
  ASSERT_EQ(j.at("allocation").at("tasks").size(), 2u);
  for (const auto& t : j.at("allocation").at("tasks")) {
    EXPECT_EQ(t.at("robot"), t.at("retrieved_by"));
    EXPECT_DOUBLE_EQ(t.at("utility").get<double>(), 1.0 / (1.0 + t.at("o_c").get<double>()));
    EXPECT_EQ(t.at("o_c").get<int>(),
              t.at("obstacles").get<int>() - t.at("intra").get<int>() - t.at("inter").get<int>());
  }
  ASSERT_EQ(j.at("robots").size(), 2u);
  EXPECT_EQ(j.at("robots")[0].at("robot"), "robot1");
  std::size_t depth = 0;
  for (const auto& r : j.at("robots")) depth += r.at("depth").get<std::size_t>();
  EXPECT_EQ(depth, j.at("depth").get<std::size_t>());
}

// A task-planning limit ends both loops with the limit's status and a record that still accounts
// for every object.
TEST(MultiClutterRuns, ATimeLimitEndsTheRunWithItsStatus) {
  auto c = config(64, 4, 1);
  c.time_limit_s = 1e-9;  // less than any graph or problem takes
  const MultiClutterInstance instance = makeMultiClutterInstance(c);
  const MultiClutterRun idan = runMultiClutterIdan(instance, c);
  EXPECT_EQ(idan.record.status, RunStatus::kTimeLimit);
  ASSERT_EQ(idan.final_locations.size(), instance.numObjects());
  const MultiClutterRun pddl =
      runMultiClutterPddl(instance, c, *parseMultiClutterPddlPlanner("astar-ff"));
  EXPECT_EQ(pddl.record.status, RunStatus::kTimeLimit);
  EXPECT_EQ(pddl.record.executions, 0u);
}

}  // namespace
}  // namespace tamp::domains::multi_clutter

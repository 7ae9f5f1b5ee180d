// Task allocation (paper 5.2.2) and decomposition (5.2.3) on worked examples computed by hand.
#include <gtest/gtest.h>

#include <set>

#include "tamp/idan/task_allocator.h"
#include "tamp/idan/task_decomposition.h"

namespace tamp::idan {
namespace {

using Sets = std::vector<std::vector<std::optional<std::vector<AllocationObject>>>>;

AllocationProblem problemOf(Sets sets) {
  AllocationProblem p;
  p.robots = sets.size();
  p.tasks = sets.empty() ? 0 : sets.front().size();
  p.obstacles = std::move(sets);
  return p;
}

// A seed whose allocation order starts at task `first` (the order is a rotation from there).
std::uint64_t seedStartingAt(std::size_t tasks, std::size_t first) {
  for (std::uint64_t seed = 1; seed < 1000; ++seed)
    if (allocationOrder(tasks, seed).front() == first) return seed;
  ADD_FAILURE() << "no seed starts at task " << first;
  return 0;
}

// Two robots, three tasks, taken in the order t0, t1, t2:
//   t0: |O_{r0,t0}| = 3, |O_{r1,t0}| = 2, nothing allotted yet -> r1, O^c 2, U 1/3.
//   t1: r0: {4,6,7,8}: intra 0, inter 1 (object 4 is in r1's t0), O^c 3;
//       r1: {5,9,10,11,12}: intra 1 (object 5, r1's own t0), inter 0, O^c 4 -> r0, U 1/4.
//   t2: r0: {6,4,13}: intra 2 (6 and 4 are in r0's t1), inter 0 (4 is also in r1's t0 but
//       already counted once), O^c 1; r1: {4,5,14,15}: intra 2 (4, 5), inter 0, O^c 2 -> r0,
//       U 1/2. Combined utility 1/3 + 1/4 + 1/2 = 13/12.
Sets workedExample() {
  return {{std::vector<AllocationObject>{1, 2, 3}, std::vector<AllocationObject>{4, 6, 7, 8},
           std::vector<AllocationObject>{6, 4, 13}},
          {std::vector<AllocationObject>{4, 5}, std::vector<AllocationObject>{5, 9, 10, 11, 12},
           std::vector<AllocationObject>{4, 5, 14, 15}}};
}

TEST(TaskAllocator, WorkedExampleEveryTermOfTheUtility) {
  const Allocation a = allocateTasks(problemOf(workedExample()), seedStartingAt(3, 0));
  ASSERT_EQ(a.steps.size(), 3u);
  const AllocationStep& s0 = a.steps[0];
  EXPECT_EQ(s0.task, 0u);
  EXPECT_EQ(s0.robot, 1u);
  EXPECT_EQ(s0.obstacles, 2u);
  EXPECT_EQ(s0.intra, 0u);
  EXPECT_EQ(s0.inter, 0u);
  EXPECT_EQ(s0.o_c, 2u);
  EXPECT_DOUBLE_EQ(s0.utility, 1.0 / 3.0);
  const AllocationStep& s1 = a.steps[1];
  EXPECT_EQ(s1.task, 1u);
  EXPECT_EQ(s1.robot, 0u);
  EXPECT_EQ(s1.obstacles, 4u);
  EXPECT_EQ(s1.intra, 0u);
  EXPECT_EQ(s1.inter, 1u);  // object 4, in r1's t0
  EXPECT_EQ(s1.o_c, 3u);
  EXPECT_DOUBLE_EQ(s1.utility, 0.25);
  const AllocationStep& s2 = a.steps[2];
  EXPECT_EQ(s2.task, 2u);
  EXPECT_EQ(s2.robot, 0u);
  EXPECT_EQ(s2.obstacles, 3u);
  EXPECT_EQ(s2.intra, 2u);  // 6 and 4, in r0's t1
  EXPECT_EQ(s2.inter, 0u);  // 4 is shared with r1's t0 too, but subtracted once
  EXPECT_EQ(s2.o_c, 1u);
  EXPECT_DOUBLE_EQ(s2.utility, 0.5);
  for (const AllocationStep& s : a.steps) {
    EXPECT_EQ(s.tied, 1u);
    EXPECT_FALSE(s.random_choice);
  }
  EXPECT_DOUBLE_EQ(a.combined_utility, 1.0 / 3.0 + 0.25 + 0.5);
  EXPECT_EQ(a.robot_of_task, (std::vector<std::optional<std::size_t>>{1u, 0u, 0u}));
  EXPECT_EQ(a.tasks_of_robot, (std::vector<std::vector<std::size_t>>{{1, 2}, {0}}));
  EXPECT_TRUE(a.unallocated.empty());
}

// The intra term of the candidate that lost: r1 on t1 counts object 5 of its own t0.
TEST(TaskAllocator, IntraRobotTermDecidesAgainstTheOtherRobot) {
  // t0 -> r1 ({5}); t1: r0 {7, 8} (O^c 2), r1 {5, 9} (intra 1, O^c 1) -> r1.
  Sets sets{{std::vector<AllocationObject>{1, 2}, std::vector<AllocationObject>{7, 8}},
            {std::vector<AllocationObject>{5}, std::vector<AllocationObject>{5, 9}}};
  const Allocation a = allocateTasks(problemOf(sets), seedStartingAt(2, 0));
  ASSERT_EQ(a.steps.size(), 2u);
  EXPECT_EQ(a.steps[1].robot, 1u);
  EXPECT_EQ(a.steps[1].intra, 1u);
  EXPECT_EQ(a.steps[1].o_c, 1u);
  EXPECT_DOUBLE_EQ(a.steps[1].utility, 0.5);
}

// Inter-robot double counting sums over every other robot's earlier tasks.
TEST(TaskAllocator, InterRobotTermCountsEveryOtherRobot) {
  // Three robots; t0 -> r0 ({1}), t1 -> r1 ({2}); t2: r2 {1, 2, 3}: inter 2 (one object of each
  // other robot), O^c 1; r0 {1, 9, 10}: intra 1, O^c 2; r1 {2, 11, 12}: intra 1, O^c 2.
  Sets sets{{std::vector<AllocationObject>{1}, std::vector<AllocationObject>{5, 6},
             std::vector<AllocationObject>{1, 9, 10}},
            {std::vector<AllocationObject>{1, 2}, std::vector<AllocationObject>{2},
             std::vector<AllocationObject>{2, 11, 12}},
            {std::vector<AllocationObject>{1, 2, 3}, std::vector<AllocationObject>{2, 3, 4},
             std::vector<AllocationObject>{1, 2, 3}}};
  const Allocation a = allocateTasks(problemOf(sets), seedStartingAt(3, 0));
  ASSERT_EQ(a.steps.size(), 3u);
  EXPECT_EQ(a.steps[0].robot, 0u);
  EXPECT_EQ(a.steps[1].robot, 1u);
  EXPECT_EQ(a.steps[2].robot, 2u);
  EXPECT_EQ(a.steps[2].inter, 2u);
  EXPECT_EQ(a.steps[2].intra, 0u);
  EXPECT_EQ(a.steps[2].o_c, 1u);
}

TEST(TaskAllocator, ATieGoesToTheTiedRobotWithoutATask) {
  // t0 -> r0 (U 1); t1: O^c 1 for both; r1 has no task yet.
  Sets sets{{std::vector<AllocationObject>{}, std::vector<AllocationObject>{2}},
            {std::vector<AllocationObject>{1}, std::vector<AllocationObject>{3}}};
  const Allocation a = allocateTasks(problemOf(sets), seedStartingAt(2, 0));
  ASSERT_EQ(a.steps.size(), 2u);
  EXPECT_EQ(a.steps[0].robot, 0u);
  EXPECT_DOUBLE_EQ(a.steps[0].utility, 1.0);
  EXPECT_EQ(a.steps[1].robot, 1u);
  EXPECT_EQ(a.steps[1].tied, 2u);
  EXPECT_FALSE(a.steps[1].random_choice);
}

TEST(TaskAllocator, ATieAmongRobotsWithoutTasksIsASeededDraw) {
  Sets sets{{std::vector<AllocationObject>{1}}, {std::vector<AllocationObject>{2}}};
  std::set<std::size_t> chosen;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const Allocation a = allocateTasks(problemOf(sets), seed);
    ASSERT_EQ(a.steps.size(), 1u);
    EXPECT_TRUE(a.steps[0].random_choice);
    EXPECT_EQ(a.steps[0].tied, 2u);
    chosen.insert(a.steps[0].robot);
    // The same seed, the same choice.
    EXPECT_EQ(allocateTasks(problemOf(sets), seed).steps[0].robot, a.steps[0].robot);
  }
  EXPECT_EQ(chosen, (std::set<std::size_t>{0, 1}));
}

TEST(TaskAllocator, ATieAmongRobotsThatAllHaveTasksIsASeededDraw) {
  // t0 -> r0, t1 -> r1 (no ties: the other robot cannot do it); t2 ties between both.
  Sets sets{{std::vector<AllocationObject>{}, std::nullopt, std::vector<AllocationObject>{7}},
            {std::nullopt, std::vector<AllocationObject>{}, std::vector<AllocationObject>{8}}};
  std::set<std::size_t> chosen;
  for (std::uint64_t seed = 1; seed <= 200 && chosen.size() < 2; ++seed) {
    const std::vector<std::size_t> order = allocationOrder(3, seed);
    if (order.front() != 0) continue;
    const Allocation a = allocateTasks(problemOf(sets), seed);
    ASSERT_EQ(a.steps.size(), 3u);
    EXPECT_TRUE(a.steps[2].random_choice);
    EXPECT_EQ(a.steps[2].tied, 2u);
    chosen.insert(a.steps[2].robot);
  }
  EXPECT_EQ(chosen, (std::set<std::size_t>{0, 1}));
}

TEST(TaskAllocator, ARobotThatCannotDoATaskIsNeverAllottedIt) {
  Sets sets{{std::nullopt, std::vector<AllocationObject>{1, 2, 3}},
            {std::vector<AllocationObject>{1, 2, 3, 4}, std::nullopt}};
  const Allocation a = allocateTasks(problemOf(sets), 5);
  EXPECT_EQ(a.robot_of_task, (std::vector<std::optional<std::size_t>>{1u, 0u}));
  Sets nobody{{std::nullopt}, {std::nullopt}};
  const Allocation b = allocateTasks(problemOf(nobody), 5);
  EXPECT_TRUE(b.steps.empty());
  EXPECT_EQ(b.unallocated, (std::vector<std::size_t>{0}));
  EXPECT_FALSE(b.robot_of_task[0]);
  EXPECT_DOUBLE_EQ(b.combined_utility, 0.0);
}

TEST(TaskAllocator, TheOrderIsASeededRotation) {
  std::set<std::size_t> firsts;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const std::vector<std::size_t> order = allocationOrder(5, seed);
    ASSERT_EQ(order.size(), 5u);
    for (std::size_t k = 1; k < 5; ++k) EXPECT_EQ(order[k], (order[0] + k) % 5);
    firsts.insert(order[0]);
  }
  EXPECT_EQ(firsts.size(), 5u);
  // allocateTasks takes the tasks in that order.
  const Allocation a = allocateTasks(problemOf(workedExample()), 11);
  const std::vector<std::size_t> order = allocationOrder(3, 11);
  ASSERT_EQ(a.steps.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(a.steps[k].task, order[k]);
}

TEST(TaskAllocator, RejectsMisshapenProblems) {
  AllocationProblem p = problemOf(workedExample());
  p.robots = 3;
  EXPECT_THROW(allocateTasks(p, 1), std::invalid_argument);
  p = problemOf(workedExample());
  p.obstacles[1].pop_back();
  EXPECT_THROW(allocateTasks(p, 1), std::invalid_argument);
}

TEST(TaskDecomposition, SharedObjectsBecomeOneSubTaskOfTheFirstTask) {
  const Sets sets = workedExample();
  const Allocation a = allocateTasks(problemOf(sets), seedStartingAt(3, 0));
  const TaskDecomposition d = decomposeTasks(a, sets);
  ASSERT_EQ(d.by_robot.size(), 2u);
  // r1: t0 = {4, 5}; r0: t1 = {4,6,7,8} less 4 (t0's), t2 = {6,4,13} less 6 and 4.
  ASSERT_EQ(d.by_robot[1].size(), 1u);
  EXPECT_EQ(d.by_robot[1][0].task, 0u);
  EXPECT_EQ(d.by_robot[1][0].subtasks, (std::vector<AllocationObject>{4, 5}));
  ASSERT_EQ(d.by_robot[0].size(), 2u);
  EXPECT_EQ(d.by_robot[0][0].task, 1u);
  EXPECT_EQ(d.by_robot[0][0].subtasks, (std::vector<AllocationObject>{6, 7, 8}));
  EXPECT_EQ(d.by_robot[0][1].task, 2u);
  EXPECT_EQ(d.by_robot[0][1].subtasks, (std::vector<AllocationObject>{13}));
  EXPECT_EQ(d.subtasks, 6u);
  // The system's sub-tasks are the O^c of the allocation when every set is as allocated.
  std::size_t o_c = 0;
  for (const AllocationStep& s : a.steps) o_c += s.o_c;
  EXPECT_EQ(d.subtasks, o_c);
}

}  // namespace
}  // namespace tamp::idan

#pragma once
// Multi-robot task allocation of TMP-IDAN (paper section 5.2.2), domain-independent: robots,
// tasks, and for every (robot, task) the set O_{r,t} of objects the robot would have to
// re-arrange to execute the task (obstacle identification, 5.2.1, is the domain's).
//
// Single-Task, Single-Robot, Time-extended Assignment (ST-SR-TA): tasks are taken one at a time
// in the paper's order (a seeded random first task, then the next ones, wrapping around), and
// each goes to the robot of maximum utility
//
//   U_{r,t} = 1 / (1 + O^c_{r,t}),  O^c_{r,t} = |O_{r,t}| - intra - inter,
//
// where intra counts the objects of O_{r,t} already in the obstacle sets of tasks allotted to r
// earlier (r removes them while executing those), and inter the remaining objects of O_{r,t}
// that are in the obstacle sets of tasks allotted to other robots earlier. Each shared object is
// subtracted once: the paper's sums over earlier tasks would subtract an object shared with two
// earlier tasks twice, making O^c negative (and U undefined at O^c = -1), which its text ("these
// objects may be ignored") does not mean. An object shared with an earlier task of r and of
// another robot counts as intra.
//
// Ties (equal maximum utility) go to the one tied robot that has no task yet; when none or
// several of the tied robots have no task, to a seeded random one of those without a task (or of
// all tied ones when every one has a task). The combined utility is the sum of the allotted
// tasks' utilities (the paper's objective with x_{r,t} = 1 for the allotted pairs).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace tamp::idan {

/// An object of the domain, as the obstacle sets name it.
using AllocationObject = std::uint32_t;

struct AllocationProblem {
  std::size_t robots = 0;
  std::size_t tasks = 0;
  /// obstacles[r][t]: O_{r,t}, in any order without repeats; nothing when robot r cannot
  /// execute task t at all (out of reach): it is never allotted t.
  std::vector<std::vector<std::optional<std::vector<AllocationObject>>>> obstacles;
};

/// One allotted task, with every term of its utility for the robot that got it.
struct AllocationStep {
  std::size_t task = 0;
  std::size_t robot = 0;
  std::size_t obstacles = 0;   ///< |O_{r,t}|
  std::size_t intra = 0;       ///< intra-robot double counting
  std::size_t inter = 0;       ///< inter-robot double counting
  std::size_t o_c = 0;         ///< O^c = obstacles - intra - inter
  double utility = 0.0;        ///< 1 / (1 + O^c)
  std::size_t tied = 1;        ///< robots that had this maximum utility
  bool random_choice = false;  ///< the tie was broken by the seeded draw
};

struct Allocation {
  /// The allotted tasks in allocation order.
  std::vector<AllocationStep> steps;
  /// robot_of_task[t]: the robot allotted t; nothing when no robot can execute t.
  std::vector<std::optional<std::size_t>> robot_of_task;
  /// tasks_of_robot[r]: r's tasks in the order it executes them (allocation order).
  std::vector<std::vector<std::size_t>> tasks_of_robot;
  /// Tasks no robot can execute, in allocation order.
  std::vector<std::size_t> unallocated;
  double combined_utility = 0.0;
};

/// Allocates every task of `problem` (see the header comment); `seed` draws the first task and
/// breaks ties. Throws std::invalid_argument when `obstacles` does not have robots x tasks
/// entries, or there is no robot while there are tasks.
Allocation allocateTasks(const AllocationProblem& problem, std::uint64_t seed);

/// The order in which allocateTasks takes the tasks: a seeded random first, then the next ones
/// in index order, wrapping around.
std::vector<std::size_t> allocationOrder(std::size_t tasks, std::uint64_t seed);

}  // namespace tamp::idan

#pragma once
// Task decomposition of multi-robot TMP-IDAN (paper section 5.2.3): each allotted task becomes
// the pick-and-place sub-tasks that re-arrange the objects hindering it, then the task itself.
// The decomposition follows the allocation (task_allocator.h): robots execute their tasks in
// allocation order, and an object that several tasks need out of the way becomes one sub-task
// only, of the task allotted first (the double counting the utility already left out), so the
// system has the fewest sub-tasks the obstacle sets allow.

#include <cstddef>
#include <vector>

#include "tamp/idan/task_allocator.h"

namespace tamp::idan {

struct TaskDecomposition {
  struct Task {
    std::size_t task = 0;
    /// The objects this task re-arranges, in the order of its obstacle set.
    std::vector<AllocationObject> subtasks;
  };
  /// by_robot[r]: robot r's tasks in execution order with their sub-tasks.
  std::vector<std::vector<Task>> by_robot;
  std::size_t subtasks = 0;  ///< pick-and-place sub-tasks of the whole system
};

/// The decomposition of `allocation` over `obstacles` (indexed as AllocationProblem::obstacles:
/// the sets the allocation used, or the larger ones the domain's world requires, e.g. with the
/// blockers of blockers, each listing blockers before what they block). Unallocated tasks get no
/// entry. Throws std::invalid_argument when an allotted pair has no obstacle set.
TaskDecomposition decomposeTasks(
    const Allocation& allocation,
    const std::vector<std::vector<std::optional<std::vector<AllocationObject>>>>& obstacles);

}  // namespace tamp::idan

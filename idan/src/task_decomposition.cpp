#include "tamp/idan/task_decomposition.h"

#include <stdexcept>
#include <string>

namespace tamp::idan {

TaskDecomposition decomposeTasks(
    const Allocation& allocation,
    const std::vector<std::vector<std::optional<std::vector<AllocationObject>>>>& obstacles) {
  TaskDecomposition d;
  d.by_robot.resize(allocation.tasks_of_robot.size());
  std::vector<bool> taken;  // objects already a sub-task of a task allotted earlier
  for (const AllocationStep& step : allocation.steps) {
    if (step.robot >= obstacles.size() || step.task >= obstacles[step.robot].size() ||
        !obstacles[step.robot][step.task])
      throw std::invalid_argument("task decomposition: robot " + std::to_string(step.robot) +
                                  " was allotted task " + std::to_string(step.task) +
                                  " but has no obstacle set for it");
    TaskDecomposition::Task task{step.task, {}};
    for (AllocationObject o : *obstacles[step.robot][step.task]) {
      if (o >= taken.size()) taken.resize(o + 1, false);
      if (taken[o]) continue;
      taken[o] = true;
      task.subtasks.push_back(o);
    }
    d.subtasks += task.subtasks.size();
    d.by_robot[step.robot].push_back(std::move(task));
  }
  return d;
}

}  // namespace tamp::idan

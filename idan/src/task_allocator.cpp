#include "tamp/idan/task_allocator.h"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

namespace tamp::idan {
namespace {

// mt19937_64 is fully specified by the standard, the distributions are not: draws are mapped by
// hand so that allocations are identical across standard libraries.
std::size_t draw(std::mt19937_64& g, std::size_t n) {
  return static_cast<std::size_t>(g() % n);
}

std::size_t countIn(const std::vector<AllocationObject>& objects, const std::vector<bool>& marked) {
  std::size_t n = 0;
  for (AllocationObject o : objects)
    if (o < marked.size() && marked[o]) ++n;
  return n;
}

void mark(std::vector<bool>& marked, const std::vector<AllocationObject>& objects) {
  for (AllocationObject o : objects) {
    if (o >= marked.size()) marked.resize(o + 1, false);
    marked[o] = true;
  }
}

}  // namespace

std::vector<std::size_t> allocationOrder(std::size_t tasks, std::uint64_t seed) {
  std::vector<std::size_t> order;
  if (tasks == 0) return order;
  std::mt19937_64 g(seed);
  const std::size_t first = draw(g, tasks);
  for (std::size_t k = 0; k < tasks; ++k) order.push_back((first + k) % tasks);
  return order;
}

Allocation allocateTasks(const AllocationProblem& problem, std::uint64_t seed) {
  if (problem.obstacles.size() != problem.robots)
    throw std::invalid_argument("task allocation: " + std::to_string(problem.obstacles.size()) +
                                " rows of obstacle sets, expected one per robot (" +
                                std::to_string(problem.robots) + ")");
  for (const auto& row : problem.obstacles)
    if (row.size() != problem.tasks)
      throw std::invalid_argument("task allocation: a robot has " + std::to_string(row.size()) +
                                  " obstacle sets, expected one per task (" +
                                  std::to_string(problem.tasks) + ")");
  if (problem.robots == 0 && problem.tasks > 0)
    throw std::invalid_argument("task allocation: tasks but no robot");

  Allocation a;
  a.robot_of_task.assign(problem.tasks, std::nullopt);
  a.tasks_of_robot.assign(problem.robots, {});
  // covered[r][o]: o is in the obstacle set of a task allotted to r so far.
  std::vector<std::vector<bool>> covered(problem.robots);
  std::mt19937_64 g(seed);
  // The first draw of `g` is the first task, as allocationOrder() makes it.
  const std::size_t first = problem.tasks ? draw(g, problem.tasks) : 0;

  std::vector<std::size_t> best;
  for (std::size_t k = 0; k < problem.tasks; ++k) {
    const std::size_t t = (first + k) % problem.tasks;
    std::vector<AllocationStep> candidates(problem.robots);
    best.clear();
    for (std::size_t r = 0; r < problem.robots; ++r) {
      const auto& set = problem.obstacles[r][t];
      if (!set) continue;
      AllocationStep& s = candidates[r];
      s.task = t;
      s.robot = r;
      s.obstacles = set->size();
      const std::vector<bool>& own = covered[r];
      s.intra = countIn(*set, own);
      // Other robots' earlier tasks, for the objects that are not intra already.
      std::vector<bool> others;
      for (std::size_t q = 0; q < problem.robots; ++q)
        if (q != r)
          for (std::size_t o = 0; o < covered[q].size(); ++o)
            if (covered[q][o] && !(o < own.size() && own[o])) {
              if (o >= others.size()) others.resize(o + 1, false);
              others[o] = true;
            }
      s.inter = countIn(*set, others);
      s.o_c = s.obstacles - s.intra - s.inter;
      s.utility = 1.0 / (1.0 + static_cast<double>(s.o_c));
      if (best.empty() || s.o_c < candidates[best.front()].o_c)
        best.assign(1, r);
      else if (s.o_c == candidates[best.front()].o_c)
        best.push_back(r);
    }
    if (best.empty()) {
      a.unallocated.push_back(t);
      continue;
    }
    std::vector<std::size_t> idle;
    for (std::size_t r : best)
      if (a.tasks_of_robot[r].empty()) idle.push_back(r);
    const std::vector<std::size_t>& pool = idle.empty() ? best : idle;
    const bool random = pool.size() > 1;
    const std::size_t robot = random ? pool[draw(g, pool.size())] : pool.front();
    AllocationStep step = candidates[robot];
    step.tied = best.size();
    step.random_choice = random;
    a.steps.push_back(step);
    a.robot_of_task[t] = robot;
    a.tasks_of_robot[robot].push_back(t);
    a.combined_utility += step.utility;
    mark(covered[robot], *problem.obstacles[robot][t]);
  }
  return a;
}

}  // namespace tamp::idan

#include "tamp/pddl/ground_task.h"

#include <mutex>

#include "tamp/pddl/mutex_groups.h"

namespace tamp::pddl {

struct GroundTask::MutexGroupCache {
  std::once_flag found;
  std::vector<MutexGroup> groups;
};

GroundTask::GroundTask(std::vector<std::string> atom_names, std::vector<Operator> operators,
                       std::vector<int> initial, std::vector<int> goal,
                       std::vector<int> negative_goal, bool goal_reachable, bool unit_cost,
                       GroundingStats stats, std::vector<std::string> schema_names,
                       std::vector<std::string> object_names)
    : atom_names_(std::move(atom_names)),
      operators_(std::move(operators)),
      schema_names_(std::move(schema_names)),
      object_names_(std::move(object_names)),
      initial_(std::move(initial)),
      goal_(std::move(goal)),
      negative_goal_(std::move(negative_goal)),
      goal_reachable_(goal_reachable),
      unit_cost_(unit_cost),
      stats_(stats),
      mutex_groups_(std::make_shared<MutexGroupCache>()) {
  has_negative_ = !negative_goal_.empty();
  for (const Operator& o : operators_) {
    if (!o.conditional.empty()) has_conditional_ = true;
    if (!o.negative_precondition.empty()) has_negative_ = true;
    for (const ConditionalEffect& e : o.conditional)
      if (!e.negative_condition.empty()) has_negative_ = true;
  }
}

int GroundTask::findAtom(const std::string& name) const {
  for (int i = 0; i < numAtoms(); ++i)
    if (atom_names_[i] == name) return i;
  return -1;
}

int GroundTask::findOperator(const std::string& name) const {
  for (int i = 0; i < numOperators(); ++i)
    if (operators_[i].name == name) return i;
  return -1;
}

const std::vector<MutexGroup>& GroundTask::mutexGroups() const {
  std::call_once(mutex_groups_->found, [&] { mutex_groups_->groups = findMutexGroups(*this); });
  return mutex_groups_->groups;
}

}  // namespace tamp::pddl

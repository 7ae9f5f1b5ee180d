#include "tamp/pddl/reachable_states.h"

#include <vector>

#include "tamp/pddl/state_registry.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {

std::optional<std::int64_t> countReachableStates(const GroundTask& task, std::int64_t limit) {
  StateRegistry registry(task);
  const SuccessorGenerator successors(task);
  std::vector<PackedWord> parent(registry.wordsPerState()), child(registry.wordsPerState());
  registry.insertInitial(parent.data());
  if (registry.size() > limit) return std::nullopt;
  std::vector<int> applicable;
  // Registry ids are dense and given in insertion order: walking them in order is a
  // breadth-first enumeration with the registry as its queue.
  for (int id = 0; id < registry.size(); ++id) {
    registry.unpack(id, parent.data());
    successors.applicable(parent.data(), applicable);
    for (int op : applicable) {
      successors.apply(op, parent.data(), child.data());
      if (registry.insert(child.data()).second && registry.size() > limit) return std::nullopt;
    }
  }
  return registry.size();
}

}  // namespace tamp::pddl

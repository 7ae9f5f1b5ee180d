#pragma once
// The size of a ground task's reachable state space: every state reachable from the initial state
// by applying operators wherever applicable (goal states are expanded too), found by exhaustive
// blind enumeration over the packed state registry. The paper states PDDL's cost as n log n in
// the number of states; this is n for the tasks small enough to enumerate (`tamp run
// --count-states`).
#include <cstdint>
#include <optional>

#include "tamp/pddl/ground_task.h"

namespace tamp::pddl {

/// The number of reachable states of `task`, or nothing when there are more than `limit` (the
/// enumeration stops as soon as it registers state limit + 1).
std::optional<std::int64_t> countReachableStates(const GroundTask& task, std::int64_t limit);

}  // namespace tamp::pddl

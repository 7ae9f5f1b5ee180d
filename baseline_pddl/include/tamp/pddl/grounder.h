#pragma once
// Grounding by relaxed reachability (the role of Fast Downward's translator): starting from the
// initial facts, action schemas are instantiated only with bindings whose positive preconditions
// are reachable when deletes are ignored, until a fixpoint. Predicates that no action changes are
// static: their atoms are checked here and compiled out of the ground task. Equalities are
// decided here too. Negative preconditions on atoms that can never become true are dropped.
#include <optional>

#include "tamp/pddl/ast.h"
#include "tamp/pddl/ground_task.h"

namespace tamp::pddl {

/// Throws PddlError if an action cost refers to a function value the problem does not define.
GroundTask ground(const Domain& domain, const Problem& problem);

/// The same within a time limit (seconds, <= 0: none); std::nullopt if it ran out, which the
/// caller reports as a time-out like a search that ran out.
std::optional<GroundTask> ground(const Domain& domain, const Problem& problem, double time_limit_s);

}  // namespace tamp::pddl

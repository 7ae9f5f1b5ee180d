#pragma once
// Grounding by relaxed reachability (the role of Fast Downward's translator): starting from the
// initial facts, action schemas are instantiated only with bindings whose positive preconditions
// are reachable when deletes are ignored, until a fixpoint. Predicates that no action changes are
// static: their atoms are checked here and compiled out of the ground task. Equalities are
// decided here too. Negative preconditions on atoms that can never become true are dropped.
#include <optional>

#include "tamp/pddl/ast.h"
#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/resource_limits.h"

namespace tamp::pddl {

/// How the relaxed-reachability fixpoint is evaluated; both give the same ground task, operators
/// in the same order. Semi-naive (as Fast Downward's translator evaluates its Datalog program,
/// Helmert 2009): on each pass a schema is matched only with bindings that use a fact reached
/// since its previous pass. Naive: every pass matches every schema against all reached facts
/// (quadratic in the passes on large tasks); kept as the reference the tests compare against.
enum class FixpointEvaluation { kSemiNaive, kNaive };

/// Throws PddlError if an action cost refers to a function value the problem does not define.
GroundTask ground(const Domain& domain, const Problem& problem,
                  FixpointEvaluation evaluation = FixpointEvaluation::kSemiNaive);

enum class GroundingStatus { kGrounded, kTimeout, kMemoryLimit };

struct GroundingResult {
  GroundingStatus status = GroundingStatus::kGrounded;
  std::optional<GroundTask> task;  ///< set iff status == kGrounded
};

/// The same within limits (time from this call; resident memory, checked as grounding proceeds;
/// std::bad_alloc also counts as the memory limit). A limit ends grounding with a status, which
/// the caller reports like a search that ran out.
GroundingResult ground(const Domain& domain, const Problem& problem, const ResourceLimits& limits);

}  // namespace tamp::pddl

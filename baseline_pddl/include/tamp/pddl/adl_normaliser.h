#pragma once
// ADL conditions compiled into the STRIPS + conditional-effects core the grounder handles, the way
// Fast Downward's translator normalises a task (Helmert 2009, "Concise finite-domain
// representations for PDDL planning tasks", section 5):
//   1. `imply` and `not` over compound formulas are pushed down to literals (negation normal
//      form; `not forall` becomes `exists not` and vice versa);
//   2. `forall` conditions are expanded over the problem's objects of the quantified types (a
//      conjunction of instances; quantifiers inside get fresh variables per instance);
//   3. the result is put in disjunctive normal form, `exists` moving out to its disjunct;
//   4. an action whose precondition has several disjuncts becomes one schema per disjunct, all
//      named like the original; a disjunct's existential variables become extra parameters that
//      are bound when grounding but are not part of the operator's name (FD's "external"
//      parameters), so plans read as the domain's actions;
//   5. a `when` condition with several disjuncts becomes one conditional effect per disjunct; its
//      existential variables become the effect's universally quantified ones (exists x: c(x) ->
//      e equals forall x: c(x) -> e when e does not mention x);
//   6. a goal that is not a conjunction (several disjuncts or an existential) becomes an
//      auxiliary zero-cost action per disjunct that achieves a new atom, which is then the goal.
//      Plans end with that action, `(@reach-goal ...)`; printers drop it (isAuxiliaryOperator).
// ground() calls this itself when the parser kept an ADL condition, so callers see no difference.
#include <string>

#include "tamp/pddl/ast.h"

namespace tamp::pddl {

/// True when `domain` or `problem` holds an ADL condition tree that grounding must normalise.
bool needsAdlNormalisation(const Domain& domain, const Problem& problem);

struct NormalisedTask {
  Domain domain;
  Problem problem;
};

/// The equivalent task without ADL condition trees. Throws PddlError naming the action or the
/// goal when the disjunctive normal form of one condition would exceed kMaxDisjuncts disjuncts,
/// or kMaxExpandedLiterals literals (after expanding universal conditions, or in all its
/// disjuncts together).
NormalisedTask normaliseAdl(const Domain& domain, const Problem& problem);

inline constexpr std::size_t kMaxDisjuncts = 4096;
inline constexpr std::size_t kMaxExpandedLiterals = std::size_t{1} << 20;

/// True for the ground operators normalisation adds (the goal action), which a printed plan omits.
bool isAuxiliaryOperator(const std::string& operator_name);

}  // namespace tamp::pddl

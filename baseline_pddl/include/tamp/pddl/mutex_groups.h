#pragma once
// Mutex groups of a ground task: sets of atoms of which at most one (or exactly one) is true in
// every reachable state. They let the StatePacker store a group as one small integer, as Fast
// Downward's finite-domain variables do.
//
// A simple form of Fast Downward's invariant synthesis (Helmert 2009, "Concise finite-domain
// representations for PDDL planning tasks", section 5), run on the ground task. A candidate is a
// pattern of parts (predicate, argument positions of the invariant's parameters), each part
// leaving at most one argument counted, e.g. {(on ?d *)} or {(on * ?p), (clear ?p)}; its instances
// are the ground groups of one parameter binding. Every instance is verified separately and
// kept only if it is an inductive invariant: the initial state has at most one of its atoms, and
// every operator (and conditional effect) that adds one of them, when applicable in a state with
// at most one, also deletes the one it requires. An instance that fails proposes larger patterns
// (FD's refinement): the failing operator's deleted preconditions become new parts.
// Exactly-one groups (init has one atom; an operator deleting the true one adds another) need no
// "none" value.
#include <optional>
#include <vector>

#include "tamp/pddl/ground_task.h"

namespace tamp::pddl {

struct MutexGroup {
  std::vector<int> atoms;    ///< sorted atom ids
  bool exactly_one = false;  ///< one of the atoms is true in every reachable state
  int pattern = 0;           ///< which candidate pattern it is an instance of (a "family")
};

/// Verified groups of two or more atoms, possibly overlapping, in a deterministic order.
std::vector<MutexGroup> findMutexGroups(const GroundTask& task);

/// The verification alone: true iff `atoms` passes the inductive at-most-one check.
bool isInductiveAtMostOne(const GroundTask& task, const std::vector<int>& atoms);
/// True iff `atoms` passes the at-most-one check and the exactly-one check.
bool isInductiveExactlyOne(const GroundTask& task, const std::vector<int>& atoms);

}  // namespace tamp::pddl

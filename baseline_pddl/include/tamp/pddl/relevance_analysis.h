#pragma once
// Relevance analysis on a ground task (the role of Fast Downward's translator keeping only the
// variables the goal depends on through the causal graph, `filter_unimportant_vars`), run after
// grounding: an atom is relevant if the goal mentions it, or a relevant operator's precondition,
// or the condition of a conditional effect on a relevant atom; an operator is relevant if it adds
// or deletes a relevant atom (conditional effects included). Everything else is dropped: atoms
// nothing reads (in the clutter encodings `grasped`, `pushed`, `stored` when no goal asks for
// them), effects on them, and operators left without a relevant effect.
//
// Exact: a plan of the reduced task is a plan of the original with the same cost (the dropped
// atoms are read by no kept operator nor the goal), and removing an operator without relevant
// effects from a plan of the original leaves a plan (it changes no relevant atom). Works per atom,
// which is at least as fine as Fast Downward's per variable. Atoms and operators keep their
// relative order, so successor order and tie-breaking are as before on what remains.
#include "tamp/pddl/ground_task.h"

namespace tamp::pddl {

/// The task without irrelevant atoms and operators; stats() counts what was dropped.
GroundTask removeIrrelevant(const GroundTask& task);

}  // namespace tamp::pddl

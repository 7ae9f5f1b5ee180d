#pragma once
// Finds the operators applicable in a packed state and applies them. Each operator is indexed
// under one of its positive preconditions, so only operators whose key atom is true are tested;
// operators without precondition come first, then by key atom in increasing order and by id, which
// makes the successor order (and so every tie-break downstream) deterministic.
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/packed_state.h"

namespace tamp::pddl {

class SuccessorGenerator {
 public:
  explicit SuccessorGenerator(const GroundTask& task);

  /// Appends the ids of all operators applicable in `state` to `out` (which is cleared first).
  void applicable(const PackedWord* state, std::vector<int>& out) const;
  /// Writes the successor of `state` under operator `op` into `child` (same word count).
  void apply(int op, const PackedWord* state, PackedWord* child) const;
  bool isGoal(const PackedWord* state) const;
  int words() const { return words_; }

 private:
  bool preconditionHolds(const Operator& op, const PackedWord* state) const;

  const GroundTask& task_;
  int words_;
  std::vector<std::vector<int>> by_key_atom_;
  std::vector<int> without_precondition_;
};

}  // namespace tamp::pddl

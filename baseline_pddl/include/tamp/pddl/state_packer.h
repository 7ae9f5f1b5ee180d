#pragma once
// Compact storage of states (the role of Fast Downward's finite-domain variables and its
// int_packer): atoms that can never be true together form one variable whose value (0 = none,
// i = the i-th atom) takes ceil(log2(k + 1)) bits instead of k bits; other atoms take one bit.
// Variables are packed into 32-bit words without straddling a word boundary.
//
// The groups are found on the ground task by an inductive "at most one" check (a simple form of
// invariant synthesis): candidates are the atoms of one predicate that agree on all arguments but
// one; a candidate is kept if the initial state has at most one of its atoms and every operator
// (and conditional effect) that adds one of them deletes, under the same condition, the one its
// precondition requires. Search and heuristics never see this form: they work on the one bit per
// atom form (packed_state.h), the registry packs on insert and unpacks on demand.
#include <string>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/packed_state.h"

namespace tamp::pddl {

class StatePacker {
 public:
  explicit StatePacker(const GroundTask& task);

  int packedWords() const { return packed_words_; }
  int unpackedWords() const { return unpacked_words_; }
  int numVariables() const { return static_cast<int>(variables_.size()); }
  /// Atoms in multi-atom (mutex) variables; the rest take one bit each.
  int atomsInGroups() const { return atoms_in_groups_; }
  void pack(const PackedWord* unpacked, PackedWord* packed) const;
  void unpack(const PackedWord* packed, PackedWord* unpacked) const;

 private:
  struct Variable {
    std::vector<int> atoms;
    int bits = 1;
    int word = 0;
    int shift = 0;
  };
  void findGroups(const GroundTask& task);
  void layOut();

  std::vector<Variable> variables_;
  std::vector<int> var_of_atom_;
  std::vector<int> value_of_atom_;  ///< 1-based index in its variable
  int packed_words_ = 1;
  int unpacked_words_ = 1;
  int atoms_in_groups_ = 0;
};

}  // namespace tamp::pddl

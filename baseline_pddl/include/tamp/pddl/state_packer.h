#pragma once
// Compact storage of states (the role of Fast Downward's finite-domain variables and its
// int_packer): the atoms of a mutex group (mutex_groups.h) form one variable whose value
// (0 = none, i = the i-th atom) takes ceil(log2(k + 1)) bits instead of k bits, or
// ceil(log2(k)) bits for an exactly-one group (no "none" value); other atoms take one bit.
// Variables are packed into 32-bit words without straddling a word boundary.
//
// Groups overlap (the disc under which another lies, the disc on which it lies), so a cover is
// chosen greedily as in Fast Downward's translator (largest uncovered group first), once plain
// and once per pattern family preferred first; the cover with the fewest words, then bits, wins.
// Packing is exact on reachable states (the groups are invariants there). Search and heuristics
// never see this form: they work on the one bit per atom form (packed_state.h); the registry
// packs on insert and unpacks on demand.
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
  /// Bits of all variables (without the padding at word ends).
  int packedBits() const { return packed_bits_; }
  /// The atoms of each multi-atom variable, for tests and statistics.
  std::vector<std::vector<int>> groups() const;
  void pack(const PackedWord* unpacked, PackedWord* packed) const;
  void unpack(const PackedWord* packed, PackedWord* unpacked) const;

 private:
  struct Variable {
    std::vector<int> atoms;
    int bits = 1;
    bool exactly_one = false;  ///< value i is atoms[i]; otherwise 0 = none, i = atoms[i - 1]
    int word = 0;
    int shift = 0;
  };
  void chooseVariables(const GroundTask& task);
  /// Assigns words and shifts; returns the number of words.
  static int layOut(std::vector<Variable>& variables);

  std::vector<Variable> variables_;
  std::vector<int> var_of_atom_;
  std::vector<int> value_of_atom_;  ///< 1-based index in its variable
  int packed_words_ = 1;
  int unpacked_words_ = 1;
  int atoms_in_groups_ = 0;
  int packed_bits_ = 0;
};

}  // namespace tamp::pddl

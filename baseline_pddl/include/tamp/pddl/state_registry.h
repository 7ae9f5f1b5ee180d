#pragma once
// The state registry (after Fast Downward's `state_registry.h`): every state reached by a search
// is stored exactly once, compactly packed (state_packer.h: mutex groups as small integers) in one
// contiguous array, and is named by a dense integer id 0, 1, 2... in registration order.
// Duplicate detection is an open-addressing hash table of ids keyed on the packed words. Data
// about a state (g, parent, open/closed) lives in side arrays indexed by id in the search, never
// in node objects. Callers hand states in and get them back in the one-bit-per-atom form.
#include <cstddef>
#include <utility>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/packed_state.h"
#include "tamp/pddl/state_packer.h"

namespace tamp::pddl {

class StateRegistry {
 public:
  explicit StateRegistry(const GroundTask& task);

  /// Registers `state` (one bit per atom, wordsPerState() words); returns its id and whether it
  /// is new.
  std::pair<int, bool> insert(const PackedWord* state);
  /// Writes the initial state (one bit per atom) into `state` and registers it; returns its id.
  int insertInitial(PackedWord* state);
  /// Writes state `id` in the one-bit-per-atom form into `state` (wordsPerState() words).
  void unpack(int id, PackedWord* state) const { packer_.unpack(stored(id), state); }
  std::vector<PackedWord> unpacked(int id) const;
  int size() const { return size_; }
  /// Words of the one-bit-per-atom form that search and heuristics use.
  int wordsPerState() const { return packer_.unpackedWords(); }
  const StatePacker& packer() const { return packer_; }
  /// Bytes of one packed state (the figure Fast Downward reports as "bytes per state").
  std::size_t bytesPerState() const {
    return static_cast<std::size_t>(words_) * sizeof(PackedWord);
  }
  /// The same figure without mutex groups (one bit per atom), for comparison.
  std::size_t unpackedBytesPerState() const {
    return static_cast<std::size_t>(wordsPerState()) * sizeof(PackedWord);
  }
  /// Bytes currently allocated by the registry (states + hash table).
  std::size_t memoryBytes() const;

 private:
  const PackedWord* stored(int id) const { return &data_[static_cast<std::size_t>(id) * words_]; }
  std::size_t hash(const PackedWord* packed) const;
  bool equal(const PackedWord* a, const PackedWord* b) const;
  void grow();

  const GroundTask& task_;
  StatePacker packer_;
  int words_;  ///< packed words per state
  std::vector<PackedWord> scratch_;
  int size_ = 0;
  std::vector<PackedWord> data_;
  std::vector<int> slots_;  ///< -1 = empty; power-of-two size, load factor <= 1/2
};

}  // namespace tamp::pddl

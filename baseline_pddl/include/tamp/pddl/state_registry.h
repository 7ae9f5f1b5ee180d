#pragma once
// The state registry (after Fast Downward's `state_registry.h`): every state reached by a search
// is stored exactly once, bit-packed (packed_state.h) in one contiguous array, and is named by a
// dense integer id 0, 1, 2... in registration order. Duplicate detection is an open-addressing
// hash table of ids keyed on the packed words. Data about a state (g, parent, open/closed) lives
// in side arrays indexed by id in the search, never in node objects.
#include <cstddef>
#include <utility>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/packed_state.h"

namespace tamp::pddl {

class StateRegistry {
 public:
  explicit StateRegistry(const GroundTask& task);

  /// Registers the state in `packed` (wordsPerState() words); returns its id and whether it is new.
  std::pair<int, bool> insert(const PackedWord* packed);
  /// Registers the initial state of the task and returns its id.
  int insertInitial();
  const PackedWord* state(int id) const { return &data_[static_cast<std::size_t>(id) * words_]; }
  int size() const { return size_; }
  int wordsPerState() const { return words_; }
  /// Bytes of one packed state (the figure Fast Downward reports as "bytes per state").
  std::size_t bytesPerState() const { return static_cast<std::size_t>(words_) * sizeof(PackedWord); }
  /// Bytes currently allocated by the registry (states + hash table).
  std::size_t memoryBytes() const;

 private:
  std::size_t hash(const PackedWord* packed) const;
  bool equal(const PackedWord* a, const PackedWord* b) const;
  void grow();

  const GroundTask& task_;
  int words_;
  int size_ = 0;
  std::vector<PackedWord> data_;
  std::vector<int> slots_;  ///< -1 = empty; power-of-two size, load factor <= 1/2
};

}  // namespace tamp::pddl

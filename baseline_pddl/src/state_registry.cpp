#include "tamp/pddl/state_registry.h"

#include <algorithm>
#include <cstring>

namespace tamp::pddl {

StateRegistry::StateRegistry(const GroundTask& task)
    : task_(task),
      packer_(task),
      words_(packer_.packedWords()),
      scratch_(words_),
      slots_(1024, -1) {}

std::size_t StateRegistry::hash(const PackedWord* packed) const {
  // 64-bit multiply-xorshift mix per word: cheap and good enough on sparse bit patterns.
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < words_; ++i) {
    h ^= packed[i];
    h *= 0xbf58476d1ce4e5b9ull;
    h ^= h >> 31;
  }
  return static_cast<std::size_t>(h);
}

bool StateRegistry::equal(const PackedWord* a, const PackedWord* b) const {
  return std::memcmp(a, b, static_cast<std::size_t>(words_) * sizeof(PackedWord)) == 0;
}

void StateRegistry::grow() {
  std::vector<int> bigger(slots_.size() * 2, -1);
  const std::size_t mask = bigger.size() - 1;
  for (int id = 0; id < size_; ++id) {
    std::size_t s = hash(stored(id)) & mask;
    while (bigger[s] >= 0) s = (s + 1) & mask;
    bigger[s] = id;
  }
  slots_.swap(bigger);
}

std::pair<int, bool> StateRegistry::insert(const PackedWord* state) {
  packer_.pack(state, scratch_.data());
  const PackedWord* packed = scratch_.data();
  if (static_cast<std::size_t>(size_ + 1) * 2 > slots_.size()) grow();
  const std::size_t mask = slots_.size() - 1;
  std::size_t s = hash(packed) & mask;
  while (slots_[s] >= 0) {
    if (equal(stored(slots_[s]), packed)) return {slots_[s], false};
    s = (s + 1) & mask;
  }
  const int id = size_++;
  slots_[s] = id;
  data_.insert(data_.end(), packed, packed + words_);
  return {id, true};
}

int StateRegistry::insertInitial(PackedWord* state) {
  std::fill(state, state + wordsPerState(), 0);
  for (int a : task_.initial()) setAtom(state, a);
  return insert(state).first;
}

std::vector<PackedWord> StateRegistry::unpacked(int id) const {
  std::vector<PackedWord> s(wordsPerState());
  unpack(id, s.data());
  return s;
}

std::size_t StateRegistry::memoryBytes() const {
  return data_.capacity() * sizeof(PackedWord) + slots_.capacity() * sizeof(int);
}

}  // namespace tamp::pddl

#pragma once
// A state of the ground task packed one bit per fluent atom into 32-bit words. States live in the
// StateRegistry; everything else refers to them by integer id or reads them through these helpers.
#include <cstdint>

namespace tamp::pddl {

using PackedWord = std::uint32_t;
constexpr int kBitsPerWord = 32;

inline int wordsForAtoms(int num_atoms) {
  return (num_atoms + kBitsPerWord - 1) / kBitsPerWord;
}

inline bool testAtom(const PackedWord* state, int atom) {
  return (state[atom / kBitsPerWord] >> (atom % kBitsPerWord)) & 1u;
}
inline void setAtom(PackedWord* state, int atom) {
  state[atom / kBitsPerWord] |= PackedWord{1} << (atom % kBitsPerWord);
}
inline void clearAtom(PackedWord* state, int atom) {
  state[atom / kBitsPerWord] &= ~(PackedWord{1} << (atom % kBitsPerWord));
}

}  // namespace tamp::pddl

#include "tamp/pddl/successor_generator.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace tamp::pddl {

SuccessorGenerator::SuccessorGenerator(const GroundTask& task)
    : task_(task),
      words_(std::max(1, wordsForAtoms(task.numAtoms()))),
      by_key_atom_(task.numAtoms()) {
  // Key on the precondition atom that the fewest operators use: keeps the lists short. Among
  // those, prefer one false in the initial state: an operator is tested whenever its key is
  // true, and atoms true at the start (e.g. `blocking b o` of every blocker) tend to stay true,
  // where one value of a counter (`blocker-count o n`) is true at a time.
  std::vector<int> uses(task.numAtoms(), 0);
  for (const Operator& o : task.operators())
    for (int p : o.precondition) ++uses[p];
  std::vector<char> initially(task.numAtoms(), 0);
  for (int a : task.initial()) initially[a] = 1;
  for (int i = 0; i < task.numOperators(); ++i) {
    const Operator& o = task.op(i);
    if (o.precondition.empty()) {
      without_precondition_.push_back(i);
      continue;
    }
    const int key =
        *std::min_element(o.precondition.begin(), o.precondition.end(), [&](int a, int b) {
          return uses[a] != uses[b] ? uses[a] < uses[b] : initially[a] < initially[b];
        });
    by_key_atom_[key].push_back(i);
  }
}

bool SuccessorGenerator::preconditionHolds(const Operator& op, const PackedWord* state) const {
  for (int p : op.precondition)
    if (!testAtom(state, p)) return false;
  for (int p : op.negative_precondition)
    if (testAtom(state, p)) return false;
  return true;
}

void SuccessorGenerator::applicable(const PackedWord* state, std::vector<int>& out) const {
  out.clear();
  for (int i : without_precondition_)
    if (preconditionHolds(task_.op(i), state)) out.push_back(i);
  for (int w = 0; w < words_; ++w) {
    for (PackedWord bits = state[w]; bits != 0; bits &= bits - 1) {
      const int atom = w * kBitsPerWord + std::countr_zero(bits);
      for (int i : by_key_atom_[atom])
        if (preconditionHolds(task_.op(i), state)) out.push_back(i);
    }
  }
}

void SuccessorGenerator::apply(int op_id, const PackedWord* state, PackedWord* child) const {
  const Operator& op = task_.op(op_id);
  std::memcpy(child, state, static_cast<std::size_t>(words_) * sizeof(PackedWord));
  for (int d : op.del) clearAtom(child, d);
  if (op.conditional.empty()) {
    for (int a : op.add) setAtom(child, a);
    return;
  }
  // Conditions are read from `state` (the state before the operator); deletes before adds.
  auto fires = [&](const ConditionalEffect& e) {
    for (int c : e.condition)
      if (!testAtom(state, c)) return false;
    for (int c : e.negative_condition)
      if (testAtom(state, c)) return false;
    return true;
  };
  for (const ConditionalEffect& e : op.conditional)
    if (!e.is_add && fires(e)) clearAtom(child, e.atom);
  for (int a : op.add) setAtom(child, a);
  for (const ConditionalEffect& e : op.conditional)
    if (e.is_add && fires(e)) setAtom(child, e.atom);
}

bool SuccessorGenerator::isGoal(const PackedWord* state) const {
  if (!task_.goalReachable()) return false;
  for (int g : task_.goal())
    if (!testAtom(state, g)) return false;
  for (int g : task_.negativeGoal())
    if (testAtom(state, g)) return false;
  return true;
}

}  // namespace tamp::pddl

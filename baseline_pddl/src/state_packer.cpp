#include "tamp/pddl/state_packer.h"

#include <algorithm>
#include <bit>
#include <queue>
#include <tuple>

#include "tamp/pddl/mutex_groups.h"

namespace tamp::pddl {

namespace {

struct Cover {
  std::vector<std::vector<int>> atoms;  ///< per chosen variable
  std::vector<char> exactly_one;
};

/// Greedy cover (Fast Downward's choose_groups): repeatedly the group with the most atoms not
/// yet covered, groups of family `preferred` first; a group that lost atoms is no longer
/// exactly-one. Lazy priority queue: a stale size is re-pushed.
Cover greedyCover(const std::vector<MutexGroup>& groups, int num_atoms, int preferred) {
  std::vector<char> covered(num_atoms, 0);
  using Entry = std::tuple<int, int, int>;  // (preferred, uncovered size, -index)
  std::priority_queue<Entry> queue;
  for (int g = 0; g < static_cast<int>(groups.size()); ++g)
    queue.emplace(groups[g].pattern == preferred, static_cast<int>(groups[g].atoms.size()), -g);
  Cover cover;
  while (!queue.empty()) {
    const auto [pref, size, neg] = queue.top();
    queue.pop();
    const MutexGroup& g = groups[-neg];
    std::vector<int> left;
    for (int a : g.atoms)
      if (!covered[a]) left.push_back(a);
    if (static_cast<int>(left.size()) < size) {
      if (left.size() >= 2) queue.emplace(pref, static_cast<int>(left.size()), neg);
      continue;
    }
    if (left.size() < 2) continue;
    for (int a : left) covered[a] = 1;
    cover.exactly_one.push_back(g.exactly_one && left.size() == g.atoms.size());
    cover.atoms.push_back(std::move(left));
  }
  return cover;
}

}  // namespace

StatePacker::StatePacker(const GroundTask& task)
    : var_of_atom_(task.numAtoms(), -1),
      value_of_atom_(task.numAtoms(), 0),
      unpacked_words_(std::max(1, wordsForAtoms(task.numAtoms()))) {
  chooseVariables(task);
}

void StatePacker::chooseVariables(const GroundTask& task) {
  const std::vector<MutexGroup>& groups = task.mutexGroups();
  std::vector<int> families{-1};  // -1: no family preferred
  for (const MutexGroup& g : groups)
    if (std::find(families.begin(), families.end(), g.pattern) == families.end())
      families.push_back(g.pattern);
  int best_words = 0, best_bits = 0;
  for (int family : families) {
    const Cover cover = greedyCover(groups, task.numAtoms(), family);
    std::vector<Variable> vars;
    std::vector<char> in_var(task.numAtoms(), 0);
    for (std::size_t i = 0; i < cover.atoms.size(); ++i) {
      Variable v;
      v.atoms = cover.atoms[i];
      v.exactly_one = cover.exactly_one[i];
      const auto k = v.atoms.size();
      v.bits = std::bit_width(v.exactly_one ? k - 1 : k);  // values 0..k-1 or 0..k
      for (int a : v.atoms) in_var[a] = 1;
      vars.push_back(std::move(v));
    }
    for (int a = 0; a < task.numAtoms(); ++a)
      if (!in_var[a]) vars.push_back({{a}, 1, false, 0, 0});
    int bits = 0;
    for (const Variable& v : vars) bits += v.bits;
    const int words = layOut(vars);
    if (family == -1 || std::tie(words, bits) < std::tie(best_words, best_bits)) {
      best_words = words;
      best_bits = bits;
      variables_ = std::move(vars);
    }
  }
  packed_words_ = best_words;
  packed_bits_ = best_bits;
  for (std::size_t v = 0; v < variables_.size(); ++v) {
    const Variable& var = variables_[v];
    if (var.atoms.size() > 1) atoms_in_groups_ += static_cast<int>(var.atoms.size());
    for (std::size_t i = 0; i < var.atoms.size(); ++i) {
      var_of_atom_[var.atoms[i]] = static_cast<int>(v);
      value_of_atom_[var.atoms[i]] = static_cast<int>(i) + (var.exactly_one ? 0 : 1);
    }
  }
}

int StatePacker::layOut(std::vector<Variable>& variables) {
  // First fit, widest fields first, so that no field straddles a word.
  std::vector<int> order(variables.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return variables[a].bits > variables[b].bits; });
  std::vector<int> used;
  for (int v : order) {
    Variable& var = variables[v];
    std::size_t w = 0;
    while (w < used.size() && used[w] + var.bits > kBitsPerWord) ++w;
    if (w == used.size()) used.push_back(0);
    var.word = static_cast<int>(w);
    var.shift = used[w];
    used[w] += var.bits;
  }
  return std::max<int>(1, static_cast<int>(used.size()));
}

std::vector<std::vector<int>> StatePacker::groups() const {
  std::vector<std::vector<int>> out;
  for (const Variable& v : variables_)
    if (v.atoms.size() > 1) out.push_back(v.atoms);
  return out;
}

void StatePacker::pack(const PackedWord* unpacked, PackedWord* packed) const {
  std::fill(packed, packed + packed_words_, 0);
  for (int w = 0; w < unpacked_words_; ++w)
    for (PackedWord bits = unpacked[w]; bits != 0; bits &= bits - 1) {
      const int atom = w * kBitsPerWord + std::countr_zero(bits);
      const Variable& v = variables_[var_of_atom_[atom]];
      if (v.bits == 0) continue;  // a one-atom exactly-one group: always true, nothing to store
      packed[v.word] |= static_cast<PackedWord>(value_of_atom_[atom]) << v.shift;
    }
}

void StatePacker::unpack(const PackedWord* packed, PackedWord* unpacked) const {
  std::fill(unpacked, unpacked + unpacked_words_, 0);
  for (const Variable& v : variables_) {
    const PackedWord value = v.bits == 0 ? 0
                                         : (packed[v.word] >> v.shift) &
                                               (PackedWord{0xffffffffu} >> (kBitsPerWord - v.bits));
    if (v.exactly_one)
      setAtom(unpacked, v.atoms[value]);
    else if (value != 0)
      setAtom(unpacked, v.atoms[value - 1]);
  }
}

}  // namespace tamp::pddl

#include "tamp/pddl/state_packer.h"

#include <algorithm>
#include <bit>
#include <map>
#include <sstream>

namespace tamp::pddl {

namespace {

std::vector<std::string> tokens(const std::string& atom_name) {
  std::string inner = atom_name.substr(1, atom_name.size() - 2);  // strip "(" and ")"
  std::istringstream in(inner);
  std::vector<std::string> t;
  for (std::string s; in >> s;) t.push_back(s);
  return t;
}

bool contains(const std::vector<int>& sorted, int x) { return std::binary_search(sorted.begin(), sorted.end(), x); }

bool subset(const std::vector<int>& a, const std::vector<int>& b_sorted) {
  return std::all_of(a.begin(), a.end(), [&](int x) { return contains(b_sorted, x); });
}

/// The inductive at-most-one check of `group` (marked in in_group) over all operators.
bool isAtMostOne(const GroundTask& task, const std::vector<char>& in_group) {
  int initially = 0;
  for (int a : task.initial()) initially += in_group[a];
  if (initially > 1) return false;
  for (const Operator& o : task.operators()) {
    std::vector<int> pre_in;
    for (int p : o.precondition)
      if (in_group[p]) pre_in.push_back(p);
    if (pre_in.size() > 1) continue;  // never applicable while the invariant holds
    std::vector<int> uncond_adds;
    for (int a : o.add)
      if (in_group[a]) uncond_adds.push_back(a);
    if (uncond_adds.size() > 1) return false;
    // The atom of the group an unconditional add replaces must be the required one, and deleted.
    auto consumed = [&](int p, int added, const std::vector<int>& condition) {
      if (p == added) return true;
      if (contains(o.del, p)) return true;
      for (const ConditionalEffect& d : o.conditional)
        if (!d.is_add && d.atom == p && d.negative_condition.empty() &&
            subset(d.condition, condition))
          return true;
      return false;
    };
    if (!uncond_adds.empty()) {
      if (pre_in.empty() || !consumed(pre_in[0], uncond_adds[0], {})) return false;
    }
    std::map<int, int> add_by_required;  // required atom -> added atom (conditional adds)
    for (const ConditionalEffect& e : o.conditional) {
      if (!e.is_add || !in_group[e.atom]) continue;
      if (!uncond_adds.empty() && uncond_adds[0] != e.atom) return false;
      std::vector<int> required = pre_in;
      for (int c : e.condition)
        if (in_group[c]) required.push_back(c);
      std::sort(required.begin(), required.end());
      required.erase(std::unique(required.begin(), required.end()), required.end());
      if (required.size() > 1) continue;  // never fires while the invariant holds
      if (required.empty()) return false;
      std::vector<int> condition = e.condition;
      if (!consumed(required[0], e.atom, condition)) return false;
      // Effects that require the same atom fire together: they must add the same atom.
      const auto [it, inserted] = add_by_required.emplace(required[0], e.atom);
      if (!inserted && it->second != e.atom) return false;
      if (!pre_in.empty() && required[0] == pre_in[0] && !uncond_adds.empty()) return false;
    }
    // Effects requiring different atoms are exclusive; one requiring the precondition's atom
    // fires whenever the operator does, so it cannot coexist with another requirement.
    if (!pre_in.empty() && add_by_required.count(pre_in[0]) && add_by_required.size() > 1) return false;
  }
  return true;
}

}  // namespace

StatePacker::StatePacker(const GroundTask& task)
    : var_of_atom_(task.numAtoms(), -1),
      value_of_atom_(task.numAtoms(), 0),
      unpacked_words_(std::max(1, wordsForAtoms(task.numAtoms()))) {
  findGroups(task);
  layOut();
}

void StatePacker::findGroups(const GroundTask& task) {
  // Candidates: (predicate, counted position, other arguments) -> atoms.
  std::map<std::string, std::vector<int>> candidates;
  for (int a = 0; a < task.numAtoms(); ++a) {
    const auto t = tokens(task.atomName(a));
    for (std::size_t pos = 1; pos < t.size(); ++pos) {
      std::string key = t[0] + "/" + std::to_string(pos);
      for (std::size_t i = 1; i < t.size(); ++i)
        if (i != pos) key += " " + t[i];
      candidates[key].push_back(a);
    }
  }
  std::vector<std::vector<int>> groups;
  std::vector<char> in_group(task.numAtoms(), 0);
  for (auto& [key, atoms] : candidates) {
    if (atoms.size() < 3) continue;  // a pair saves nothing (2 bits either way)
    for (int a : atoms) in_group[a] = 1;
    if (isAtMostOne(task, in_group)) groups.push_back(atoms);
    for (int a : atoms) in_group[a] = 0;
  }
  // Largest groups first; ties by first atom id: deterministic.
  std::stable_sort(groups.begin(), groups.end(), [](const auto& x, const auto& y) { return x.size() > y.size(); });
  for (const auto& g : groups) {
    if (std::any_of(g.begin(), g.end(), [&](int a) { return var_of_atom_[a] >= 0; })) continue;
    Variable v;
    v.atoms = g;
    v.bits = std::bit_width(g.size());  // values 0..k
    for (std::size_t i = 0; i < g.size(); ++i) {
      var_of_atom_[g[i]] = static_cast<int>(variables_.size());
      value_of_atom_[g[i]] = static_cast<int>(i) + 1;
    }
    atoms_in_groups_ += static_cast<int>(g.size());
    variables_.push_back(std::move(v));
  }
  for (int a = 0; a < task.numAtoms(); ++a)
    if (var_of_atom_[a] < 0) {
      var_of_atom_[a] = static_cast<int>(variables_.size());
      value_of_atom_[a] = 1;
      variables_.push_back({{a}, 1, 0, 0});
    }
}

void StatePacker::layOut() {
  // First fit, widest fields first, so that no field straddles a word.
  std::vector<int> order(variables_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return variables_[a].bits > variables_[b].bits; });
  std::vector<int> used;
  for (int v : order) {
    Variable& var = variables_[v];
    std::size_t w = 0;
    while (w < used.size() && used[w] + var.bits > kBitsPerWord) ++w;
    if (w == used.size()) used.push_back(0);
    var.word = static_cast<int>(w);
    var.shift = used[w];
    used[w] += var.bits;
  }
  packed_words_ = std::max<int>(1, static_cast<int>(used.size()));
}

void StatePacker::pack(const PackedWord* unpacked, PackedWord* packed) const {
  std::fill(packed, packed + packed_words_, 0);
  for (int w = 0; w < unpacked_words_; ++w)
    for (PackedWord bits = unpacked[w]; bits != 0; bits &= bits - 1) {
      const int atom = w * kBitsPerWord + std::countr_zero(bits);
      const Variable& v = variables_[var_of_atom_[atom]];
      packed[v.word] |= static_cast<PackedWord>(value_of_atom_[atom]) << v.shift;
    }
}

void StatePacker::unpack(const PackedWord* packed, PackedWord* unpacked) const {
  std::fill(unpacked, unpacked + unpacked_words_, 0);
  for (const Variable& v : variables_) {
    const PackedWord value = (packed[v.word] >> v.shift) & ((PackedWord{1} << v.bits) - 1);
    if (value != 0) setAtom(unpacked, v.atoms[value - 1]);
  }
}

}  // namespace tamp::pddl

#include "tamp/pddl/mutex_groups.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace tamp::pddl {
namespace {

bool contains(const std::vector<int>& sorted, int x) {
  return std::binary_search(sorted.begin(), sorted.end(), x);
}

bool subset(const std::vector<int>& a, const std::vector<int>& b_sorted) {
  return std::all_of(a.begin(), a.end(), [&](int x) { return contains(b_sorted, x); });
}

/// Where a candidate group fails the at-most-one check: the operator, and the group atoms it
/// may delete while adding one (the refinement's material).
struct Violation {
  int op = -1;
  std::vector<int> consumed;  ///< atoms outside the group the operator requires and deletes
};

/// Operators that add / delete each atom (unconditionally or in a conditional effect).
struct EffectIndex {
  std::vector<std::vector<int>> adders, deleters;
  explicit EffectIndex(const GroundTask& task)
      : adders(task.numAtoms()), deleters(task.numAtoms()) {
    for (int o = 0; o < task.numOperators(); ++o) {
      const Operator& op = task.op(o);
      for (int a : op.add) adders[a].push_back(o);
      for (int a : op.del) deleters[a].push_back(o);
      for (const ConditionalEffect& e : op.conditional)
        (e.is_add ? adders : deleters)[e.atom].push_back(o);
    }
  }
  /// Sorted, unique operators touching any atom of `atoms` in `lists`.
  static std::vector<int> operatorsOf(const std::vector<std::vector<int>>& lists,
                                      const std::vector<int>& atoms) {
    std::vector<int> ops;
    for (int a : atoms) ops.insert(ops.end(), lists[a].begin(), lists[a].end());
    std::sort(ops.begin(), ops.end());
    ops.erase(std::unique(ops.begin(), ops.end()), ops.end());
    return ops;
  }
};

/// Atoms the operator requires and deletes (unconditionally, or in an effect that requires them).
std::vector<int> consumedAtoms(const Operator& o) {
  std::vector<int> out;
  for (int p : o.precondition)
    if (contains(o.del, p)) out.push_back(p);
  for (const ConditionalEffect& d : o.conditional)
    if (!d.is_add && (contains(d.condition, d.atom) || contains(o.precondition, d.atom)))
      out.push_back(d.atom);
  return out;
}

/// The inductive step for one operator: applied in a state with at most one atom of the group
/// true, it leaves at most one true. False if it cannot be shown.
bool keepsAtMostOne(const Operator& o, const std::vector<char>& in_group) {
  std::vector<int> pre_in;
  for (int p : o.precondition)
    if (in_group[p]) pre_in.push_back(p);
  if (pre_in.size() > 1) return true;  // never applicable while the invariant holds
  std::vector<int> uncond_adds;
  for (int a : o.add)
    if (in_group[a]) uncond_adds.push_back(a);
  if (uncond_adds.size() > 1) return false;
  // The group atom an add replaces must be the required one, and be deleted (or be the added one).
  auto consumed = [&](int p, int added, const std::vector<int>& condition) {
    if (p == added) return true;
    if (contains(o.del, p)) return true;
    for (const ConditionalEffect& d : o.conditional)
      if (!d.is_add && d.atom == p && d.negative_condition.empty() &&
          subset(d.condition, condition))
        return true;
    return false;
  };
  if (!uncond_adds.empty() && (pre_in.empty() || !consumed(pre_in[0], uncond_adds[0], {})))
    return false;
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
    if (!consumed(required[0], e.atom, e.condition)) return false;
    // Effects that require the same atom fire together: they must add the same atom.
    const auto [it, inserted] = add_by_required.emplace(required[0], e.atom);
    if (!inserted && it->second != e.atom) return false;
    if (!pre_in.empty() && required[0] == pre_in[0] && !uncond_adds.empty()) return false;
  }
  // Effects requiring different atoms are exclusive; one requiring the precondition's atom fires
  // whenever the operator does, so it cannot coexist with another requirement.
  return pre_in.empty() || !add_by_required.count(pre_in[0]) || add_by_required.size() <= 1;
}

/// With at most one true: an operator that may delete the true atom of the group adds another.
bool keepsAtLeastOne(const Operator& o, const std::vector<char>& in_group) {
  for (int a : o.add)
    if (in_group[a]) return true;  // add wins over delete
  auto other_in = [&](const std::vector<int>& atoms, int p) {
    return std::any_of(atoms.begin(), atoms.end(), [&](int q) { return in_group[q] && q != p; });
  };
  for (int p : o.del)
    if (in_group[p] && !other_in(o.precondition, p) && !contains(o.negative_precondition, p))
      return false;
  for (const ConditionalEffect& d : o.conditional) {
    if (d.is_add || !in_group[d.atom]) continue;
    const int p = d.atom;
    if (other_in(o.precondition, p) || other_in(d.condition, p) ||
        contains(o.negative_precondition, p) || contains(d.negative_condition, p))
      continue;
    const bool replaced =
        std::any_of(o.conditional.begin(), o.conditional.end(), [&](const ConditionalEffect& e) {
          return e.is_add && in_group[e.atom] && subset(e.condition, d.condition) &&
                 subset(e.negative_condition, d.negative_condition);
        });
    if (!replaced) return false;
  }
  return true;
}

int countInitial(const GroundTask& task, const std::vector<char>& in_group) {
  int n = 0;
  for (int a : task.initial()) n += in_group[a];
  return n;
}

std::optional<Violation> atMostOneViolation(const GroundTask& task, const EffectIndex& index,
                                            const std::vector<int>& atoms,
                                            const std::vector<char>& in_group) {
  if (countInitial(task, in_group) > 1) return Violation{};
  for (int o : EffectIndex::operatorsOf(index.adders, atoms))
    if (!keepsAtMostOne(task.op(o), in_group)) return Violation{o, consumedAtoms(task.op(o))};
  return std::nullopt;
}

bool exactlyOne(const GroundTask& task, const EffectIndex& index, const std::vector<int>& atoms,
                const std::vector<char>& in_group) {
  if (countInitial(task, in_group) != 1) return false;
  for (int o : EffectIndex::operatorsOf(index.deleters, atoms))
    if (!keepsAtLeastOne(task.op(o), in_group)) return false;
  return true;
}

/// A part of a pattern: atoms of `predicate` whose arguments at `fixed` are the parameters.
struct Part {
  int predicate = 0;
  std::vector<int> fixed;
  auto operator<=>(const Part&) const = default;
};
using Pattern = std::vector<Part>;  ///< sorted, at most one part per predicate

struct AtomArgs {
  int predicate = 0;
  std::vector<int> args;  ///< interned object names
};

class Synthesis {
 public:
  explicit Synthesis(const GroundTask& task)
      : task_(task), index_(task), in_group_(task.numAtoms(), 0) {
    std::map<std::string, int> predicates, objects;
    for (int a = 0; a < task.numAtoms(); ++a) {
      const std::string& name = task.atomName(a);
      std::istringstream in(name.substr(1, name.size() - 2));  // strip "(" and ")"
      std::string s;
      in >> s;
      AtomArgs atom{predicates.emplace(s, static_cast<int>(predicates.size())).first->second, {}};
      while (in >> s)
        atom.args.push_back(objects.emplace(s, static_cast<int>(objects.size())).first->second);
      if (atom.predicate >= static_cast<int>(by_predicate_.size()))
        by_predicate_.resize(atom.predicate + 1);
      by_predicate_[atom.predicate].push_back(a);
      atoms_.push_back(std::move(atom));
    }
  }

  std::vector<MutexGroup> run() {
    // Seeds: every predicate with one counted argument, and with none (FD's initial candidates;
    // without a counted argument each atom starts as its own group, so that refinement can add
    // the atoms an operator trades it for, e.g. (stored ?o) with (holding * ?o)).
    for (int p = 0; p < static_cast<int>(by_predicate_.size()); ++p) {
      const int arity = static_cast<int>(atoms_[by_predicate_[p][0]].args.size());
      for (int counted = 0; counted <= arity; ++counted) {
        Part part{p, {}};
        for (int i = 0; i < arity; ++i)
          if (i != counted) part.fixed.push_back(i);
        enqueue({part});
      }
    }
    std::vector<MutexGroup> groups;
    std::set<std::vector<int>> kept;
    for (int pattern = 0; pattern < static_cast<int>(queue_.size()); ++pattern) {
      const Pattern candidate = queue_[pattern];  // copy: enqueue() may reallocate
      for (const auto& [key, atoms] : instances(candidate)) {
        for (int a : atoms) in_group_[a] = 1;
        const auto violation = atMostOneViolation(task_, index_, atoms, in_group_);
        if (!violation) {
          if (atoms.size() >= 2 && kept.insert(atoms).second)
            groups.push_back({atoms, exactlyOne(task_, index_, atoms, in_group_), pattern});
        } else if (violation->op >= 0) {
          refine(candidate, key, violation->consumed);
        }
        for (int a : atoms) in_group_[a] = 0;
      }
    }
    return groups;
  }

 private:
  // Bounds keep synthesis linear in the task: FD's invariants have a few parts too.
  static constexpr std::size_t kMaxPatterns = 256;
  static constexpr std::size_t kMaxParts = 4;

  void enqueue(Pattern pattern) {
    std::sort(pattern.begin(), pattern.end());
    if (queue_.size() < kMaxPatterns && seen_.insert(pattern).second)
      queue_.push_back(std::move(pattern));
  }

  /// Instances of a pattern by parameter binding; atoms sorted.
  std::map<std::vector<int>, std::vector<int>> instances(const Pattern& pattern) const {
    std::map<std::vector<int>, std::vector<int>> out;
    for (const Part& part : pattern)
      for (int a : by_predicate_[part.predicate]) {
        std::vector<int> key;
        for (int pos : part.fixed) key.push_back(atoms_[a].args[pos]);
        out[key].push_back(a);
      }
    for (auto& [key, atoms] : out) std::sort(atoms.begin(), atoms.end());
    return out;
  }

  /// New patterns: the failing instance plus a part for an atom the operator consumes, its
  /// parameters mapped to where that atom has the instance's binding (one argument left counted).
  void refine(const Pattern& pattern, const std::vector<int>& key,
              const std::vector<int>& consumed) {
    if (pattern.size() >= kMaxParts) return;
    for (int c : consumed) {
      const AtomArgs& atom = atoms_[c];
      if (std::any_of(pattern.begin(), pattern.end(),
                      [&](const Part& p) { return p.predicate == atom.predicate; }))
        continue;
      const int arity = static_cast<int>(atom.args.size());
      if (arity < static_cast<int>(key.size()) || arity > static_cast<int>(key.size()) + 1)
        continue;
      std::vector<int> fixed;
      std::vector<char> used(arity, 0);
      // Every injective assignment of the parameters to positions holding the bound objects.
      std::function<void(std::size_t)> assign = [&](std::size_t i) {
        if (i == key.size()) {
          Pattern bigger = pattern;
          bigger.push_back({atom.predicate, fixed});
          enqueue(std::move(bigger));
          return;
        }
        for (int pos = 0; pos < arity; ++pos)
          if (!used[pos] && atom.args[pos] == key[i]) {
            used[pos] = 1;
            fixed.push_back(pos);
            assign(i + 1);
            fixed.pop_back();
            used[pos] = 0;
          }
      };
      assign(0);
    }
  }

  const GroundTask& task_;
  EffectIndex index_;
  std::vector<char> in_group_;
  std::vector<AtomArgs> atoms_;
  std::vector<std::vector<int>> by_predicate_;
  std::vector<Pattern> queue_;
  std::set<Pattern> seen_;
};

std::vector<char> marked(const GroundTask& task, const std::vector<int>& atoms) {
  std::vector<char> in_group(task.numAtoms(), 0);
  for (int a : atoms) in_group[a] = 1;
  return in_group;
}

}  // namespace

std::vector<MutexGroup> findMutexGroups(const GroundTask& task) {
  return Synthesis(task).run();
}

bool isInductiveAtMostOne(const GroundTask& task, const std::vector<int>& atoms) {
  return !atMostOneViolation(task, EffectIndex(task), atoms, marked(task, atoms));
}

bool isInductiveExactlyOne(const GroundTask& task, const std::vector<int>& atoms) {
  const EffectIndex index(task);
  const std::vector<char> in_group = marked(task, atoms);
  return !atMostOneViolation(task, index, atoms, in_group) &&
         exactlyOne(task, index, atoms, in_group);
}

}  // namespace tamp::pddl

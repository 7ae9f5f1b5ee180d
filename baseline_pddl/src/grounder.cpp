#include "tamp/pddl/grounder.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory_resource>
#include <new>
#include <span>
#include <unordered_map>

#include "tamp/common/memory_usage.h"
#include "tamp/common/stopwatch.h"
#include "tamp/pddl/adl_normaliser.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {
namespace {

/// A ground fact as [predicate, arg0, arg1, ...]. Polymorphic so that the tables below keep
/// theirs in the grounder's arena; a temporary one uses the default heap.
using Fact = std::pmr::vector<int>;

struct FactHash {
  std::size_t operator()(const Fact& f) const {
    std::size_t h = 1469598103934665603ull;
    for (int v : f) h = (h ^ static_cast<std::size_t>(v)) * 1099511628211ull;
    return h;
  }
};

/// Thrown inside the grounder only, to unwind when a limit is reached; the public API turns it
/// into a GroundingStatus.
struct LimitReached {
  GroundingStatus status;
};

/// One schema's bindings, `width` parameters each, in one array: the fixpoint finds them again
/// on every pass, and one array keeps its capacity where a vector per binding would take new
/// memory from the arena each time.
struct BindingList {
  explicit BindingList(std::size_t parameters, std::pmr::memory_resource* arena)
      : width(parameters), values(arena) {}
  void clear() {
    count = 0;
    values.clear();
  }
  void add(const int* parameters) {
    values.insert(values.end(), parameters, parameters + width);
    ++count;
  }
  std::span<const int> operator[](std::size_t k) const {
    return {values.data() + k * width, width};
  }

  std::size_t width;
  std::size_t count = 0;
  std::pmr::vector<int> values;
};

/// What the grounder builds on the way: the initial and reached facts, their indices, the
/// bindings found, the atom ids. These are millions of small vectors and hash nodes on a large
/// problem; they come from one arena and are never destroyed one by one: the arena frees them
/// at once when the grounder goes. Freeing them one by one took 0.17 s on a 5,000-object
/// clutter problem, all of it after a time limit had been reached.
struct Tables {
  using FactMap = std::pmr::unordered_map<Fact, int, FactHash>;
  template <class T>
  using Vec = std::pmr::vector<T>;

  explicit Tables(std::pmr::memory_resource* arena)
      : init(arena),
        reached(arena),
        reached_by_predicate(arena),
        by_argument(arena),
        atom_ids(arena),
        bindings(arena) {}

  FactMap init;
  FactMap reached;
  /// reached_by_predicate[predicate][k]: the arguments of the k-th reached fact of it.
  Vec<Vec<Vec<int>>> reached_by_predicate;
  /// by_argument[predicate][position][object]: indices of the reached facts with that argument.
  Vec<Vec<Vec<Vec<int>>>> by_argument;
  FactMap atom_ids;
  /// bindings[schema]: the parameter bindings the fixpoint found reachable.
  Vec<BindingList> bindings;
};

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, const ResourceLimits& limits)
      : domain_(d), problem_(p), limits_(limits) {
    checkLimits();
    is_static_.assign(d.predicates.size(), true);
    for (const ActionSchema& a : d.actions)
      for (const EffectRule& r : a.effects) is_static_[r.effect.predicate] = false;
    objects_of_type_.resize(d.types.size());
    for (std::size_t o = 0; o < p.objects.size(); ++o)
      for (std::size_t t = 0; t < d.types.size(); ++t)
        if (d.isSubtype(p.object_types[o], static_cast<int>(t)))
          objects_of_type_[t].push_back(static_cast<int>(o));
    reached_by_predicate_.resize(d.predicates.size());
    by_argument_.resize(d.predicates.size());
    // Indexing a large initial state takes a good part of the grounding time: checked too.
    std::size_t indexed = 0;
    for (const GroundAtomSpec& a : p.init) {
      if ((++indexed & 4095) == 0) checkLimits();
      Fact f{a.predicate};
      f.insert(f.end(), a.objects.begin(), a.objects.end());
      init_.emplace(f, 0);
      addReached(f);
    }
  }

  GroundTask run() {
    GroundingStats stats;
    // Naive fixpoint: each pass re-instantiates every schema against the facts reached so far.
    // The last pass (no new fact) enumerates exactly the reachable bindings.
    auto& bindings = tables_.bindings;
    for (const ActionSchema& a : domain_.actions)
      bindings.emplace_back(static_cast<std::size_t>(a.num_parameters), &arena_);
    for (bool changed = true; changed;) {
      changed = false;
      ++stats.relaxed_iterations;
      for (std::size_t a = 0; a < domain_.actions.size(); ++a) {
        bindings[a].clear();
        checkLimits();
        enumerateBindings(domain_.actions[a], bindings[a]);
        for (std::size_t k = 0; k < bindings[a].count; ++k)
          if (applyRelaxed(domain_.actions[a], bindings[a][k])) changed = true;
      }
    }
    return build(bindings, stats);
  }

 private:
  /// Called often (per schema and pass, every few thousand candidate facts, bindings, effects or
  /// operators: none of those loops runs long between two calls): reading the resident size costs
  /// a few microseconds, so it is read every 16th call only.
  void checkLimits() const {
    if (limits_.time_seconds > 0 && watch_.seconds() > limits_.time_seconds)
      throw LimitReached{GroundingStatus::kTimeout};
    if (limits_.memory_bytes > 0 && (limit_checks_++ & 15) == 0 &&
        currentResidentBytes() > limits_.memory_bytes)
      throw LimitReached{GroundingStatus::kMemoryLimit};
  }

  void addReached(const Fact& f) {
    if (!reached_.emplace(f, 0).second) return;
    auto& list = reached_by_predicate_[f[0]];
    auto& index = by_argument_[f[0]];
    while (index.size() < f.size() - 1) index.emplace_back().resize(problem_.objects.size());
    for (std::size_t i = 1; i < f.size(); ++i)
      index[i - 1][f[i]].push_back(static_cast<int>(list.size()));
    list.emplace_back(f.begin() + 1, f.end());
  }

  /// Indices into reached_by_predicate_[l.predicate] of the facts that can match `l` under
  /// `binding`: the shortest per-argument list over its bound arguments, or nullptr for "all".
  const std::pmr::vector<int>* candidates(const Literal& l, const std::vector<int>& binding) const {
    const std::pmr::vector<int>* best = nullptr;
    const auto& index = by_argument_[l.predicate];
    for (std::size_t i = 0; i < l.args.size() && i < index.size(); ++i) {
      const Term& t = l.args[i];
      const int value = t.is_variable ? binding[t.index] : t.index;
      if (value < 0) continue;
      const std::pmr::vector<int>& list = index[i][value];
      if (!best || list.size() < best->size()) best = &list;
    }
    return best;
  }

  /// Binds the free variables of `l` to the arguments of its reached fact `fact` (recorded in
  /// `newly`, for the caller to unbind); false when a constant, a bound variable or a type clashes.
  bool unify(const Literal& l, std::size_t fact, const ActionSchema& a, std::vector<int>& binding,
             std::vector<int>& newly) const {
    const std::pmr::vector<int>& args =
        reached_by_predicate_[l.predicate][fact];  // not kept across match()
    for (std::size_t i = 0; i < args.size(); ++i) {
      const Term& t = l.args[i];
      if (!t.is_variable) {
        if (t.index != args[i]) return false;
      } else if (binding[t.index] >= 0) {
        if (binding[t.index] != args[i]) return false;
      } else if (domain_.isSubtype(problem_.object_types[args[i]], a.variables[t.index].type)) {
        binding[t.index] = args[i];
        newly.push_back(t.index);
      } else {
        return false;
      }
    }
    return true;
  }

  /// Calls visit(k) for every candidate fact index k of `l`. Indices are taken from a size
  /// snapshot and re-read on every step, because visit may add facts (and so reallocate).
  template <class Visit>
  void forEachCandidate(const Literal& l, const std::vector<int>& binding, Visit&& visit) const {
    if (const std::pmr::vector<int>* c = candidates(l, binding)) {
      const std::size_t n = c->size();
      for (std::size_t k = 0; k < n; ++k) {
        countWork();
        visit(static_cast<std::size_t>((*c)[k]));
      }
    } else {
      const std::size_t n = reached_by_predicate_[l.predicate].size();
      for (std::size_t k = 0; k < n; ++k) {
        countWork();
        visit(k);
      }
    }
  }

  /// One unit of matching or instantiating: the limits are checked every 4096 units.
  void countWork() const {
    if ((++work_ & 4095) == 0) checkLimits();
  }

  int resolve(const Term& t, const std::vector<int>& binding) const {
    return t.is_variable ? binding[t.index] : t.index;
  }

  Fact groundAtom(const Literal& l, const std::vector<int>& binding) const {
    Fact f{l.predicate};
    for (const Term& t : l.args) f.push_back(resolve(t, binding));
    return f;
  }

  enum class Settled { kHolds, kFails, kFluent };
  /// An equality or a static literal is settled by the binding and the initial state alone;
  /// a fluent one is not (kFluent), and its ground atom is left in `atom`.
  Settled settle(const Literal& l, const std::vector<int>& binding, Fact& atom) const {
    if (l.is_equality)
      return (resolve(l.args[0], binding) == resolve(l.args[1], binding)) == l.negated
                 ? Settled::kFails
                 : Settled::kHolds;
    atom = groundAtom(l, binding);
    if (!is_static_[l.predicate]) return Settled::kFluent;
    return (init_.count(atom) > 0) == l.negated ? Settled::kFails : Settled::kHolds;
  }

  /// Static parts of a condition: true iff every equality and static literal holds. Fluent
  /// positive literals must be reached (relaxed semantics); fluent negative ones are ignored.
  bool relaxedHolds(const std::vector<Literal>& lits, const std::vector<int>& binding) const {
    Fact f;
    for (const Literal& l : lits) {
      const Settled settled = settle(l, binding, f);
      if (settled == Settled::kFails) return false;
      if (settled == Settled::kFluent && !l.negated && reached_.count(f) == 0) return false;
    }
    return true;
  }

  void enumerateBindings(const ActionSchema& a, BindingList& out) const {
    std::vector<const Literal*> positive;
    for (const Literal& l : a.precondition)
      if (!l.is_equality && !l.negated) positive.push_back(&l);
    // Static literals first: they are usually the most selective (e.g. `smaller`, `adjacent`).
    std::stable_sort(positive.begin(), positive.end(), [&](const Literal* x, const Literal* y) {
      return is_static_[x->predicate] && !is_static_[y->predicate];
    });
    std::vector<int> binding(a.variables.size(), -1);
    std::function<void(std::size_t)> match = [&](std::size_t k) {
      if (k == positive.size()) {
        bindFree(a, binding, 0, out);
        return;
      }
      const Literal& l = *positive[k];
      forEachCandidate(l, binding, [&](std::size_t fact) {
        std::vector<int> newly;
        if (unify(l, fact, a, binding, newly)) match(k + 1);
        for (int v : newly) binding[v] = -1;
      });
    };
    match(0);
  }

  void bindFree(const ActionSchema& a, std::vector<int>& binding, int param,
                BindingList& out) const {
    if (param == a.num_parameters) {
      countWork();
      if (relaxedHolds(a.precondition, binding)) out.add(binding.data());
      return;
    }
    if (binding[param] >= 0) {
      bindFree(a, binding, param + 1, out);
      return;
    }
    for (int o : objects_of_type_[a.variables[param].type]) {
      binding[param] = o;
      bindFree(a, binding, param + 1, out);
    }
    binding[param] = -1;
  }

  /// Calls f(binding) for every assignment of the rule's quantified variables that can satisfy
  /// the positive atoms of its condition: those are matched against the reached facts (as the
  /// precondition is), so a `forall (?x ?n ?m)` costs the matching facts, not |objects|^3.
  void forEachQuantified(const ActionSchema& a, const EffectRule& r, std::vector<int>& binding,
                         const std::function<void(const std::vector<int>&)>& f) const {
    if (r.quantified.empty()) {
      f(binding);
      return;
    }
    std::vector<const Literal*> positive;
    for (const Literal& l : r.condition)
      if (!l.is_equality && !l.negated) positive.push_back(&l);
    std::stable_sort(positive.begin(), positive.end(), [&](const Literal* x, const Literal* y) {
      return is_static_[x->predicate] && !is_static_[y->predicate];
    });
    std::function<void(std::size_t)> enumerate_free = [&](std::size_t k) {
      if (k == r.quantified.size()) {
        f(binding);
        return;
      }
      const int v = r.quantified[k];
      if (binding[v] >= 0) {
        enumerate_free(k + 1);
        return;
      }
      for (int o : objects_of_type_[a.variables[v].type]) {
        binding[v] = o;
        enumerate_free(k + 1);
      }
      binding[v] = -1;
    };
    std::function<void(std::size_t)> match = [&](std::size_t k) {
      if (k == positive.size()) {
        enumerate_free(0);
        return;
      }
      const Literal& l = *positive[k];
      forEachCandidate(l, binding, [&](std::size_t fact) {
        std::vector<int> newly;
        if (unify(l, fact, a, binding, newly)) match(k + 1);
        for (int v : newly) binding[v] = -1;
      });
    };
    for (int v : r.quantified) binding[v] = -1;
    match(0);
  }

  bool applyRelaxed(const ActionSchema& a, std::span<const int> params) {
    bool changed = false;
    std::vector<int> binding(params.begin(), params.end());
    binding.resize(a.variables.size(), -1);
    for (const EffectRule& r : a.effects) {
      if (r.effect.negated) continue;
      forEachQuantified(a, r, binding, [&](const std::vector<int>& b) {
        countWork();
        if (!relaxedHolds(r.condition, b)) return;
        const Fact f = groundAtom(r.effect, b);
        if (reached_.count(f) == 0) {
          addReached(f);
          changed = true;
        }
      });
    }
    return changed;
  }

  /// Compiles a literal list against the final reachable set. Returns false if it can never hold.
  bool compile(const std::vector<Literal>& lits, const std::vector<int>& binding,
               std::vector<int>& pos, std::vector<int>& neg) const {
    Fact f;
    for (const Literal& l : lits) {
      const Settled settled = settle(l, binding, f);
      if (settled == Settled::kFails) return false;
      if (settled == Settled::kHolds) continue;
      const auto it = atom_ids_.find(f);
      if (l.negated) {
        if (it != atom_ids_.end()) neg.push_back(it->second);
      } else {
        if (it == atom_ids_.end()) return false;
        pos.push_back(it->second);
      }
    }
    auto normalise = [](std::vector<int>& v) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    normalise(pos);
    normalise(neg);
    for (int p : pos)
      if (std::binary_search(neg.begin(), neg.end(), p)) return false;
    return true;
  }

  std::string factName(const Fact& f) const {
    std::string s = "(" + domain_.predicates[f[0]].name;
    for (std::size_t i = 1; i < f.size(); ++i) s += " " + problem_.objects[f[i]];
    return s + ")";
  }

  int evaluateCost(const ActionSchema& a, const std::vector<int>& params) const {
    if (a.auxiliary) return 0;
    if (!problem_.minimize_total_cost) return 1;
    if (!a.cost) return 0;
    if (a.cost->function < 0) return a.cost->constant;
    std::vector<int> args;
    for (const Term& t : a.cost->args) args.push_back(resolve(t, params));
    for (const NumericFact& n : problem_.numeric_init)
      if (n.function == a.cost->function && n.objects == args) return n.value;
    std::string term = "(" + domain_.functions[a.cost->function].name;
    for (int o : args) term += " " + problem_.objects[o];
    throw PddlError(problem_.file + ":1:1: the cost of action '" + a.name +
                    "' needs the value of " + term + "), which ':init' does not define");
  }

  GroundTask build(const decltype(Tables::bindings)& bindings, GroundingStats stats) {
    std::vector<Fact> fluent;
    for (const auto& [f, unused] : reached_)
      if (!is_static_[f[0]])
        fluent.push_back(f);
      else
        ++stats.static_atoms;
    std::sort(fluent.begin(), fluent.end());  // canonical, reproducible atom order
    std::vector<std::string> names;
    for (std::size_t i = 0; i < fluent.size(); ++i) {
      atom_ids_.emplace(fluent[i], static_cast<int>(i));
      names.push_back(factName(fluent[i]));
    }

    std::vector<Operator> ops;
    for (std::size_t ai = 0; ai < domain_.actions.size(); ++ai) {
      const ActionSchema& a = domain_.actions[ai];
      for (std::size_t i = 0; i < bindings[ai].count; ++i) {
        const std::span<const int> params = bindings[ai][i];
        countWork();
        Operator op;
        std::vector<int> binding(params.begin(), params.end());
        binding.resize(a.variables.size(), -1);
        if (!compile(a.precondition, binding, op.precondition, op.negative_precondition)) continue;
        op.name = "(" + a.name;
        const std::size_t named = a.num_named_parameters < 0
                                      ? params.size()
                                      : static_cast<std::size_t>(a.num_named_parameters);
        for (std::size_t k = 0; k < named; ++k) op.name += " " + problem_.objects[params[k]];
        op.name += ")";
        op.schema = static_cast<int>(ai);
        op.args.assign(params.begin(), params.end());
        op.cost = evaluateCost(a, binding);
        for (const EffectRule& r : a.effects) {
          forEachQuantified(a, r, binding, [&](const std::vector<int>& b) {
            ConditionalEffect e;
            if (!compile(r.condition, b, e.condition, e.negative_condition)) return;
            // Conditions implied by the precondition are dropped; contradicted ones kill the
            // effect.
            for (int c : e.condition)
              if (std::binary_search(op.negative_precondition.begin(),
                                     op.negative_precondition.end(), c))
                return;
            for (int c : e.negative_condition)
              if (std::binary_search(op.precondition.begin(), op.precondition.end(), c)) return;
            std::erase_if(e.condition, [&](int c) {
              return std::binary_search(op.precondition.begin(), op.precondition.end(), c);
            });
            std::erase_if(e.negative_condition, [&](int c) {
              return std::binary_search(op.negative_precondition.begin(),
                                        op.negative_precondition.end(), c);
            });
            const auto it = atom_ids_.find(groundAtom(r.effect, b));
            if (it == atom_ids_.end()) return;  // deleting an atom that is never true
            e.atom = it->second;
            e.is_add = !r.effect.negated;
            if (e.condition.empty() && e.negative_condition.empty()) {
              (e.is_add ? op.add : op.del).push_back(e.atom);
            } else {
              op.conditional.push_back(std::move(e));
            }
          });
        }
        auto normalise = [](std::vector<int>& v) {
          std::sort(v.begin(), v.end());
          v.erase(std::unique(v.begin(), v.end()), v.end());
        };
        normalise(op.add);
        normalise(op.del);
        // Add-after-delete semantics: an atom both added and deleted stays true.
        std::erase_if(op.del,
                      [&](int d) { return std::binary_search(op.add.begin(), op.add.end(), d); });
        if (op.add.empty() && op.del.empty() && op.conditional.empty()) continue;  // a no-op
        ops.push_back(std::move(op));
      }
    }

    std::vector<int> initial;
    for (const auto& [f, unused] : init_)
      if (!is_static_[f[0]]) initial.push_back(atom_ids_.at(f));
    std::sort(initial.begin(), initial.end());

    std::vector<int> goal, negative_goal;
    const bool goal_reachable = compile(problem_.goal, {}, goal, negative_goal);
    stats.fluent_atoms = static_cast<int>(names.size());
    stats.operators = static_cast<int>(ops.size());
    stats.seconds = watch_.seconds();
    return GroundTask(std::move(names), std::move(ops), std::move(initial), std::move(goal),
                      std::move(negative_goal), goal_reachable, !problem_.minimize_total_cost,
                      stats, schemaNames(), problem_.objects);
  }

  std::vector<std::string> schemaNames() const {
    std::vector<std::string> names;
    for (const ActionSchema& a : domain_.actions) names.push_back(a.name);
    return names;
  }

  const Domain& domain_;
  const Problem& problem_;
  std::vector<bool> is_static_;
  std::vector<std::vector<int>> objects_of_type_;
  // Declared before the tables: built first, gone last. Never destroyed (see Tables): the
  // arena's own destructor gives its memory back.
  std::pmr::monotonic_buffer_resource arena_;
  Tables& tables_ = *new (arena_.allocate(sizeof(Tables), alignof(Tables))) Tables(&arena_);
  Tables::FactMap& init_ = tables_.init;
  Tables::FactMap& reached_ = tables_.reached;
  decltype(Tables::reached_by_predicate)& reached_by_predicate_ = tables_.reached_by_predicate;
  decltype(Tables::by_argument)& by_argument_ = tables_.by_argument;
  Tables::FactMap& atom_ids_ = tables_.atom_ids;
  ResourceLimits limits_;
  Stopwatch watch_;  // from construction: the limit covers the grounder's set-up too
  mutable unsigned long work_ = 0;
  mutable unsigned long limit_checks_ = 0;
};

}  // namespace

GroundTask ground(const Domain& domain, const Problem& problem) {
  if (needsAdlNormalisation(domain, problem)) {
    const NormalisedTask core = normaliseAdl(domain, problem);
    return Grounder(core.domain, core.problem, ResourceLimits{}).run();
  }
  return Grounder(domain, problem, ResourceLimits{}).run();
}

GroundingResult ground(const Domain& domain, const Problem& problem, const ResourceLimits& limits) {
  GroundingResult result;
  try {
    if (needsAdlNormalisation(domain, problem)) {
      const NormalisedTask core = normaliseAdl(domain, problem);
      result.task.emplace(Grounder(core.domain, core.problem, limits).run());
      return result;
    }
    result.task.emplace(Grounder(domain, problem, limits).run());
  } catch (const LimitReached& e) {
    result.status = e.status;
  } catch (const std::bad_alloc&) {
    result.status = GroundingStatus::kMemoryLimit;
  }
  return result;
}

}  // namespace tamp::pddl

#include "tamp/pddl/grounder.h"

#include <algorithm>
#include <functional>
#include <map>
#include <memory_resource>
#include <new>
#include <numeric>
#include <span>
#include <unordered_map>
#include <vector>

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

/// One schema's bindings as records of `key_width` sort-key values followed by the `width`
/// parameters, in one array: a vector per binding would take new memory every pass. The
/// semi-naive fixpoint keeps each list sorted by its records (see SchemaPlan); the naive one
/// refills its lists every pass, in enumeration order, with no key.
struct BindingList {
  BindingList(std::size_t parameters, std::size_t keys) : width(parameters), key_width(keys) {}
  void clear() {
    count = 0;
    values.clear();
  }
  void add(const int* key, const int* parameters) {
    values.insert(values.end(), key, key + key_width);
    values.insert(values.end(), parameters, parameters + width);
    ++count;
  }
  void addRecord(std::span<const int> r) {
    values.insert(values.end(), r.begin(), r.end());
    ++count;
  }
  std::span<const int> record(std::size_t k) const {
    return {values.data() + k * (key_width + width), key_width + width};
  }
  /// The parameters of the k-th binding.
  std::span<const int> operator[](std::size_t k) const {
    return {values.data() + k * (key_width + width) + key_width, width};
  }

  std::size_t width;
  std::size_t key_width;
  std::size_t count = 0;
  std::vector<int> values;
};

bool recordBefore(std::span<const int> x, std::span<const int> y) {
  return std::lexicographical_compare(x.begin(), x.end(), y.begin(), y.end());
}

/// Sorts a list's records (in place, by an index permutation: records have a run-time width).
/// Calls tick() per comparison and record moved: the limits are checked as it goes, since a
/// list of millions of bindings takes a while.
template <class Tick>
void sortRecords(BindingList& list, Tick&& tick) {
  std::vector<std::size_t> order(list.count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
    tick();
    return recordBefore(list.record(x), list.record(y));
  });
  std::vector<int> sorted;
  sorted.reserve(list.values.size());
  for (std::size_t k : order) {
    tick();
    const std::span<const int> r = list.record(k);
    sorted.insert(sorted.end(), r.begin(), r.end());
  }
  list.values.swap(sorted);
}

/// How the fixpoint instantiates one schema. `positive` lists its positive precondition literals
/// (equalities aside) static ones first; the naive enumeration matches them in this order, each
/// against the reached facts of its predicate in increasing index (the order they were reached
/// in), then binds the remaining parameters in increasing object order. So the naive order of
/// the bindings is the order of the records (index of the fact matched by each literal in
/// `positive` order, then the parameters), and the semi-naive fixpoint, which finds the bindings
/// in another order, sorts them by these records to instantiate and keep them in the same order.
struct SchemaPlan {
  std::vector<const Literal*> positive;
  /// Per literal of `positive`: how many facts of its predicate were reached when the schema
  /// was last instantiated (its bindings with older facts only are known).
  std::vector<std::size_t> seen;
  bool instantiated = false;
  /// False while the schema's binding list is sorted runs, one per pass, rather than sorted.
  bool sorted = true;
  /// Per effect rule: it adds an atom under a positive fluent condition, so a known binding can
  /// make it add something new once the condition is reached. Other rules of a known binding
  /// have added all they can.
  std::vector<bool> recheck;
  bool rechecks_known = false;
};

/// What the grounder builds on the way: the initial and reached facts, their indices, the atom
/// ids. These are millions of small vectors and hash nodes on a large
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
        atom_ids(arena) {}

  FactMap init;
  /// reached: each fact's index in reached_by_predicate.
  FactMap reached;
  /// reached_by_predicate[predicate][k]: the arguments of the k-th reached fact of it.
  Vec<Vec<Vec<int>>> reached_by_predicate;
  /// by_argument[predicate][position][object]: indices of the reached facts with that argument.
  Vec<Vec<Vec<Vec<int>>>> by_argument;
  FactMap atom_ids;
};

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, const ResourceLimits& limits,
           FixpointEvaluation evaluation)
      : domain_(d), problem_(p), limits_(limits), evaluation_(evaluation) {
    checkLimits();
    is_static_.assign(d.predicates.size(), true);
    for (const ActionSchema& a : d.actions)
      for (const EffectRule& r : a.effects) is_static_[r.effect.predicate] = false;
    objects_of_type_.resize(d.types.size());
    for (std::size_t o = 0; o < p.objects.size(); ++o)
      for (std::size_t t = 0; t < d.types.size(); ++t)
        if (d.isSubtype(p.object_types[o], static_cast<int>(t)))
          objects_of_type_[t].push_back(static_cast<int>(o));
    for (const ActionSchema& a : d.actions) {
      plans_.push_back(planSchema(a));
      const std::size_t keys =
          evaluation == FixpointEvaluation::kSemiNaive ? plans_.back().positive.size() : 0;
      bindings_.emplace_back(static_cast<std::size_t>(a.num_parameters), keys);
    }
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
    // Passes over the schemas in order until one reaches no new fact. Each schema is matched
    // against the facts reached so far, including those its predecessors reached in the same
    // pass; the last pass leaves every schema with exactly its reachable bindings.
    for (bool changed = true; changed;) {
      changed = false;
      ++stats.relaxed_iterations;
      for (std::size_t a = 0; a < domain_.actions.size(); ++a) {
        checkLimits();
        const bool reached_new = evaluation_ == FixpointEvaluation::kSemiNaive
                                     ? instantiateSemiNaively(a)
                                     : instantiateNaively(a);
        if (reached_new) changed = true;
      }
    }
    for (std::size_t a = 0; a < plans_.size(); ++a)
      if (!plans_[a].sorted) sortRecords(bindings_[a], [this] { countWork(); });
    return build(stats);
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
    auto& list = reached_by_predicate_[f[0]];
    if (!reached_.emplace(f, static_cast<int>(list.size())).second) return;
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

  /// Calls visit(k) for every candidate fact index k of `l` in [from, to), in increasing k.
  /// Indices are taken from a size snapshot and re-read on every step, because visit may add
  /// facts (and so reallocate).
  template <class Visit>
  void forEachCandidate(const Literal& l, const std::vector<int>& binding, std::size_t from,
                        std::size_t to, Visit&& visit) const {
    // Every argument bound: at most one fact matches, found by its hash instead of a scan of the
    // shortest list (a condition's last literal, e.g. `(blocker-count ?x ?n)`, usually is).
    if (std::all_of(l.args.begin(), l.args.end(),
                    [&](const Term& t) { return resolve(t, binding) >= 0; })) {
      lookup_.assign(1, l.predicate);
      for (const Term& t : l.args) lookup_.push_back(resolve(t, binding));
      countWork();
      const auto it = reached_.find(lookup_);
      if (it == reached_.end()) return;
      const auto k = static_cast<std::size_t>(it->second);
      if (k >= from && k < to) visit(k);
      return;
    }
    if (const std::pmr::vector<int>* c = candidates(l, binding)) {
      const std::size_t n = c->size();
      std::size_t k = static_cast<std::size_t>(
          std::lower_bound(c->begin(), c->end(), static_cast<int>(from)) - c->begin());
      for (; k < n && static_cast<std::size_t>((*c)[k]) < to; ++k) {
        countWork();
        visit(static_cast<std::size_t>((*c)[k]));
      }
    } else {
      const std::size_t n = std::min(to, reached_by_predicate_[l.predicate].size());
      for (std::size_t k = from; k < n; ++k) {
        countWork();
        visit(k);
      }
    }
  }

  template <class Visit>
  void forEachCandidate(const Literal& l, const std::vector<int>& binding, Visit&& visit) const {
    forEachCandidate(l, binding, 0, reached_by_predicate_[l.predicate].size(), visit);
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

  SchemaPlan planSchema(const ActionSchema& a) const {
    SchemaPlan plan;
    for (const Literal& l : a.precondition)
      if (!l.is_equality && !l.negated) plan.positive.push_back(&l);
    // Static literals first: they are usually the most selective (e.g. `smaller`, `adjacent`).
    std::stable_sort(plan.positive.begin(), plan.positive.end(),
                     [&](const Literal* x, const Literal* y) {
                       return is_static_[x->predicate] && !is_static_[y->predicate];
                     });
    plan.seen.assign(plan.positive.size(), 0);
    for (const EffectRule& r : a.effects) {
      const bool recheck =
          !r.effect.negated && std::any_of(r.condition.begin(), r.condition.end(), [&](auto& l) {
            return !l.is_equality && !l.negated && !is_static_[l.predicate];
          });
      plan.recheck.push_back(recheck);
      if (recheck) plan.rechecks_known = true;
    }
    return plan;
  }

  /// One pass of the naive fixpoint over schema `a`: every binding of it over the facts reached
  /// so far, in enumeration order, each applied. Returns whether a new fact was reached.
  bool instantiateNaively(std::size_t a) {
    BindingList& list = bindings_[a];
    list.clear();
    enumerateBindings(a, list);
    bool reached_new = false;
    for (std::size_t k = 0; k < list.count; ++k)
      if (applyRelaxed(a, list[k], false)) reached_new = true;
    return reached_new;
  }

  /// One pass of the semi-naive fixpoint over schema `a`. Only the bindings that use a fact
  /// reached since the schema's previous pass are matched (the others are known, and have added
  /// what they add, but for rules with a positive fluent condition: those are applied again).
  /// The new and the known bindings are applied merged in the naive enumeration order, so every
  /// fact is reached in the same order as in the naive fixpoint, and with it every binding
  /// list, operator and plan is the same.
  bool instantiateSemiNaively(std::size_t a) {
    SchemaPlan& plan = plans_[a];
    BindingList& known = bindings_[a];
    for (BindingList* scratch : {&fresh_, &merged_}) {
      scratch->width = known.width;
      scratch->key_width = known.key_width;
      scratch->clear();
    }
    enumerateNew(a, fresh_);
    for (std::size_t i = 0; i < plan.positive.size(); ++i)
      plan.seen[i] = reached_by_predicate_[plan.positive[i]->predicate].size();
    plan.instantiated = true;
    bool reached_new = false;
    if (fresh_.count == 0) {
      if (plan.rechecks_known)
        for (std::size_t k = 0; k < known.count; ++k)
          if (applyRelaxed(a, known[k], true)) reached_new = true;
      return reached_new;
    }
    sortRecords(fresh_, [this] { countWork(); });
    if (!plan.rechecks_known) {
      // The known bindings add nothing: the new ones are applied in their order, and the list
      // is sorted once the fixpoint is reached (merging it on every pass copied it every pass).
      for (std::size_t y = 0; y < fresh_.count; ++y)
        if (applyRelaxed(a, fresh_[y], false)) reached_new = true;
      if (known.count > 0) plan.sorted = false;
      known.values.insert(known.values.end(), fresh_.values.begin(), fresh_.values.end());
      known.count += fresh_.count;
      return reached_new;
    }
    for (std::size_t x = 0, y = 0; x < known.count || y < fresh_.count;) {
      if (y < fresh_.count &&
          (x == known.count || recordBefore(fresh_.record(y), known.record(x)))) {
        merged_.addRecord(fresh_.record(y));
        if (applyRelaxed(a, fresh_[y], false)) reached_new = true;
        ++y;
      } else {
        merged_.addRecord(known.record(x));
        if (plan.rechecks_known && applyRelaxed(a, known[x], true)) reached_new = true;
        ++x;
      }
    }
    std::swap(known, merged_);
    return reached_new;
  }

  /// The naive enumeration: schema `a`'s bindings over all facts reached so far.
  void enumerateBindings(std::size_t a, BindingList& out) const {
    const ActionSchema& s = domain_.actions[a];
    const std::vector<const Literal*>& positive = plans_[a].positive;
    std::vector<int> binding(s.variables.size(), -1);
    std::function<void(std::size_t)> match = [&](std::size_t k) {
      if (k == positive.size()) {
        bindFree(s, binding, 0, nullptr, out);
        return;
      }
      const Literal& l = *positive[k];
      forEachCandidate(l, binding, [&](std::size_t fact) {
        std::vector<int> newly;
        if (unify(l, fact, s, binding, newly)) match(k + 1);
        for (int v : newly) binding[v] = -1;
      });
    };
    match(0);
  }

  /// Where the join of enumerateNew stands: which literals are matched, to which facts, and the
  /// range of fact indices each literal may match.
  struct Join {
    const ActionSchema& schema;
    const std::vector<const Literal*>& positive;
    std::vector<int> binding;
    std::vector<int> key;  ///< per literal of `positive`: the index of the fact it matched
    std::vector<bool> matched;
    std::vector<std::size_t> from, to;
    BindingList& out;
  };

  /// Schema `a`'s bindings with at least one fact reached since its previous pass, as records
  /// (SchemaPlan) in no particular order. Each is found once, by its first literal (in
  /// `positive` order) whose fact is new: that literal is matched against the new facts only,
  /// the ones before it against the older facts, the ones after it against all.
  void enumerateNew(std::size_t a, BindingList& out) const {
    const ActionSchema& s = domain_.actions[a];
    const SchemaPlan& plan = plans_[a];
    const std::size_t m = plan.positive.size();
    Join join{s,
              plan.positive,
              std::vector<int>(s.variables.size(), -1),
              std::vector<int>(m, -1),
              std::vector<bool>(m, false),
              std::vector<std::size_t>(m),
              std::vector<std::size_t>(m),
              out};
    if (m == 0) {  // its bindings depend on no reached fact
      if (!plan.instantiated) bindFree(s, join.binding, 0, join.key.data(), out);
      return;
    }
    for (std::size_t first_new = 0; first_new < m; ++first_new) {
      bool empty = false;
      for (std::size_t i = 0; i < m; ++i) {
        const std::size_t now = reached_by_predicate_[plan.positive[i]->predicate].size();
        join.from[i] = i == first_new ? plan.seen[i] : 0;
        join.to[i] = i < first_new ? plan.seen[i] : now;
        if (join.from[i] >= join.to[i]) empty = true;
      }
      if (!empty) matchNew(join, first_new, 0);
    }
  }

  /// Matches the literals not yet matched: `next` at depth 0, then always the one with the
  /// fewest candidate facts under the binding so far (the order changes only the cost).
  void matchNew(Join& join, std::size_t next, std::size_t depth) const {
    const std::size_t m = join.positive.size();
    if (depth == m) {
      bindFree(join.schema, join.binding, 0, join.key.data(), join.out);
      return;
    }
    if (depth > 0) {
      std::size_t fewest = 0;
      bool chosen = false;
      for (std::size_t i = 0; i < m; ++i) {
        if (join.matched[i]) continue;
        const std::pmr::vector<int>* c = candidates(*join.positive[i], join.binding);
        const std::size_t n = c ? c->size() : join.to[i] - join.from[i];
        if (!chosen || n < fewest) {
          next = i;
          fewest = n;
          chosen = true;
        }
      }
    }
    const Literal& l = *join.positive[next];
    join.matched[next] = true;
    std::vector<int> newly;
    forEachCandidate(l, join.binding, join.from[next], join.to[next], [&](std::size_t fact) {
      newly.clear();
      if (unify(l, fact, join.schema, join.binding, newly)) {
        join.key[next] = static_cast<int>(fact);
        matchNew(join, next, depth + 1);
      }
      for (int v : newly) join.binding[v] = -1;
    });
    join.matched[next] = false;
  }

  /// Binds the parameters no literal bound, in increasing object order, and adds every binding
  /// whose precondition holds relaxed to `out` (with `key`, the record's first values).
  void bindFree(const ActionSchema& a, std::vector<int>& binding, int param, const int* key,
                BindingList& out) const {
    if (param == a.num_parameters) {
      countWork();
      if (relaxedHolds(a.precondition, binding)) out.add(key, binding.data());
      return;
    }
    if (binding[param] >= 0) {
      bindFree(a, binding, param + 1, key, out);
      return;
    }
    for (int o : objects_of_type_[a.variables[param].type]) {
      binding[param] = o;
      bindFree(a, binding, param + 1, key, out);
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

  /// Adds the atoms the binding's effects add under their relaxed conditions (only the rules
  /// SchemaPlan::recheck marks if `rechecked_only`). Returns whether one was new.
  bool applyRelaxed(std::size_t schema, std::span<const int> params, bool rechecked_only) {
    const ActionSchema& a = domain_.actions[schema];
    bool changed = false;
    std::vector<int> binding(params.begin(), params.end());
    binding.resize(a.variables.size(), -1);
    for (std::size_t ri = 0; ri < a.effects.size(); ++ri) {
      const EffectRule& r = a.effects[ri];
      if (r.effect.negated || (rechecked_only && !plans_[schema].recheck[ri])) continue;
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

  GroundTask build(GroundingStats stats) {
    const std::vector<BindingList>& bindings = bindings_;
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
  mutable Fact lookup_;  ///< the key forEachCandidate looks a fully bound literal up with
  ResourceLimits limits_;
  FixpointEvaluation evaluation_;
  std::vector<SchemaPlan> plans_;
  /// bindings_[schema]: the parameter bindings the fixpoint found reachable.
  std::vector<BindingList> bindings_;
  /// Scratch lists of instantiateSemiNaively, kept to reuse their capacity.
  BindingList fresh_{0, 0};
  BindingList merged_{0, 0};
  Stopwatch watch_;  // from construction: the limit covers the grounder's set-up too
  mutable unsigned long work_ = 0;
  mutable unsigned long limit_checks_ = 0;
};

}  // namespace

GroundTask ground(const Domain& domain, const Problem& problem, FixpointEvaluation evaluation) {
  if (needsAdlNormalisation(domain, problem)) {
    const NormalisedTask core = normaliseAdl(domain, problem);
    return Grounder(core.domain, core.problem, ResourceLimits{}, evaluation).run();
  }
  return Grounder(domain, problem, ResourceLimits{}, evaluation).run();
}

GroundingResult ground(const Domain& domain, const Problem& problem, const ResourceLimits& limits) {
  constexpr FixpointEvaluation kEvaluation = FixpointEvaluation::kSemiNaive;
  GroundingResult result;
  try {
    if (needsAdlNormalisation(domain, problem)) {
      const NormalisedTask core = normaliseAdl(domain, problem);
      result.task.emplace(Grounder(core.domain, core.problem, limits, kEvaluation).run());
      return result;
    }
    result.task.emplace(Grounder(domain, problem, limits, kEvaluation).run());
  } catch (const LimitReached& e) {
    result.status = e.status;
  } catch (const std::bad_alloc&) {
    result.status = GroundingStatus::kMemoryLimit;
  }
  return result;
}

}  // namespace tamp::pddl

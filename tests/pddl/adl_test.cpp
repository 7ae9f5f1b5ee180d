// ADL conditions (or, imply, exists, forall, not over formulas) in preconditions, effect
// conditions and goals, normalised into the core before grounding. The oracle is independent of
// the normaliser: a direct interpreter of the parsed formulas over sets of facts, searched
// exhaustively (Dijkstra) for the optimal cost, and used to replay every plan the planner finds.
#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <set>
#include <sstream>

#include "pddl_test_util.h"
#include "tamp/pddl/adl_normaliser.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::pddl {
namespace {

using Fact = std::vector<int>;  // predicate, then objects
using State = std::set<Fact>;

/// Evaluates parsed (not normalised) conditions and applies effects, straight from the AST.
class Interpreter {
 public:
  Interpreter(const Domain& d, const Problem& p) : d_(d), p_(p) {}

  std::vector<int> objectsOf(int type) const {
    std::vector<int> out;
    for (std::size_t o = 0; o < p_.objects.size(); ++o)
      if (d_.isSubtype(p_.object_types[o], type)) out.push_back(static_cast<int>(o));
    return out;
  }

  bool holds(const Literal& l, const std::vector<int>& b, const State& s) const {
    auto value = [&](const Term& t) { return t.is_variable ? b[t.index] : t.index; };
    bool truth;
    if (l.is_equality) {
      truth = value(l.args[0]) == value(l.args[1]);
    } else {
      Fact f{l.predicate};
      for (const Term& t : l.args) f.push_back(value(t));
      truth = s.count(f) > 0;
    }
    return truth != l.negated;
  }

  bool holds(const Condition& c, std::vector<int>& b, const std::vector<Variable>& vars,
             const State& s) const {
    using K = Condition::Kind;
    switch (c.kind) {
      case K::kLiteral:
        return holds(c.literal, b, s);
      case K::kAnd:
        for (const Condition& part : c.parts)
          if (!holds(part, b, vars, s)) return false;
        return true;
      case K::kOr:
        for (const Condition& part : c.parts)
          if (holds(part, b, vars, s)) return true;
        return false;
      case K::kNot:
        return !holds(c.parts[0], b, vars, s);
      case K::kImply:
        return !holds(c.parts[0], b, vars, s) || holds(c.parts[1], b, vars, s);
      case K::kExists:
      case K::kForall:
        return quantified(c, 0, b, vars, s);
    }
    return false;
  }

  bool holdsAll(const std::vector<Literal>& core, const std::optional<Condition>& adl,
                std::vector<int>& b, const std::vector<Variable>& vars, const State& s) const {
    for (const Literal& l : core)
      if (!holds(l, b, s)) return false;
    return !adl || holds(*adl, b, vars, s);
  }

  /// The successor of `s` under action `a` with its parameters bound in `b`, or nullopt.
  std::optional<State> apply(const ActionSchema& a, std::vector<int> b, const State& s) const {
    if (!holdsAll(a.precondition, a.adl_precondition, b, a.variables, s)) return std::nullopt;
    std::set<Fact> add, del;
    for (const EffectRule& r : a.effects) forEach(r, 0, b, a, s, add, del);
    State next = s;
    for (const Fact& f : del) next.erase(f);
    for (const Fact& f : add) next.insert(f);
    return next;
  }

  /// Every binding of the parameters of `a`.
  void bindings(const ActionSchema& a, std::size_t k, std::vector<int>& b,
                std::vector<std::vector<int>>& out) const {
    if (k == static_cast<std::size_t>(a.num_parameters)) {
      out.push_back(b);
      return;
    }
    for (int o : objectsOf(a.variables[k].type)) {
      b[k] = o;
      bindings(a, k + 1, b, out);
    }
  }

  int cost(const ActionSchema& a, const std::vector<int>& b) const {
    if (!p_.minimize_total_cost) return 1;
    if (!a.cost) return 0;
    if (a.cost->function < 0) return a.cost->constant;
    std::vector<int> args;
    for (const Term& t : a.cost->args) args.push_back(t.is_variable ? b[t.index] : t.index);
    for (const NumericFact& n : p_.numeric_init)
      if (n.function == a.cost->function && n.objects == args) return n.value;
    return -1;
  }

  bool goal(const State& s) const {
    std::vector<int> b(p_.goal_variables.size(), -1);
    return holdsAll(p_.goal, p_.adl_goal, b, p_.goal_variables, s);
  }

  State initial() const {
    State s;
    for (const GroundAtomSpec& a : p_.init) {
      Fact f{a.predicate};
      f.insert(f.end(), a.objects.begin(), a.objects.end());
      s.insert(f);
    }
    return s;
  }

 private:
  bool quantified(const Condition& c, std::size_t k, std::vector<int>& b,
                  const std::vector<Variable>& vars, const State& s) const {
    const bool exists = c.kind == Condition::Kind::kExists;
    if (k == c.variables.size()) return holds(c.parts[0], b, vars, s);
    const int v = c.variables[k];
    for (int o : objectsOf(vars[v].type)) {
      b.resize(std::max(b.size(), vars.size()), -1);
      b[v] = o;
      if (quantified(c, k + 1, b, vars, s) == exists) return exists;
    }
    return !exists;
  }

  void forEach(const EffectRule& r, std::size_t k, std::vector<int>& b, const ActionSchema& a,
               const State& s, std::set<Fact>& add, std::set<Fact>& del) const {
    if (k < r.quantified.size()) {
      for (int o : objectsOf(a.variables[r.quantified[k]].type)) {
        b[r.quantified[k]] = o;
        forEach(r, k + 1, b, a, s, add, del);
      }
      return;
    }
    if (!holdsAll(r.condition, r.adl_condition, b, a.variables, s)) return;
    Fact f{r.effect.predicate};
    for (const Term& t : r.effect.args) f.push_back(t.is_variable ? b[t.index] : t.index);
    (r.effect.negated ? del : add).insert(f);
  }

  const Domain& d_;
  const Problem& p_;
};

/// Optimal plan cost by Dijkstra over the interpreter's state space; -1 when unsolvable.
long long bruteForceCost(const Domain& d, const Problem& p) {
  Interpreter in(d, p);
  std::map<State, long long> best;
  using Entry = std::pair<long long, State>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.push({0, in.initial()});
  best[in.initial()] = 0;
  while (!open.empty()) {
    auto [g, s] = open.top();
    open.pop();
    if (g > best[s]) continue;
    if (in.goal(s)) return g;
    for (const ActionSchema& a : d.actions) {
      std::vector<int> b(a.variables.size() + 64, -1);
      std::vector<std::vector<int>> all;
      in.bindings(a, 0, b, all);
      for (std::vector<int>& binding : all) {
        const auto next = in.apply(a, binding, s);
        if (!next) continue;
        const long long ng = g + in.cost(a, binding);
        auto it = best.find(*next);
        if (it == best.end() || ng < it->second) {
          best[*next] = ng;
          open.push({ng, *next});
        }
      }
    }
  }
  return -1;
}

/// Replays printed plan steps `(name arg...)` with the interpreter; true iff every step applies
/// and the goal holds at the end. Accumulates the plan's cost in `cost`.
bool replay(const Domain& d, const Problem& p, const std::vector<std::string>& steps,
            long long& cost) {
  Interpreter in(d, p);
  State s = in.initial();
  cost = 0;
  for (const std::string& step : steps) {
    std::istringstream words(step.substr(1, step.size() - 2));
    std::string name, arg;
    words >> name;
    std::vector<int> args;
    while (words >> arg) args.push_back(*p.findObject(arg));
    bool applied = false;
    for (const ActionSchema& a : d.actions) {
      if (a.name != name || static_cast<int>(args.size()) != a.num_parameters) continue;
      std::vector<int> b(a.variables.size() + 64, -1);
      std::copy(args.begin(), args.end(), b.begin());
      if (auto next = in.apply(a, b, s)) {
        s = *next;
        cost += in.cost(a, b);
        applied = true;
        break;
      }
    }
    if (!applied) return false;
  }
  return in.goal(s);
}

struct Solved {
  long long cost = -1;
  std::vector<std::string> steps;  ///< as printed: without auxiliary operators
};

Solved plan(const Domain& d, const Problem& p, const std::string& heuristic) {
  const GroundTask task = ground(d, p);
  auto h = makeHeuristic(heuristic, task);
  SearchOptions options;
  const SearchResult r = eagerSearch(task, h.get(), options);
  Solved out;
  if (r.status != SearchStatus::kSolved) return out;
  const PlanValidation v = validatePlan(task, r.plan);
  EXPECT_TRUE(v.valid) << v.error;
  out.cost = r.cost;
  for (int op : r.plan)
    if (!isAuxiliaryOperator(task.op(op).name)) out.steps.push_back(task.op(op).name);
  return out;
}

/// Parses, checks that normalisation was needed, and compares the planner with the oracle for
/// the optimal heuristics; returns the optimal cost.
long long expectOptimalAndValid(const std::string& domain_text, const std::string& problem_text) {
  const Domain d = parseDomain(domain_text, "adl-domain.pddl");
  const Problem p = parseProblem(problem_text, d, "adl-problem.pddl");
  EXPECT_TRUE(needsAdlNormalisation(d, p));
  const long long oracle = bruteForceCost(d, p);
  for (const char* h : {"blind", "lmcut"}) {
    const Solved s = plan(d, p, h);
    EXPECT_EQ(s.cost, oracle) << h;
    if (oracle < 0) continue;
    long long replayed = -1;
    EXPECT_TRUE(replay(d, p, s.steps, replayed)) << h;
    EXPECT_EQ(replayed, oracle) << h;
  }
  return oracle;
}

// Rooms and items: moving needs a corridor in either direction (or) and light or a held lamp
// (exists); the robot holds at most the lamp and one other item (forall over or/and/not);
// lighting a room with a switch needs a held key (imply). The goal: every valuable item in r3
// (forall + imply), and r2 lit or the robot back in r1 (or).
constexpr const char* kRooms = R"(
(define (domain rooms)
 (:requirements :adl)
 (:types room item)
 (:predicates (at ?r - room) (adj ?a ?b - room) (in ?i - item ?r - room) (held ?i - item)
              (lit ?r - room) (lamp ?i - item) (key ?i - item) (switch ?r - room)
              (valuable ?i - item))
 (:action move :parameters (?from ?to - room)
  :precondition (and (at ?from) (or (adj ?from ?to) (adj ?to ?from))
                     (or (lit ?to) (exists (?i - item) (and (held ?i) (lamp ?i)))))
  :effect (and (not (at ?from)) (at ?to)))
 (:action pick :parameters (?i - item ?r - room)
  :precondition (and (at ?r) (in ?i ?r)
                     (forall (?j - item) (or (not (held ?j)) (and (lamp ?j) (not (lamp ?i))))))
  :effect (and (held ?i) (not (in ?i ?r))))
 (:action drop :parameters (?i - item ?r - room)
  :precondition (and (at ?r) (held ?i))
  :effect (and (in ?i ?r) (not (held ?i))))
 (:action light :parameters (?r - room)
  :precondition (and (at ?r) (not (lit ?r))
                     (imply (switch ?r) (exists (?k - item) (and (held ?k) (key ?k)))))
  :effect (lit ?r)))
)";

constexpr const char* kRoomsProblem = R"(
(define (problem rooms-1) (:domain rooms)
 (:objects r1 r2 r3 - room lamp key gold - item)
 (:init (at r1) (adj r1 r2) (adj r3 r2) (lit r1) (in lamp r1) (in key r1) (in gold r2)
        (lamp lamp) (key key) (switch r3) (valuable gold))
 (:goal (and (forall (?i - item) (imply (valuable ?i) (in ?i r3)))
             (or (lit r2) (at r1)))))
)";

TEST(Adl, RoomsPlansAreOptimalAndReplayOnTheOriginalFormulas) {
  // pick lamp, move r1 r2 (lamp held), pick gold (lamp + one), light r2 (no switch: the imply
  // holds), move r2 r3, drop gold.
  EXPECT_EQ(expectOptimalAndValid(kRooms, kRoomsProblem), 6);
}

TEST(Adl, DisjunctiveAndExistentialGoalsUseTheGoalAction) {
  // Reach any room that holds an item (exists in the goal), or r3.
  const std::string problem = R"(
(define (problem rooms-2) (:domain rooms)
 (:objects r1 r2 r3 - room lamp gold - item)
 (:init (at r1) (adj r1 r2) (adj r2 r3) (lit r2) (lit r3) (in gold r3) (lamp lamp))
 (:goal (or (exists (?r - room ?i - item) (and (at ?r) (in ?i ?r) (not (= ?r r1))))
            (and (at r3) (held gold)))))
)";
  EXPECT_EQ(expectOptimalAndValid(kRooms, problem), 2);  // move r1 r2, move r2 r3
  const Domain d = parseDomain(kRooms);
  const Problem p = parseProblem(problem, d);
  const NormalisedTask core = normaliseAdl(d, p);
  EXPECT_EQ(core.problem.goal.size(), 1u);
  EXPECT_EQ(std::count_if(core.domain.actions.begin(), core.domain.actions.end(),
                          [](const ActionSchema& a) { return a.auxiliary; }),
            2);
  const GroundTask task = ground(d, p);
  const Solved s = plan(d, p, "blind");
  EXPECT_EQ(s.steps, (std::vector<std::string>{"(move r1 r2)", "(move r2 r3)"}));
}

TEST(Adl, UnsatisfiableGoalIsUnsolvable) {
  const std::string problem = R"(
(define (problem rooms-3) (:domain rooms)
 (:objects r1 - room)
 (:init (at r1))
 (:goal (and (at r1) (not (at r1)))))
)";
  // A contradiction in the goal: no plan, and the oracle agrees.
  const Domain d = parseDomain(kRooms);
  const Problem p = parseProblem(problem, d);
  EXPECT_EQ(bruteForceCost(d, p), -1);
  EXPECT_EQ(plan(d, p, "blind").cost, -1);
  const std::string empty_or = R"(
(define (problem rooms-4) (:domain rooms)
 (:objects r1 - room) (:init (at r1)) (:goal (or)))
)";
  const Problem q = parseProblem(empty_or, d);
  EXPECT_EQ(bruteForceCost(d, q), -1);
  EXPECT_EQ(plan(d, q, "blind").cost, -1);
}

// Conditional effects with ADL conditions and action costs: painting a tile paints every
// neighbour that is not yet painted or is dirty (forall effect, when with or + not and), a wash
// cleans a tile when some neighbour is painted (exists in a when condition).
constexpr const char* kTiles = R"(
(define (domain tiles)
 (:requirements :typing :conditional-effects :disjunctive-preconditions
                :existential-preconditions :universal-preconditions :negative-preconditions
                :action-costs)
 (:types tile)
 (:predicates (painted ?t - tile) (dirty ?t - tile) (next ?a ?b - tile))
 (:functions (total-cost) - number (price ?t - tile) - number)
 (:action paint :parameters (?t - tile)
  :precondition (not (painted ?t))
  :effect (and (painted ?t) (increase (total-cost) (price ?t))
               (forall (?n - tile) (when (and (or (next ?t ?n) (next ?n ?t))
                                              (not (and (painted ?n) (not (dirty ?n)))))
                                         (and (painted ?n) (not (dirty ?n)))))))
 (:action wash :parameters (?t - tile)
  :precondition (dirty ?t)
  :effect (and (increase (total-cost) 1)
               (when (exists (?n - tile) (and (next ?t ?n) (painted ?n))) (not (dirty ?t))))))
)";

TEST(Adl, AdlEffectConditionsAndCostsMatchTheOracle) {
  const std::string problem = R"(
(define (problem tiles-1) (:domain tiles)
 (:objects a b c d e - tile)
 (:init (next a b) (next b c) (next c d) (next d e) (dirty c) (painted c)
        (= (price a) 5) (= (price b) 2) (= (price c) 1) (= (price d) 3) (= (price e) 4))
 (:goal (forall (?t - tile) (and (painted ?t) (not (dirty ?t)))))
 (:metric minimize (total-cost)))
)";
  const long long cost = expectOptimalAndValid(kTiles, problem);
  // paint b (2) paints a and c (c was dirty: cleaned), paint d (3) paints e: 5.
  EXPECT_EQ(cost, 5);
}

TEST(Adl, NamesGluedToVariablesAreSeparateTokens) {
  const Domain d = parseDomain(
      "(define (domain g) (:requirements :typing) (:types plane)"
      " (:predicates (aircraft?a - plane) (at?a?b - plane))"
      " (:action fly :parameters (?a?b - plane) :precondition (and(aircraft?a)(at?a?b))"
      " :effect (not(at?a?b))))");
  ASSERT_EQ(d.predicates.size(), 2u);
  EXPECT_EQ(d.predicates[1].name, "at");
  EXPECT_EQ(d.predicates[1].parameter_types.size(), 2u);
  EXPECT_EQ(d.actions[0].num_parameters, 2);
  EXPECT_EQ(d.actions[0].precondition.size(), 2u);
}

TEST(Adl, TooLargeNormalFormsAreLocatedErrors) {
  // 13 binary disjunctions in a conjunction: 8192 disjuncts, above kMaxDisjuncts.
  std::string pre = "(and";
  for (int i = 0; i < 13; ++i) pre += " (or (p) (q))";
  pre += ")";
  const Domain d = parseDomain(
      "(define (domain big) (:requirements :disjunctive-preconditions) (:predicates (p) (q))"
      " (:action a :parameters () :precondition " +
      pre + " :effect (p)))");
  const Problem p =
      parseProblem("(define (problem b) (:domain big) (:init) (:goal (p)))", d, "big-problem.pddl");
  try {
    ground(d, p);
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_EQ(std::string(e.what()),
              "big-problem.pddl:1:1: normalising the conditions of action 'a' into STRIPS would "
              "need more than 4096 disjuncts; expected a smaller ADL condition");
  }
}

TEST(Adl, ManyDisjunctsOfALargeExpansionAreBoundedToo) {
  // forall over 40^3 triples (64,000 literals) times 11 binary disjunctions (2,048 disjuncts):
  // each disjunct would copy the 64,000 literals, 131 million in all.
  std::string objects;
  for (int i = 0; i < 40; ++i) objects += " o" + std::to_string(i);
  std::string pre = "(and (forall (?x ?y ?z) (r ?x ?y ?z))";
  for (int i = 0; i < 11; ++i) pre += " (or (p) (q))";
  pre += ")";
  const Domain d = parseDomain(
      "(define (domain big) (:requirements :adl) (:predicates (p) (q) (r ?x ?y ?z))"
      " (:action a :parameters () :precondition " +
      pre + " :effect (p)))");
  const Problem p = parseProblem(
      "(define (problem b) (:domain big) (:objects" + objects + ") (:init) (:goal (p)))", d,
      "big-problem.pddl");
  try {
    ground(d, p);
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_NE(std::string(e.what()).find("would need more than 1048576 literals"),
              std::string::npos)
        << e.what();
  }
}

TEST(Adl, QuantifiersNeedTheirRequirement) {
  try {
    parseDomain(
        "(define (domain x) (:predicates (p ?x))\n (:action a :parameters () "
        ":precondition (forall (?x) (p ?x)) :effect (p ?x)))",
        "d.pddl");
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(),
                 "d.pddl:2:42: 'forall' in a condition needs the requirement "
                 ":universal-preconditions, which the domain does not declare");
  }
}

}  // namespace
}  // namespace tamp::pddl

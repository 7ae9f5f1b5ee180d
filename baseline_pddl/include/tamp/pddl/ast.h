#pragma once
// The abstract syntax tree of a PDDL domain and problem, as produced by parser.h. Names are
// resolved to integer indices at parse time (predicates, types, objects, action variables), so
// the grounder never compares strings. Only the grounder reads this; search never sees it.
//
// Effects are normalised while parsing: nested `and`, `when` and `forall` are flattened into a
// list of EffectRule, each one literal under a (possibly empty) condition and quantifier prefix.
// Conditions that are conjunctions of literals (the STRIPS core) are flattened too. A condition
// that uses more of ADL (`or`, `imply`, `exists`, `forall`, `not` over a compound formula) is
// kept as a Condition tree, which adl_normaliser.h compiles into the core before grounding.
#include <optional>
#include <string>
#include <vector>

namespace tamp::pddl {

/// An argument: an action/quantified variable (index into the schema's variable table) or an
/// object (index into Problem::objects, whose first entries are the domain's constants).
struct Term {
  bool is_variable = false;
  int index = 0;
  bool operator==(const Term&) const = default;
};

struct Literal {
  bool negated = false;
  bool is_equality = false;  ///< `(= a b)`; then args has two entries and predicate is -1
  int predicate = -1;
  std::vector<Term> args;
};

/// A goal description as written, kept only when it is more than a conjunction of literals.
struct Condition {
  enum class Kind { kLiteral, kAnd, kOr, kNot, kImply, kExists, kForall };
  Kind kind = Kind::kAnd;
  Literal literal;               ///< kLiteral
  std::vector<Condition> parts;  ///< kAnd/kOr: any number; kNot: 1; kImply: 2; quantifiers: 1
  std::vector<int> variables;    ///< kExists/kForall: the bound variables (variable indices)
};

struct Type {
  std::string name;
  int parent = -1;  ///< -1 for the root type `object`
};

struct Predicate {
  std::string name;
  std::vector<int> parameter_types;
};

/// A numeric function; only static functions (costs given in :init) and total-cost are allowed.
struct Function {
  std::string name;
  std::vector<int> parameter_types;
};

struct Variable {
  std::string name;
  int type = 0;
};

/// `(increase (total-cost) X)` where X is a number or a static function term.
struct CostExpression {
  int constant = 0;
  int function = -1;  ///< -1: the constant applies
  std::vector<Term> args;
};

struct EffectRule {
  std::vector<int> quantified;     ///< variables bound by enclosing `forall`s (variable indices)
  std::vector<Literal> condition;  ///< conjunction from enclosing `when`s
  std::optional<Condition> adl_condition;  ///< ANDed with `condition`; set only for ADL
  Literal effect;                          ///< never an equality
};

struct ActionSchema {
  std::string name;
  /// Variables bound per ground operator: the parameters, then (after ADL normalisation) the
  /// existential variables of the precondition.
  int num_parameters = 0;
  /// How many of them name the operator, `(name arg...)`: the parameters as written; -1: all.
  int num_named_parameters = -1;
  std::vector<Variable> variables;  ///< parameters first, then quantified variables
  std::vector<Literal> precondition;
  std::optional<Condition> adl_precondition;  ///< ANDed with `precondition`; set only for ADL
  std::vector<EffectRule> effects;
  std::optional<CostExpression> cost;
  /// Added by ADL normalisation (the goal action): costs 0 and is not part of a plan as printed.
  bool auxiliary = false;
};

struct Domain {
  std::string file;
  std::string name;
  std::vector<std::string> requirements;
  std::vector<Type> types;  ///< types[0] is `object`
  std::vector<std::string> constants;
  std::vector<int> constant_types;
  std::vector<Predicate> predicates;
  std::vector<Function> functions;
  int total_cost_function = -1;
  std::vector<ActionSchema> actions;
  /// Lenient readings the parser accepted (`file:line:column: warning: ...`), for the caller to
  /// print: a negative condition without :negative-preconditions.
  std::vector<std::string> warnings;

  /// True when `r` is declared or implied by a declared one (:adl, :quantified-preconditions).
  bool hasRequirement(const std::string& r) const;
  std::optional<int> findType(const std::string& name) const;
  std::optional<int> findPredicate(const std::string& name) const;
  std::optional<int> findFunction(const std::string& name) const;
  bool isSubtype(int type, int ancestor) const;
};

struct GroundAtomSpec {
  int predicate = 0;
  std::vector<int> objects;
};

struct NumericFact {
  int function = 0;
  std::vector<int> objects;
  int value = 0;
};

struct Problem {
  std::string file;
  std::string name;
  std::vector<std::string> objects;  ///< domain constants first
  std::vector<int> object_types;
  std::vector<GroundAtomSpec> init;
  std::vector<NumericFact> numeric_init;
  std::vector<Literal> goal;             ///< ground literals (terms are objects)
  std::optional<Condition> adl_goal;     ///< ANDed with `goal`; set only for ADL
  std::vector<Variable> goal_variables;  ///< variables quantified in adl_goal
  bool minimize_total_cost = false;
  std::vector<std::string> warnings;  ///< as Domain::warnings

  std::optional<int> findObject(const std::string& name) const;
};

}  // namespace tamp::pddl

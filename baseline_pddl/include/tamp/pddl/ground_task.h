#pragma once
// The ground task: what search and heuristics see, and all they see (the AST stays with the
// grounder). Immutable once built, integer-indexed like Fast Downward's task interface:
// atoms 0..numAtoms()-1 are the fluent (non-static) ground atoms that relaxed reachability found;
// operators 0..numOperators()-1 carry positive/negative preconditions, unconditional add/delete
// lists and conditional effects. Static atoms were evaluated at grounding time and are gone.
//
// Semantics of applying an operator (as in PDDL / Fast Downward): all effect conditions are
// evaluated in the state before the operator; deletes are applied first, then adds, so an atom
// that is both added and deleted ends up true.
#include <memory>
#include <string>
#include <vector>

namespace tamp::pddl {

struct ConditionalEffect {
  std::vector<int> condition;           ///< positive atoms, sorted
  std::vector<int> negative_condition;  ///< atoms that must be false, sorted
  int atom = 0;
  bool is_add = true;
};

struct Operator {
  std::string name;  ///< `(move d1 peg1 peg2)`
  int cost = 1;
  std::vector<int> precondition;           ///< sorted
  std::vector<int> negative_precondition;  ///< sorted
  std::vector<int> add;
  std::vector<int> del;
  std::vector<ConditionalEffect> conditional;
  /// What the operator instantiates, for code that acts on it (a domain binding ground actions
  /// to its primitives) without reading `name`: the action schema (GroundTask::schemaName) and
  /// the objects bound to its parameters, in order (GroundTask::objectName).
  int schema = -1;
  std::vector<int> args;
};

struct MutexGroup;

struct GroundingStats {
  int fluent_atoms = 0;
  int static_atoms = 0;
  int operators = 0;
  /// Dropped after grounding by relevance analysis (relevance_analysis.h); fluent_atoms and
  /// operators count what remains.
  int irrelevant_atoms = 0;
  int irrelevant_operators = 0;
  int relaxed_iterations = 0;
  double seconds = 0.0;
};

class GroundTask {
 public:
  GroundTask(std::vector<std::string> atom_names, std::vector<Operator> operators,
             std::vector<int> initial, std::vector<int> goal, std::vector<int> negative_goal,
             bool goal_reachable, bool unit_cost, GroundingStats stats,
             std::vector<std::string> schema_names = {},
             std::vector<std::string> object_names = {});

  int numAtoms() const { return static_cast<int>(atom_names_.size()); }
  int numOperators() const { return static_cast<int>(operators_.size()); }
  const std::string& atomName(int atom) const { return atom_names_[atom]; }
  const Operator& op(int id) const { return operators_[id]; }
  const std::vector<Operator>& operators() const { return operators_; }
  /// Name of the action schema Operator::schema refers to, e.g. "move".
  const std::string& schemaName(int schema) const { return schema_names_[schema]; }
  int numSchemas() const { return static_cast<int>(schema_names_.size()); }
  /// Name of the problem object (domain constants first) an Operator::args entry refers to.
  const std::string& objectName(int object) const { return object_names_[object]; }
  int numObjects() const { return static_cast<int>(object_names_.size()); }
  /// Atoms true in the initial state (sorted); all others are false.
  const std::vector<int>& initial() const { return initial_; }
  const std::vector<int>& goal() const { return goal_; }
  const std::vector<int>& negativeGoal() const { return negative_goal_; }
  /// False if relaxed reachability already proved a goal atom unreachable.
  bool goalReachable() const { return goal_reachable_; }
  /// True when the problem has no :metric (every operator then costs 1).
  bool unitCost() const { return unit_cost_; }
  bool hasConditionalEffects() const { return has_conditional_; }
  bool hasNegativeConditions() const { return has_negative_; }
  const GroundingStats& stats() const { return stats_; }
  /// Looks an atom up by its printed name, e.g. "(on d1 d2)"; -1 if absent.
  int findAtom(const std::string& name) const;
  int findOperator(const std::string& name) const;
  /// The task's mutex groups (mutex_groups.h), found on the first call and kept: the state
  /// packer and the landmark graph both read them, and finding them is a good part of a short
  /// search's set-up. Thread-safe; copies of the task share them.
  const std::vector<MutexGroup>& mutexGroups() const;

 private:
  struct MutexGroupCache;
  std::vector<std::string> atom_names_;
  std::vector<Operator> operators_;
  std::vector<std::string> schema_names_;
  std::vector<std::string> object_names_;
  std::vector<int> initial_;
  std::vector<int> goal_;
  std::vector<int> negative_goal_;
  bool goal_reachable_;
  bool unit_cost_;
  bool has_conditional_ = false;
  bool has_negative_ = false;
  GroundingStats stats_;
  std::shared_ptr<MutexGroupCache> mutex_groups_;
};

}  // namespace tamp::pddl

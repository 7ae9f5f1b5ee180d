#include "tamp/pddl/relevance_analysis.h"

#include <string>
#include <utility>
#include <vector>

namespace tamp::pddl {
namespace {

/// An effect of an operator on an atom: -1 for an unconditional add or delete, otherwise the
/// index of the conditional effect.
struct EffectRef {
  int op;
  int conditional;
};

class Relevance {
 public:
  explicit Relevance(const GroundTask& task)
      : task_(task),
        relevant_atom_(task.numAtoms(), 0),
        relevant_op_(task.numOperators(), 0),
        effects_on_(task.numAtoms()) {
    for (int i = 0; i < task.numOperators(); ++i) {
      const Operator& o = task.op(i);
      for (int a : o.add) effects_on_[a].push_back({i, -1});
      for (int a : o.del) effects_on_[a].push_back({i, -1});
      for (std::size_t c = 0; c < o.conditional.size(); ++c)
        effects_on_[o.conditional[c].atom].push_back({i, static_cast<int>(c)});
    }
  }

  void run() {
    for (int g : task_.goal()) mark(g);
    for (int g : task_.negativeGoal()) mark(g);
    while (!queue_.empty()) {
      const int atom = queue_.back();
      queue_.pop_back();
      for (const EffectRef& e : effects_on_[atom]) {
        const Operator& o = task_.op(e.op);
        if (!relevant_op_[e.op]) {
          relevant_op_[e.op] = 1;
          for (int p : o.precondition) mark(p);
          for (int p : o.negative_precondition) mark(p);
        }
        if (e.conditional >= 0) {
          const ConditionalEffect& c = o.conditional[e.conditional];
          for (int p : c.condition) mark(p);
          for (int p : c.negative_condition) mark(p);
        }
      }
    }
  }

  bool atomRelevant(int atom) const { return relevant_atom_[atom] != 0; }
  bool operatorRelevant(int op) const { return relevant_op_[op] != 0; }

 private:
  void mark(int atom) {
    if (relevant_atom_[atom]) return;
    relevant_atom_[atom] = 1;
    queue_.push_back(atom);
  }

  const GroundTask& task_;
  std::vector<char> relevant_atom_;
  std::vector<char> relevant_op_;
  std::vector<std::vector<EffectRef>> effects_on_;
  std::vector<int> queue_;
};

/// Maps the kept atoms of `atoms`; the mapping is increasing, so sorted lists stay sorted.
std::vector<int> mapAtoms(const std::vector<int>& atoms, const std::vector<int>& new_id) {
  std::vector<int> out;
  out.reserve(atoms.size());
  for (int a : atoms)
    if (new_id[a] >= 0) out.push_back(new_id[a]);
  return out;
}

}  // namespace

GroundTask removeIrrelevant(const GroundTask& task) {
  Relevance relevance(task);
  relevance.run();

  std::vector<int> new_id(task.numAtoms(), -1);
  std::vector<std::string> names;
  for (int a = 0; a < task.numAtoms(); ++a)
    if (relevance.atomRelevant(a)) {
      new_id[a] = static_cast<int>(names.size());
      names.push_back(task.atomName(a));
    }

  std::vector<Operator> ops;
  for (int i = 0; i < task.numOperators(); ++i) {
    if (!relevance.operatorRelevant(i)) continue;
    const Operator& o = task.op(i);
    // Preconditions of a relevant operator are relevant by construction, so nothing is lost.
    Operator r;
    r.name = o.name;
    r.cost = o.cost;
    r.schema = o.schema;
    r.args = o.args;
    r.precondition = mapAtoms(o.precondition, new_id);
    r.negative_precondition = mapAtoms(o.negative_precondition, new_id);
    r.add = mapAtoms(o.add, new_id);
    r.del = mapAtoms(o.del, new_id);
    for (const ConditionalEffect& e : o.conditional) {
      if (new_id[e.atom] < 0) continue;
      ConditionalEffect c;
      c.condition = mapAtoms(e.condition, new_id);
      c.negative_condition = mapAtoms(e.negative_condition, new_id);
      c.atom = new_id[e.atom];
      c.is_add = e.is_add;
      r.conditional.push_back(std::move(c));
    }
    ops.push_back(std::move(r));
  }

  GroundingStats stats = task.stats();
  stats.irrelevant_atoms += task.numAtoms() - static_cast<int>(names.size());
  stats.irrelevant_operators += task.numOperators() - static_cast<int>(ops.size());
  stats.fluent_atoms = static_cast<int>(names.size());
  stats.operators = static_cast<int>(ops.size());
  std::vector<std::string> schemas, objects;
  for (int s = 0; s < task.numSchemas(); ++s) schemas.push_back(task.schemaName(s));
  for (int o = 0; o < task.numObjects(); ++o) objects.push_back(task.objectName(o));
  return GroundTask(std::move(names), std::move(ops), mapAtoms(task.initial(), new_id),
                    mapAtoms(task.goal(), new_id), mapAtoms(task.negativeGoal(), new_id),
                    task.goalReachable(), task.unitCost(), stats, std::move(schemas),
                    std::move(objects));
}

}  // namespace tamp::pddl

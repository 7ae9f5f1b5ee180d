#include "tamp/pddl/heuristics/relaxation_heuristic.h"

#include <algorithm>
#include <bit>
#include <functional>

#include "bucket_queue.h"

namespace tamp::pddl {

namespace {
std::vector<int> sortedUnion(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}
}  // namespace

RelaxationHeuristic::RelaxationHeuristic(const GroundTask& task, RelaxationKind kind,
                                         CostType cost_type)
    : task_(task),
      kind_(kind),
      cost_type_(cost_type),
      precondition_of_(task.numAtoms()),
      queue_(std::make_unique<detail::BucketQueue>()) {
  for (int i = 0; i < task.numOperators(); ++i) {
    const Operator& o = task.op(i);
    const Cost cost = adjustedCost(o.cost, cost_type);
    if (!o.add.empty()) unary_.push_back({o.precondition, o.add, cost, i});
    for (const ConditionalEffect& e : o.conditional)
      if (e.is_add) unary_.push_back({sortedUnion(o.precondition, e.condition), {e.atom}, cost, i});
  }
  for (int u = 0; u < static_cast<int>(unary_.size()); ++u) {
    if (unary_[u].precondition.empty()) no_precondition_.push_back(u);
    for (int p : unary_[u].precondition) precondition_of_[p].push_back(u);
  }
  atom_cost_.resize(task.numAtoms());
  supporter_.resize(task.numAtoms());
  marked_atom_.resize(task.numAtoms());
  unsatisfied_.resize(unary_.size());
  unary_cost_.resize(unary_.size());
  marked_op_.resize(task.numOperators());
}

RelaxationHeuristic::~RelaxationHeuristic() = default;

std::string RelaxationHeuristic::name() const {
  const std::string suffix =
      cost_type_ == CostType::kNormal ? "" : "(" + toString(cost_type_) + ")";
  switch (kind_) {
    case RelaxationKind::kMax:
      return "hmax" + suffix;
    case RelaxationKind::kAdd:
      return "hadd" + suffix;
    case RelaxationKind::kFF:
      return "ff" + suffix;
  }
  return "?";
}

bool RelaxationHeuristic::explore(const PackedWord* state) {
  std::fill(atom_cost_.begin(), atom_cost_.end(), kDeadEnd);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  detail::BucketQueue& queue = *queue_;
  queue.clear();
  for (int w = 0; w < wordsForAtoms(task_.numAtoms()); ++w)
    for (PackedWord bits = state[w]; bits != 0; bits &= bits - 1) {
      const int a = w * kBitsPerWord + std::countr_zero(bits);
      atom_cost_[a] = 0;
      queue.push(0, a);
    }
  const bool is_max = kind_ == RelaxationKind::kMax;
  auto fire = [&](int u) {
    for (int q : unary_[u].effects)
      if (unary_cost_[u] < atom_cost_[q]) {
        atom_cost_[q] = unary_cost_[u];
        supporter_[q] = u;
        queue.push(unary_cost_[u], q);
      }
  };
  for (std::size_t u = 0; u < unary_.size(); ++u) {
    unsatisfied_[u] = static_cast<int>(unary_[u].precondition.size());
    unary_cost_[u] = unary_[u].cost;
  }
  for (int u : no_precondition_) fire(u);
  int goals_left = static_cast<int>(task_.goal().size());
  for (int g : task_.goal()) marked_atom_[g] = 1;  // temporarily: "is a goal not yet popped"
  while (!queue.empty() && goals_left > 0) {
    const auto [c, a] = queue.pop();
    if (c > atom_cost_[a]) continue;
    if (marked_atom_[a]) {
      marked_atom_[a] = 0;
      --goals_left;
    }
    for (int u : precondition_of_[a]) {
      // Atoms pop in non-decreasing cost, so the last precondition popped has the maximum cost.
      // Saturating: h_add doubles along chains of AND preconditions.
      unary_cost_[u] = saturatingAdd(is_max ? unary_[u].cost : unary_cost_[u], c);
      if (--unsatisfied_[u] == 0) fire(u);
    }
  }
  for (int g : task_.goal()) marked_atom_[g] = 0;
  for (int g : task_.goal())
    if (atom_cost_[g] == kDeadEnd) return false;
  return true;
}

bool RelaxationHeuristic::applicable(int u, int op, const PackedWord* state) const {
  const Operator& o = task_.op(op);
  for (int p : unary_[u].precondition)
    if (!testAtom(state, p)) return false;
  for (int p : o.negative_precondition)
    if (testAtom(state, p)) return false;
  return true;
}

Cost RelaxationHeuristic::evaluate(const PackedWord* state) {
  relaxed_plan_.clear();
  preferred_.clear();
  if (!task_.goalReachable()) return kDeadEnd;
  if (!explore(state)) return kDeadEnd;
  Cost h = 0;
  if (kind_ == RelaxationKind::kMax) {
    for (int g : task_.goal()) h = std::max(h, atom_cost_[g]);
  } else if (kind_ == RelaxationKind::kAdd) {
    for (int g : task_.goal()) h = saturatingAdd(h, atom_cost_[g]);
  } else {
    // Extract a relaxed plan by following h_add best supporters back from the goals; an
    // operator counts once even if several of its (conditional) effects are used.
    std::vector<int> stack(task_.goal().begin(), task_.goal().end());
    std::vector<int> touched;
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      if (marked_atom_[a]) continue;
      marked_atom_[a] = 1;
      touched.push_back(a);
      const int u = supporter_[a];
      if (u < 0) continue;  // true in the state
      const int op = unary_[u].op;
      if (!marked_op_[op]) {
        marked_op_[op] = 1;
        relaxed_plan_.push_back(op);
        h = saturatingAdd(h, unary_[u].cost);
      }
      // Preferred: one of the operator's relaxed operators in the plan is applicable now (an
      // atom of cost 0 need not be true: zero-cost operators reach it, so the state is tested).
      if (marked_op_[op] == 1 && applicable(u, op, state)) {
        marked_op_[op] = 2;
        preferred_.push_back(op);
      }
      for (int p : unary_[u].precondition) stack.push_back(p);
    }
    for (int a : touched) marked_atom_[a] = 0;
    for (int op : relaxed_plan_) marked_op_[op] = 0;
  }
  return h;
}

}  // namespace tamp::pddl

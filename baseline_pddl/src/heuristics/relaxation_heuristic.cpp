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
      queue_(std::make_unique<detail::BucketQueue>()) {
  auto add = [&](const std::vector<int>& pre, const std::vector<int>& eff, Cost cost, int op) {
    UnaryOperator u{
        static_cast<int>(pre_pool_.size()), 0, static_cast<int>(eff_pool_.size()), 0, cost, op};
    pre_pool_.insert(pre_pool_.end(), pre.begin(), pre.end());
    eff_pool_.insert(eff_pool_.end(), eff.begin(), eff.end());
    u.pre_end = static_cast<int>(pre_pool_.size());
    u.eff_end = static_cast<int>(eff_pool_.size());
    unary_.push_back(u);
  };
  for (int i = 0; i < task.numOperators(); ++i) {
    const Operator& o = task.op(i);
    const Cost cost = adjustedCost(o.cost, cost_type);
    if (!o.add.empty()) add(o.precondition, o.add, cost, i);
    for (const ConditionalEffect& e : o.conditional)
      if (e.is_add) add(sortedUnion(o.precondition, e.condition), {e.atom}, cost, i);
  }
  // precondition_of_ as one array in order of the unary operators per atom (counting sort).
  precondition_of_begin_.assign(static_cast<std::size_t>(task.numAtoms()) + 1, 0);
  for (int p : pre_pool_) ++precondition_of_begin_[static_cast<std::size_t>(p) + 1];
  for (int a = 0; a < task.numAtoms(); ++a)
    precondition_of_begin_[a + 1] += precondition_of_begin_[a];
  precondition_of_.resize(pre_pool_.size());
  std::vector<int> fill(precondition_of_begin_.begin(), precondition_of_begin_.end() - 1);
  for (int u = 0; u < static_cast<int>(unary_.size()); ++u) {
    if (unary_[u].pre_begin == unary_[u].pre_end) no_precondition_.push_back(u);
    for (int i = unary_[u].pre_begin; i < unary_[u].pre_end; ++i)
      precondition_of_[fill[pre_pool_[i]]++] = u;
    initial_counters_.push_back({unary_[u].cost, unary_[u].pre_end - unary_[u].pre_begin});
  }
  atom_cost_.resize(task.numAtoms());
  supporter_.resize(task.numAtoms());
  marked_atom_.resize(task.numAtoms());
  counters_.resize(unary_.size());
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

// Inlined into the exploration loop: a call per fired operator costs as much as its effects.
[[gnu::always_inline]] inline void RelaxationHeuristic::fire(int u, Cost value) {
  const UnaryOperator& op = unary_[u];
  const int* const end = eff_pool_.data() + op.eff_end;
  for (const int* e = eff_pool_.data() + op.eff_begin; e != end; ++e)
    if (value < atom_cost_[*e]) {
      atom_cost_[*e] = value;
      supporter_[*e] = u;
      queue_->push(value, *e);
    }
}

bool RelaxationHeuristic::explore(const PackedWord* state) {
  std::fill(atom_cost_.begin(), atom_cost_.end(), kDeadEnd);
  std::fill(supporter_.begin(), supporter_.end(), -1);
  std::copy(initial_counters_.begin(), initial_counters_.end(), counters_.begin());
  queue_->clear();
  for (int w = 0; w < wordsForAtoms(task_.numAtoms()); ++w)
    for (PackedWord bits = state[w]; bits != 0; bits &= bits - 1) {
      const int a = w * kBitsPerWord + std::countr_zero(bits);
      atom_cost_[a] = 0;
      queue_->push(0, a);
    }
  for (int u : no_precondition_) fire(u, unary_[u].cost);
  if (kind_ == RelaxationKind::kMax)
    propagate<true>();
  else
    propagate<false>();
  for (int g : task_.goal())
    if (atom_cost_[g] == kDeadEnd) return false;
  return true;
}

template <bool kIsMax>
void RelaxationHeuristic::propagate() {
  detail::BucketQueue& queue = *queue_;
  int goals_left = static_cast<int>(task_.goal().size());
  for (int g : task_.goal()) marked_atom_[g] = 1;  // temporarily: "is a goal not yet popped"
  while (!queue.empty()) {
    const auto [c, a] = queue.pop();
    if (c > atom_cost_[a]) continue;
    if (marked_atom_[a]) {
      marked_atom_[a] = 0;
      if (--goals_left == 0) break;  // every goal has its final cost (Fast Downward stops here)
    }
    const int* const end = precondition_of_.data() + precondition_of_begin_[a + 1];
    for (const int* it = precondition_of_.data() + precondition_of_begin_[a]; it != end; ++it) {
      const int u = *it;
      Counter& k = counters_[u];
      // Atoms pop in non-decreasing cost, so the last precondition popped has the maximum cost.
      // h_add saturates at kCostCap (it doubles along chains of AND preconditions); c <= kCostCap,
      // so min(cost, kCostCap - c) + c cannot overflow.
      if constexpr (kIsMax) {
        if (--k.unsatisfied == 0) fire(u, saturatingAdd(unary_[u].cost, c));
      } else {
        k.cost = std::min(k.cost, kCostCap - c) + c;
        if (--k.unsatisfied == 0) fire(u, k.cost);
      }
    }
  }
  for (int g : task_.goal()) marked_atom_[g] = 0;
}

bool RelaxationHeuristic::applicable(int u, int op, const PackedWord* state) const {
  for (int i = unary_[u].pre_begin; i < unary_[u].pre_end; ++i)
    if (!testAtom(state, pre_pool_[i])) return false;
  for (int p : task_.op(op).negative_precondition)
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
    std::vector<int>& stack = stack_;
    stack.assign(task_.goal().begin(), task_.goal().end());
    touched_.clear();
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      if (marked_atom_[a]) continue;
      marked_atom_[a] = 1;
      touched_.push_back(a);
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
      stack.insert(stack.end(), pre_pool_.begin() + unary_[u].pre_begin,
                   pre_pool_.begin() + unary_[u].pre_end);
    }
    for (int a : touched_) marked_atom_[a] = 0;
    for (int op : relaxed_plan_) marked_op_[op] = 0;
  }
  return h;
}

}  // namespace tamp::pddl

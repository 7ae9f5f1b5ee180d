#include "tamp/pddl/heuristics/lmcut_heuristic.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <functional>

#include "bucket_queue.h"

namespace tamp::pddl {

namespace {
/// One clock read per this many cuts: a cut costs microseconds even on small tasks.
constexpr int kCutsPerInterruptionCheck = 8;
}  // namespace

LmCutHeuristic::LmCutHeuristic(const GroundTask& task, CostType cost_type)
    : task_(task),
      cost_type_(cost_type),
      init_atom_(task.numAtoms()),
      goal_atom_(task.numAtoms() + 1),
      queue_(std::make_unique<detail::BucketQueue>()) {
  const int atoms = task.numAtoms() + 2;
  for (int i = 0; i < task.numOperators(); ++i) {
    const Operator& o = task.op(i);
    auto pre = [&](std::vector<int> p) {
      std::sort(p.begin(), p.end());
      p.erase(std::unique(p.begin(), p.end()), p.end());
      if (p.empty()) p.push_back(init_atom_);
      return p;
    };
    if (!o.add.empty()) relaxed_.push_back({pre(o.precondition), o.add, i});
    for (const ConditionalEffect& e : o.conditional) {
      if (!e.is_add) continue;
      std::vector<int> p = o.precondition;
      p.insert(p.end(), e.condition.begin(), e.condition.end());
      relaxed_.push_back({pre(p), {e.atom}, i});
    }
  }
  std::vector<int> goal = task.goal();
  if (goal.empty()) goal.push_back(init_atom_);
  relaxed_.push_back({goal, {goal_atom_}, -1});
  precondition_of_.resize(atoms);
  achievers_.resize(atoms);
  relaxed_of_op_.resize(task.numOperators());
  for (int r = 0; r < static_cast<int>(relaxed_.size()); ++r) {
    for (int p : relaxed_[r].precondition) precondition_of_[p].push_back(r);
    for (int e : relaxed_[r].effects) achievers_[e].push_back(r);
    if (relaxed_[r].op >= 0) relaxed_of_op_[relaxed_[r].op].push_back(r);
  }
  cost_.resize(task.numOperators());
  for (const Operator& o : task.operators()) base_cost_.push_back(adjustedCost(o.cost, cost_type));
  for (const RelaxedOperator& r : relaxed_)
    initial_relaxed_cost_.push_back(r.op < 0 ? 0 : base_cost_[r.op]);
  relaxed_cost_ = initial_relaxed_cost_;
  hmax_.resize(atoms);
  supporter_.resize(relaxed_.size());
  supported_head_.resize(atoms);
  supporter_cost_.resize(relaxed_.size());
  supported_next_.resize(relaxed_.size());
  supported_prev_.resize(relaxed_.size());
  unsatisfied_.resize(relaxed_.size());
  for (const RelaxedOperator& r : relaxed_)
    precondition_count_.push_back(static_cast<int>(r.precondition.size()));
  zone_.resize(atoms);
  in_cut_.resize(task.numOperators());
}

LmCutHeuristic::~LmCutHeuristic() = default;

void LmCutHeuristic::computeHmax(const PackedWord* state) {
  std::fill(hmax_.begin(), hmax_.end(), kDeadEnd);
  detail::BucketQueue& queue = *queue_;
  queue.clear();
  hmax_[init_atom_] = 0;
  queue.push(0, init_atom_);
  for (int w = 0; w < wordsForAtoms(task_.numAtoms()); ++w)
    for (PackedWord bits = state[w]; bits != 0; bits &= bits - 1) {
      const int a = w * kBitsPerWord + std::countr_zero(bits);
      hmax_[a] = 0;
      queue.push(0, a);
    }
  std::copy(precondition_count_.begin(), precondition_count_.end(), unsatisfied_.begin());
  std::fill(supporter_.begin(), supporter_.end(), -1);
  std::fill(supported_head_.begin(), supported_head_.end(), -1);
  while (!queue.empty()) {
    const auto [c, a] = queue.pop();
    if (c > hmax_[a]) continue;
    // No early stop at the goal: the cut argument needs the supporter of every operator
    // applicable in the relaxation, not only of those cheaper than the goal.
    for (int r : precondition_of_[a]) {
      if (--unsatisfied_[r] != 0) continue;
      // The last precondition to pop has the maximal h_max: it is the supporter (ties: pop order).
      supporter_[r] = a;
      supporter_cost_[r] = c;
      link(r, a);
      const Cost value = c + relaxed_cost_[r];
      for (int e : relaxed_[r].effects)
        if (value < hmax_[e]) {
          hmax_[e] = value;
          queue_->push(value, e);
        }
    }
  }
}

void LmCutHeuristic::updateHmax(const std::vector<int>& cut) {
  queue_->clear();
  for (int op : cut)
    for (int r : relaxed_of_op_[op]) {
      relaxed_cost_[r] = cost_[op];
      if (supporter_[r] < 0) continue;
      const Cost value = hmax_[supporter_[r]] + relaxed_cost_[r];
      for (int e : relaxed_[r].effects)
        if (value < hmax_[e]) {
          hmax_[e] = value;
          queue_->push(value, e);
        }
    }
  propagate();
}

void LmCutHeuristic::propagate() {
  while (!queue_->empty()) {
    const auto [c, a] = queue_->pop();
    if (c > hmax_[a]) continue;
    // Only an operator whose supporter (maximal precondition) became cheaper can change; its
    // new supporter is the maximum over its preconditions (as in Fast Downward).
    for (int r = supported_head_[a], next = 0; r >= 0; r = next) {
      next = supported_next_[r];  // r may move to another atom's list
      // The old supporter is kept on ties (as in Fast Downward), and the effects can only improve
      // if the maximum fell.
      // No precondition can exceed the old maximum (costs only fall): the first that reaches it
      // is the new supporter, and the scan can stop there.
      const Cost old_cost = supporter_cost_[r];
      int best = a;
      Cost best_cost = c;
      for (int p : relaxed_[r].precondition)
        if (hmax_[p] > best_cost) {
          best = p;
          best_cost = hmax_[p];
          if (best_cost == old_cost) break;
        }
      if (best != a) {
        unlink(r, a);
        link(r, best);
        supporter_[r] = best;
      }
      if (best_cost == old_cost) continue;
      supporter_cost_[r] = best_cost;
      const Cost value = best_cost + cost(relaxed_[r]);
      for (int e : relaxed_[r].effects)
        if (value < hmax_[e]) {
          hmax_[e] = value;
          queue_->push(value, e);
        }
    }
  }
}

Cost LmCutHeuristic::evaluate(const PackedWord* state) {
  landmarks_ = 0;
  if (!task_.goalReachable()) return kDeadEnd;
  std::copy(base_cost_.begin(), base_cost_.end(), cost_.begin());
  std::copy(initial_relaxed_cost_.begin(), initial_relaxed_cost_.end(), relaxed_cost_.begin());
  computeHmax(state);
  if (hmax_[goal_atom_] == kDeadEnd) return kDeadEnd;
  const Cost initial_hmax = hmax_[goal_atom_];
  Cost h = 0;
  std::vector<int> stack, cut;
  while (hmax_[goal_atom_] != 0) {
    // 1. Goal zone: atoms from which the goal is reached by zero-cost supporter chains.
    std::fill(zone_.begin(), zone_.end(), kUnreached);
    int* const zone = zone_.data();
    const int* const supporter = supporter_.data();
    const Cost* const relaxed_cost = relaxed_cost_.data();
    zone[goal_atom_] = kGoalZone;
    stack.assign(1, goal_atom_);
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int r : achievers_[a]) {
        if (relaxed_cost[r] != 0) continue;
        const int s = supporter[r];
        if (s >= 0 && zone[s] != kGoalZone) {
          zone[s] = kGoalZone;
          stack.push_back(s);
        }
      }
    }
    // 2. Forward from the state through supporters, stopping at the goal zone: the cut.
    stack.clear();
    cut.clear();
    auto reach = [&](int a) {
      if (zone[a] == kUnreached) {
        zone[a] = kBeforeGoalZone;
        stack.push_back(a);
      }
    };
    reach(init_atom_);
    for (int w = 0; w < wordsForAtoms(task_.numAtoms()); ++w)
      for (PackedWord bits = state[w]; bits != 0; bits &= bits - 1)
        reach(w * kBitsPerWord + std::countr_zero(bits));
    const int* const next = supported_next_.data();
    while (!stack.empty()) {
      const int a = stack.back();
      stack.pop_back();
      for (int r = supported_head_[a]; r >= 0; r = next[r]) {
        for (int e : relaxed_[r].effects) {
          if (zone[e] == kGoalZone) {
            const int op = relaxed_[r].op;
            assert(op >= 0);
            if (!in_cut_[op]) {
              in_cut_[op] = 1;
              cut.push_back(op);
            }
          } else {
            reach(e);
          }
        }
      }
    }
    assert(!cut.empty());
    if (cut.empty()) break;  // cannot happen for hmax > 0; guards against an endless loop
    Cost cut_cost = kDeadEnd;
    for (int op : cut) cut_cost = std::min(cut_cost, cost_[op]);
    assert(cut_cost > 0);
    for (int op : cut) {
      cost_[op] -= cut_cost;
      in_cut_[op] = 0;
    }
    h += cut_cost;
    updateHmax(cut);
    // A cut is the unit of work that can be repeated thousands of times on a large task; the
    // scratch arrays are all reset by the next evaluation, so it may end here.
    if (++landmarks_ % kCutsPerInterruptionCheck == 0) checkInterruption();
  }
  // In STRIPS the sum of the cuts is >= h_max (Helmert & Domshlak). With conditional effects the
  // shared cost of an operator can be used up by one of its effects, so the sum may fall below
  // h_max (seen on clutter-conditional); both are admissible, so their maximum is.
  // Both stay below the sum of all operator costs along a chain, far from kDeadEnd.
  return std::max(h, initial_hmax);
}

}  // namespace tamp::pddl

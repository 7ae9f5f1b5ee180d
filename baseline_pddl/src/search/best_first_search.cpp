#include "tamp/pddl/search/best_first_search.h"

#include <algorithm>
#include <cassert>
#include <new>

#include "alternation_open_list.h"
#include "limit_checker.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/state_registry.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {

namespace {

constexpr unsigned char kNew = 0, kOpen = 1, kClosed = 2, kDead = 3;

/// Lazy search: (parent state, operator); eager search: (state, -1). `g` is the g of the
/// state the entry leads to when it was inserted (eager: stale entries are skipped).
struct Entry {
  int state;
  int op;
  Cost g;
};

class BestFirstSearch {
 public:
  BestFirstSearch(const GroundTask& task, const std::vector<Heuristic*>& heuristics,
                  const std::vector<Heuristic*>& preferred, const SearchOptions& options)
      : task_(task),
        heuristics_(heuristics),
        options_(options),
        limits_(options.limits),
        registry_(task),
        successors_(task),
        open_(static_cast<int>(heuristics.size()), options.preferred_operators),
        weight_(options.algorithm == SearchAlgorithm::kGreedy ? 0 : std::max(options.weight, 0)),
        reopen_(options.reopen_closed && options.algorithm != SearchAlgorithm::kGreedy),
        best_h_(heuristics.size(), kInfiniteCost),
        h_(heuristics.size()),
        key_(heuristics.size()) {
    if (heuristics_.empty()) throw PddlError("best-first search needs at least one heuristic");
    if (options.preferred_operators)
      for (Heuristic* h : preferred)
        if (h->providesPreferredOperators()) preferred_.push_back(h);
    for (Heuristic* h : heuristics_)
      if (h->isPathDependent()) path_dependent_.push_back(h);
  }

  SearchResult run() {
    limits_.restart();
    SearchResult result;
    try {
      const detail::InterruptibleEvaluations interruptible(heuristics_, limits_);
      result.status = options_.lazy ? lazy() : eager();
    } catch (const detail::TimeLimitReached&) {
      result.status = SearchStatus::kTimeout;
    } catch (const std::bad_alloc&) {
      open_ = detail::AlternationOpenList<Entry>(0, false);
      result.status = SearchStatus::kMemoryLimit;
    }
    if (result.status == SearchStatus::kSolved) {
      for (int s = goal_id_; parent_[s] >= 0; s = parent_[s]) result.plan.push_back(parent_op_[s]);
      std::reverse(result.plan.begin(), result.plan.end());
      for (int op : result.plan) result.cost += task_.op(op).cost;
    }
    stats_.registered_states = registry_.size();
    stats_.bytes_per_state = registry_.bytesPerState();
    stats_.unpacked_bytes_per_state = registry_.unpackedBytesPerState();
    stats_.state_variables = registry_.packer().numVariables();
    stats_.search_bytes = registry_.memoryBytes() +
                          g_.capacity() * (sizeof(Cost) + sizeof(int) * 2) + status_.capacity() +
                          open_.size() * (sizeof(Entry) + 2 * sizeof(Cost));
    stats_.seconds = limits_.elapsed();
    result.stats = stats_;
    return result;
  }

 private:
  void grow(int id) {
    while (id >= static_cast<int>(g_.size())) {
      g_.push_back(0);
      parent_.push_back(-1);
      parent_op_.push_back(-1);
      status_.push_back(kNew);
    }
  }

  /// Evaluates every heuristic on registered state `id` into h_; false for a dead end.
  bool evaluate(int id, const PackedWord* state) {
    limits_.checkTime();
    ++stats_.evaluated;
    bool alive = true;
    for (std::size_t i = 0; i < heuristics_.size(); ++i) {
      h_[i] = heuristics_[i]->evaluateState(id, state);
      if (h_[i] == Heuristic::kDeadEnd) alive = false;
    }
    return alive;
  }
  /// A new best value of any heuristic (after evaluate()).
  bool progress() {
    bool better = false;
    for (std::size_t i = 0; i < h_.size(); ++i)
      if (h_[i] < best_h_[i]) {
        best_h_[i] = h_[i];
        better = true;
      }
    return better;
  }
  /// The open-list keys for an entry of g-value `g` under the estimates in h_.
  const Cost* keys(Cost g) {
    for (std::size_t i = 0; i < h_.size(); ++i)
      key_[i] = weight_ == 0 ? h_[i] : saturatingAdd(g, saturatingMultiply(h_[i], weight_));
    return key_.data();
  }
  static Cost saturatingMultiply(Cost h, int w) { return h >= kCostCap / w ? kCostCap : h * w; }
  /// The union of the preferred operators of the preferred heuristics (after evaluate()).
  void collectPreferred() {
    preferred_ops_.clear();
    for (Heuristic* h : preferred_)
      for (int op : h->preferredOperators())
        if (!is_preferred_[op]) {
          is_preferred_[op] = 1;
          preferred_ops_.push_back(op);
        }
  }
  void clearPreferred() {
    for (int op : preferred_ops_) is_preferred_[op] = 0;
    preferred_ops_.clear();
  }
  Cost adjusted(int op) const { return adjustedCost(task_.op(op).cost, options_.cost_type); }
  void notifyInitial(int id, const PackedWord* state) {
    for (Heuristic* h : path_dependent_) h->notifyInitialState(id, state);
  }
  void notifyTransition(int parent, int op, int child, const PackedWord* state) {
    for (Heuristic* h : path_dependent_) h->notifyTransition(parent, op, child, state);
  }

  SearchStatus lazy() {
    if (!task_.goalReachable()) return SearchStatus::kUnsolvable;
    is_preferred_.assign(static_cast<std::size_t>(task_.numOperators()), 0);
    std::vector<PackedWord> parent(registry_.wordsPerState()), current(registry_.wordsPerState());
    std::vector<int> applicable;
    int id = registry_.insertInitial(current.data());
    int pred = -1, pred_op = -1;
    Cost g = 0;
    grow(id);
    bool first = true;
    for (;;) {
      const unsigned char status = status_[id];
      const bool reopen = reopen_ && (status == kOpen || status == kClosed) && g < g_[id];
      if (status == kNew || reopen) {
        if (pred < 0)
          notifyInitial(id, current.data());
        else
          notifyTransition(pred, pred_op, id, current.data());
        const bool alive = evaluate(id, current.data());
        if (first) {
          stats_.initial_h = h_[0];
          first = false;
        }
        if (alive) {
          if (reopen) ++stats_.reopened;
          g_[id] = g;
          parent_[id] = pred;
          parent_op_[id] = pred_op;
          status_[id] = kClosed;
          if (successors_.isGoal(current.data())) {
            goal_id_ = id;
            return SearchStatus::kSolved;
          }
          if (progress() && pred >= 0) open_.boost(options_.boost);
          collectPreferred();
          successors_.applicable(current.data(), applicable);
          for (int op : applicable) {
            const Cost child_g = g + adjusted(op);
            open_.insert({id, op, child_g}, keys(child_g), is_preferred_[op] != 0);
          }
          stats_.generated += static_cast<long long>(applicable.size());
          clearPreferred();
          ++stats_.expanded;
          if (const auto limit = limits_.check(stats_.expanded)) return *limit;
        } else {
          status_[id] = kDead;
          ++stats_.dead_ends;
        }
      }
      // Fetch the next state: apply the entry's operator to its parent.
      if (open_.empty()) return SearchStatus::kUnsolvable;
      const Entry e = open_.pop();
      registry_.unpack(e.state, parent.data());
      successors_.apply(e.op, parent.data(), current.data());
      id = registry_.insert(current.data()).first;
      grow(id);
      pred = e.state;
      pred_op = e.op;
      g = g_[pred] + adjusted(e.op);
    }
  }

  void push(int id, Cost g, bool preferred) {
    open_.insert({id, -1, g}, keys(g), preferred);
    status_[id] = kOpen;
  }

  SearchStatus eager() {
    if (!task_.goalReachable()) return SearchStatus::kUnsolvable;
    is_preferred_.assign(static_cast<std::size_t>(task_.numOperators()), 0);
    std::vector<PackedWord> state(registry_.wordsPerState()), child(registry_.wordsPerState());
    std::vector<int> applicable;
    const int init = registry_.insertInitial(state.data());
    grow(init);
    notifyInitial(init, state.data());
    const bool alive = evaluate(init, state.data());
    stats_.initial_h = h_[0];
    if (!alive) return SearchStatus::kUnsolvable;
    progress();
    push(init, 0, true);
    while (!open_.empty()) {
      const Entry e = open_.pop();
      const int id = e.state;
      if (status_[id] != kOpen || e.g > g_[id]) continue;  // closed, dead or stale
      status_[id] = kClosed;
      ++stats_.expanded;
      if (const auto limit = limits_.check(stats_.expanded)) return *limit;
      registry_.unpack(id, state.data());
      if (successors_.isGoal(state.data())) {
        goal_id_ = id;
        return SearchStatus::kSolved;
      }
      if (!preferred_.empty()) {
        // The preferred operators of the expanded state: evaluate it again, as Fast Downward.
        for (Heuristic* h : preferred_) h->evaluateState(id, state.data());
        collectPreferred();
      }
      successors_.applicable(state.data(), applicable);
      for (int op : applicable) {
        successors_.apply(op, state.data(), child.data());
        ++stats_.generated;
        const auto [cid, is_new] = registry_.insert(child.data());
        grow(cid);
        if (status_[cid] == kDead) continue;
        notifyTransition(id, op, cid, child.data());
        const Cost g = g_[id] + adjusted(op);
        const bool preferred = is_preferred_[op] != 0;
        if (is_new) {
          g_[cid] = g;
          parent_[cid] = id;
          parent_op_[cid] = op;
          if (!evaluate(cid, child.data())) {
            status_[cid] = kDead;
            ++stats_.dead_ends;
            continue;
          }
          if (progress()) open_.boost(options_.boost);
          push(cid, g, preferred);
        } else if (g < g_[cid] && (status_[cid] == kOpen || reopen_)) {
          if (status_[cid] == kClosed) ++stats_.reopened;
          g_[cid] = g;
          parent_[cid] = id;
          parent_op_[cid] = op;
          evaluate(cid, child.data());  // path-dependent estimates may have changed
          push(cid, g, preferred);
        }
      }
      clearPreferred();
    }
    return SearchStatus::kUnsolvable;
  }

  const GroundTask& task_;
  std::vector<Heuristic*> heuristics_;
  std::vector<Heuristic*> preferred_;
  std::vector<Heuristic*> path_dependent_;
  SearchOptions options_;
  detail::LimitChecker limits_;  // before the registry: its set-up (state packing) is timed too
  StateRegistry registry_;
  SuccessorGenerator successors_;
  detail::AlternationOpenList<Entry> open_;
  int weight_;
  bool reopen_;
  std::vector<Cost> best_h_, h_, key_;
  std::vector<Cost> g_;
  std::vector<int> parent_, parent_op_;
  std::vector<unsigned char> status_;
  std::vector<char> is_preferred_;
  std::vector<int> preferred_ops_;
  int goal_id_ = -1;
  SearchStatistics stats_;
};

}  // namespace

SearchResult bestFirstSearch(const GroundTask& task, const std::vector<Heuristic*>& heuristics,
                             const std::vector<Heuristic*>& preferred,
                             const SearchOptions& options) {
  try {
    return BestFirstSearch(task, heuristics, preferred, options).run();
  } catch (const std::bad_alloc&) {
    SearchResult result;
    result.status = SearchStatus::kMemoryLimit;
    return result;
  }
}

}  // namespace tamp::pddl

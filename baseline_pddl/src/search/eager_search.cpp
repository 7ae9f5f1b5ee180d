#include "tamp/pddl/search/eager_search.h"

#include <algorithm>
#include <new>
#include <queue>

#include "limit_checker.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/search/best_first_search.h"
#include "tamp/pddl/state_registry.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {

SearchAlgorithm parseSearchAlgorithm(const std::string& name) {
  if (name == "astar") return SearchAlgorithm::kAStar;
  if (name == "gbfs") return SearchAlgorithm::kGreedy;
  if (name == "ucs") return SearchAlgorithm::kUniformCost;
  if (name == "wastar") return SearchAlgorithm::kWeightedAStar;
  throw PddlError("unknown search '" + name + "'; expected astar, gbfs, ucs or wastar");
}

namespace {

struct OpenEntry {
  Cost key1;
  Cost key2;
  long long seq;  ///< insertion counter: FIFO among equal keys
  int id;
  Cost g;  ///< g at insertion; stale entries (g > current g) are skipped
  bool operator>(const OpenEntry& o) const {
    if (key1 != o.key1) return key1 > o.key1;
    if (key2 != o.key2) return key2 > o.key2;
    return seq > o.seq;
  }
};

constexpr unsigned char kNew = 0, kOpen = 1, kClosed = 2, kDead = 3;

class EagerSearch {
 public:
  EagerSearch(const GroundTask& task, Heuristic* h, const SearchOptions& o)
      : task_(task),
        heuristic_(h),
        options_(o),
        limits_(o.limits),
        registry_(task),
        successors_(task) {}

  SearchResult run() {
    limits_.restart();
    SearchResult result;
    try {
      const detail::InterruptibleEvaluations interruptible(
          heuristic_ ? std::vector<Heuristic*>{heuristic_} : std::vector<Heuristic*>{}, limits_);
      result.status = search();
    } catch (const detail::TimeLimitReached&) {
      result.status = SearchStatus::kTimeout;
    } catch (const std::bad_alloc&) {
      // Release the big arrays first so that reporting does not fail as well.
      open_ = {};
      result.status = SearchStatus::kMemoryLimit;
    }
    if (result.status == SearchStatus::kSolved) {
      for (int s = goal_id_; parent_[s] >= 0; s = parent_[s]) result.plan.push_back(parent_op_[s]);
      std::reverse(result.plan.begin(), result.plan.end());
      result.cost = g_[goal_id_];
    }
    stats_.registered_states = registry_.size();
    stats_.bytes_per_state = registry_.bytesPerState();
    stats_.unpacked_bytes_per_state = registry_.unpackedBytesPerState();
    stats_.state_variables = registry_.packer().numVariables();
    stats_.search_bytes = registry_.memoryBytes() +
                          g_.capacity() * (sizeof(Cost) * 2 + sizeof(int) * 2) + status_.capacity();
    stats_.seconds = limits_.elapsed();
    result.stats = stats_;
    return result;
  }

 private:
  Cost evaluate(const PackedWord* state) {
    if (!heuristic_ || options_.algorithm == SearchAlgorithm::kUniformCost) return 0;
    limits_.checkTime();
    ++stats_.evaluated;
    return heuristic_->evaluate(state);
  }

  void push(int id) {
    Cost k1 = 0, k2 = 0;
    switch (options_.algorithm) {
      case SearchAlgorithm::kAStar:
        k1 = saturatingAdd(g_[id], h_[id]);
        k2 = h_[id];
        break;
      case SearchAlgorithm::kGreedy:
        k1 = h_[id];
        break;
      case SearchAlgorithm::kUniformCost:
      case SearchAlgorithm::kWeightedAStar:  // bestFirstSearch
        k1 = g_[id];
        break;
    }
    open_.push({k1, k2, seq_++, id, g_[id]});
    status_[id] = kOpen;
  }

  void grow(int id) {
    if (id < static_cast<int>(g_.size())) return;
    g_.push_back(0);
    h_.push_back(0);
    parent_.push_back(-1);
    parent_op_.push_back(-1);
    status_.push_back(kNew);
  }

  SearchStatus search() {
    if (!task_.goalReachable()) return SearchStatus::kUnsolvable;
    std::vector<PackedWord> parent(registry_.wordsPerState()), child(registry_.wordsPerState());
    const int init = registry_.insertInitial(parent.data());
    grow(init);
    h_[init] = evaluate(parent.data());
    stats_.initial_h = h_[init];
    if (h_[init] == Heuristic::kDeadEnd) return SearchStatus::kUnsolvable;
    push(init);
    std::vector<int> applicable;
    const bool reopen = options_.reopen_closed && options_.algorithm != SearchAlgorithm::kGreedy;
    while (!open_.empty()) {
      const OpenEntry top = open_.top();
      open_.pop();
      const int id = top.id;
      if (status_[id] == kClosed || top.g > g_[id]) continue;  // stale entry
      status_[id] = kClosed;
      if (const auto limit = limits_.check(++stats_.expanded)) return *limit;
      registry_.unpack(id, parent.data());
      if (successors_.isGoal(parent.data())) {
        goal_id_ = id;
        return SearchStatus::kSolved;
      }
      successors_.applicable(parent.data(), applicable);
      for (int op : applicable) {
        successors_.apply(op, parent.data(), child.data());
        ++stats_.generated;
        const auto [cid, is_new] = registry_.insert(child.data());
        const Cost g = g_[id] + task_.op(op).cost;
        if (is_new) {
          grow(cid);
          g_[cid] = g;
          parent_[cid] = id;
          parent_op_[cid] = op;
          h_[cid] = evaluate(child.data());
          if (h_[cid] == Heuristic::kDeadEnd) {
            status_[cid] = kDead;
            ++stats_.dead_ends;
            continue;
          }
          push(cid);
        } else if (status_[cid] != kDead && g < g_[cid]) {
          if (status_[cid] == kClosed) {
            if (!reopen) continue;
            ++stats_.reopened;
          }
          g_[cid] = g;
          parent_[cid] = id;
          parent_op_[cid] = op;
          push(cid);
        }
      }
    }
    return SearchStatus::kUnsolvable;
  }

  const GroundTask& task_;
  Heuristic* heuristic_;
  SearchOptions options_;
  detail::LimitChecker limits_;  // before the registry: its set-up (state packing) is timed too
  StateRegistry registry_;
  SuccessorGenerator successors_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
  std::vector<Cost> g_, h_;
  std::vector<int> parent_, parent_op_;
  std::vector<unsigned char> status_;
  long long seq_ = 0;
  int goal_id_ = -1;
  SearchStatistics stats_;
};

}  // namespace

SearchResult eagerSearch(const GroundTask& task, Heuristic* heuristic,
                         const SearchOptions& options) {
  const bool satisficing = options.lazy || options.preferred_operators ||
                           options.algorithm == SearchAlgorithm::kWeightedAStar ||
                           options.cost_type != CostType::kNormal ||
                           (heuristic && heuristic->isPathDependent());
  if (satisficing && heuristic && options.algorithm != SearchAlgorithm::kUniformCost)
    return bestFirstSearch(task, {heuristic}, {heuristic}, options);
  try {
    return EagerSearch(task, heuristic, options).run();
  } catch (const std::bad_alloc&) {  // setting up the registry ran out; run() catches the rest
    SearchResult result;
    result.status = SearchStatus::kMemoryLimit;
    return result;
  }
}

}  // namespace tamp::pddl

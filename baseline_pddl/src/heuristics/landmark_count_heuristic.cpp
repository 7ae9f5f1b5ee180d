#include "tamp/pddl/heuristics/landmark_count_heuristic.h"

#include <algorithm>

namespace tamp::pddl {

namespace {
constexpr int kWordBits = 64;
bool testBit(const std::uint64_t* set, int i) {
  return (set[i / kWordBits] >> (i % kWordBits)) & 1u;
}
void setBit(std::uint64_t* set, int i) {
  set[i / kWordBits] |= std::uint64_t{1} << (i % kWordBits);
}
void clearBit(std::uint64_t* set, int i) {
  set[i / kWordBits] &= ~(std::uint64_t{1} << (i % kWordBits));
}
}  // namespace

LandmarkCountHeuristic::LandmarkCountHeuristic(const GroundTask& task, CostType cost_type,
                                               bool preferred_operators)
    : task_(task),
      cost_type_(cost_type),
      preferred_operators_(preferred_operators),
      graph_(task),
      successors_(task),
      words_(std::max(1, (graph_.size() + kWordBits - 1) / kWordBits)),
      scratch_past_(static_cast<std::size_t>(words_)),
      scratch_future_(static_cast<std::size_t>(words_)) {
  for (const LandmarkGraph::Landmark& l : graph_.landmarks()) {
    Cost c = l.achievers.empty() ? 0 : kInfiniteCost;
    for (int o : l.achievers) c = std::min(c, adjustedCost(task.op(o).cost, cost_type));
    min_cost_.push_back(c);
  }
}

std::string LandmarkCountHeuristic::name() const {
  return cost_type_ == CostType::kNormal ? "lmcount" : "lmcount(" + toString(cost_type_) + ")";
}

void LandmarkCountHeuristic::ensure(int id) {
  const std::size_t needed = static_cast<std::size_t>(id + 1);
  if (initialized_.size() >= needed) return;
  // New states start at "everything past, nothing future", the neutral element of the meet over
  // paths; the first transition into a state sets exactly its path's values.
  const std::size_t size = std::max(needed, initialized_.size() * 2);
  const std::size_t old = initialized_.size();
  initialized_.resize(size, 0);
  status_.resize(size * 2 * static_cast<std::size_t>(words_));
  for (std::size_t s = old; s < size; ++s) {
    Word* p = past(static_cast<int>(s));
    std::fill(p, p + words_, ~Word{0});
    std::fill(p + words_, p + 2 * words_, Word{0});
  }
}

void LandmarkCountHeuristic::progressOrders(const PackedWord* state, const Word* past,
                                            Word* future) const {
  const auto& lms = graph_.landmarks();
  for (int id = 0; id < graph_.size(); ++id) {
    const LandmarkGraph::Landmark& l = lms[id];
    const bool now = testAtom(state, l.atom);
    if (!now && l.is_goal) setBit(future, id);
    if (!now && testBit(past, id))
      for (int child : l.greedy_necessary_children)
        if (!testBit(past, child)) {
          setBit(future, id);
          break;
        }
    if (!testBit(past, id))
      for (int child : l.reasonable_children) setBit(future, child);
  }
}

void LandmarkCountHeuristic::statusOfState(const PackedWord* state, Word* p, Word* f) const {
  std::fill(p, p + words_, Word{0});
  std::fill(f, f + words_, Word{0});
  const auto& lms = graph_.landmarks();
  for (int l = 0; l < graph_.size(); ++l) {
    if (testAtom(state, lms[l].atom))
      setBit(p, l);
    else
      setBit(f, l);
  }
  progressOrders(state, p, f);
}

void LandmarkCountHeuristic::notifyInitialState(int id, const PackedWord* state) {
  ensure(id);
  Word* p = past(id);
  Word* f = future(id);
  statusOfState(state, p, f);
  initialized_[static_cast<std::size_t>(id)] = 1;
}

void LandmarkCountHeuristic::notifyTransition(int parent_id, int /*op*/, int child_id,
                                              const PackedWord* child) {
  if (parent_id == child_id) return;
  ensure(std::max(parent_id, child_id));
  const Word* pp = past(parent_id);
  const Word* pf = future(parent_id);
  Word* np = scratch_past_.data();
  Word* nf = scratch_future_.data();
  std::copy(pp, pp + words_, np);
  std::copy(pf, pf + words_, nf);
  const auto& lms = graph_.landmarks();
  for (int l = 0; l < graph_.size(); ++l)
    if (testAtom(child, lms[l].atom)) {
      setBit(np, l);
      clearBit(nf, l);
    }
  progressOrders(child, np, nf);
  // Meet with what other paths gave the state: past ∩, future ∪.
  Word* cp = past(child_id);
  Word* cf = future(child_id);
  for (int w = 0; w < words_; ++w) {
    cp[w] &= np[w];
    cf[w] |= nf[w];
  }
  initialized_[static_cast<std::size_t>(child_id)] = 1;
}

Cost LandmarkCountHeuristic::value(const PackedWord* state, const Word* future) {
  preferred_.clear();
  if (!task_.goalReachable()) return kDeadEnd;
  Cost h = 0;
  for (int l = 0; l < graph_.size(); ++l)
    if (testBit(future, l)) h = saturatingAdd(h, min_cost_[l]);
  if (preferred_operators_ && h > 0) {
    successors_.applicable(state, applicable_);
    for (int op : applicable_) {
      const Operator& o = task_.op(op);
      auto useful = [&](int atom) {
        const int l = graph_.landmarkOf(atom);
        return l >= 0 && testBit(future, l) && !testAtom(state, atom);
      };
      bool preferred = std::any_of(o.add.begin(), o.add.end(), useful);
      for (const ConditionalEffect& e : o.conditional) {
        if (preferred) break;
        if (!e.is_add || !useful(e.atom)) continue;
        preferred = std::all_of(e.condition.begin(), e.condition.end(),
                                [&](int c) { return testAtom(state, c); }) &&
                    std::none_of(e.negative_condition.begin(), e.negative_condition.end(),
                                 [&](int c) { return testAtom(state, c); });
      }
      if (preferred) preferred_.push_back(op);
    }
  }
  return h;
}

Cost LandmarkCountHeuristic::evaluateState(int id, const PackedWord* state) {
  ensure(id);
  if (!initialized_[static_cast<std::size_t>(id)]) notifyInitialState(id, state);
  return value(state, future(id));
}

Cost LandmarkCountHeuristic::evaluate(const PackedWord* state) {
  Word* p = scratch_past_.data();
  Word* f = scratch_future_.data();
  statusOfState(state, p, f);
  return value(state, f);
}

}  // namespace tamp::pddl

#include "tamp/domains/hanoi/hanoi_knowledge_base.h"

#include <algorithm>
#include <functional>

namespace tamp::domains::hanoi {

std::vector<Primitive> MovePlan::primitives() const {
  std::vector<Primitive> plan{{PrimitiveKind::kPick, arm, move.from}};
  if (hand_over) plan.push_back({PrimitiveKind::kHandOver, arm, move.from});
  plan.push_back({PrimitiveKind::kPlace, hand_over ? otherArm(arm) : arm, move.to});
  return plan;
}

namespace {

// The way to make `move` in `state`, the best first (HanoiKnowledgeBase::planFor).
std::optional<MovePlan> planIn(
    const HanoiGeometry& geometry, const HanoiState& state, Move move,
    const std::function<int(const HanoiState&, const Primitive&)>& slack) {
  if (!state.handsFree() || !state.legal(move)) return std::nullopt;
  std::optional<MovePlan> best;
  int best_slack = -1;
  for (const bool hand_over : {false, true}) {
    for (const Arm arm : {Arm::kLeft, Arm::kRight}) {
      MovePlan plan{move, arm, hand_over};
      HanoiState scratch = state;
      int worst = HanoiGeometry::kNever;
      bool feasible = true;
      for (const Primitive& p : plan.primitives()) {
        if (!scratch.possible(p) || !geometricallyFeasible(geometry, scratch, p)) {
          feasible = false;
          break;
        }
        worst = std::min(worst, slack(scratch, p));
        scratch.apply(p);
      }
      if (feasible && worst > best_slack) {
        best = plan;
        best_slack = worst;
      }
    }
    if (best) return best;  // a direct move before any hand-over
  }
  return best;
}

HanoiState after(HanoiState state, const MovePlan& plan) {
  for (const Primitive& p : plan.primitives()) state.apply(p);
  return state;
}

}  // namespace

HanoiKnowledgeBase::HanoiKnowledgeBase(const HanoiGeometry& geometry, const HanoiState& start,
                                       int start_rod, int goal_rod, MovePolicy policy)
    : geometry_(geometry),
      state_(start),
      start_rod_(start_rod),
      goal_rod_(goal_rod),
      policy_(policy) {
  last_seen_[state_.key()] = 0;
  visits_[state_.key()] = 1;
}

std::uint64_t HanoiKnowledgeBase::perceive(const HanoiState& reading) {
  if (reading == state_) return configurations_;
  if (reading.handsFree() && !state_.handsFree()) {
    // A disk was placed: one move completed.
    ++moves_made_;
    smallest_moved_last_ = state_.held(Arm::kLeft) == 0 || state_.held(Arm::kRight) == 0;
    selected_.reset();
  }
  state_ = reading;
  last_seen_[state_.key()] = ++configurations_;
  ++visits_[state_.key()];
  return configurations_;
}

int HanoiKnowledgeBase::clearance(const HanoiState& state, const Primitive& p) const {
  if (p.kind == PrimitiveKind::kHandOver) return HanoiGeometry::kNever;
  const int level = p.kind == PrimitiveKind::kPick ? state.height(p.rod) - 1 : state.height(p.rod);
  const int size = p.kind == PrimitiveKind::kPick ? *state.top(p.rod) : *state.held(p.arm);
  int slack = HanoiGeometry::kNever;
  for (int o = 0; o < kRods; ++o)
    if (o != p.rod)
      slack =
          std::min(slack, geometry_.blockingHeight(p.arm, p.rod, level, size, o) - state.height(o));
  return slack;
}

std::optional<MovePlan> HanoiKnowledgeBase::planFor(Move move) const {
  return planIn(geometry_, state_, move,
                [this](const HanoiState& s, const Primitive& p) { return clearance(s, p); });
}

double HanoiKnowledgeBase::policyCost(const MovePlan& plan) const {
  switch (policy_) {
    case MovePolicy::kSchedule:
      return plan.move == scheduleMove(state_, start_rod_, goal_rod_, smallest_moved_last_) ? 0.0
                                                                                            : 1.0;
    case MovePolicy::kOracle:
      return plan.move == oracleMove(state_, goal_rod_) ? 0.0 : 1.0;
    case MovePolicy::kUniform: {
      const auto seen = last_seen_.find(after(state_, plan).key());
      if (seen == last_seen_.end()) return 0.0;
      // The more recently seen, the dearer: a least-recently-visited walk.
      const double age = static_cast<double>(configurations_ - seen->second);
      return 1.0 + 1.0 / (1.0 + age);
    }
    case MovePolicy::kLookahead: {
      // Lexicographic: the recursive solution's length from where the move leads (plus one when
      // the oracle's move there has no motion), then the fewer actions (a hand-over costs two).
      const HanoiState next = after(state_, plan);
      double ahead = static_cast<double>(movesToGoal(next, goal_rod_));
      if (const auto then = oracleMove(next, goal_rod_)) {
        const auto slack = [this](const HanoiState& s, const Primitive& p) {
          return clearance(s, p);
        };
        if (!planIn(geometry_, next, *then, slack)) ahead += 1.0;
      }
      // Configurations seen before cost more each time: with blocking, the shortest way of the
      // unblocked puzzle may lead back where the run has been.
      const auto seen = visits_.find(next.key());
      const double revisits = seen == visits_.end() ? 0.0 : static_cast<double>(seen->second);
      return 4.0 * (ahead + 2.0 * revisits) + (plan.hand_over ? 2.0 : 1.0);
    }
  }
  return 0.0;
}

std::array<double, 6> HanoiKnowledgeBase::moveCosts() const {
  std::array<double, 6> costs{};
  for (std::size_t i = 0; i < kMoves.size(); ++i) {
    const auto plan = planFor(kMoves[i]);
    costs[i] = plan ? policyCost(*plan) : kInfeasible;
  }
  return costs;
}

bool HanoiKnowledgeBase::blockedNow(Arm arm, int rod) const {
  if (!geometry_.reaches(arm, rod)) return false;  // out of reach: not blocked, never there
  const std::array<int, kRods> heights{state_.height(0), state_.height(1), state_.height(2)};
  if (state_.handsFree()) {
    const auto top = state_.top(rod);
    return top && !geometry_.approachFree(arm, rod, state_.height(rod) - 1, *top, heights);
  }
  const auto disk = state_.held(Arm::kLeft) ? state_.held(Arm::kLeft) : state_.held(Arm::kRight);
  const auto onto = state_.top(rod);
  if (onto && *onto < *disk) return false;  // illegal, not blocked
  return !geometry_.approachFree(arm, rod, state_.height(rod), *disk, heights);
}

bool HanoiKnowledgeBase::learn(const HanoiObstruction& obstruction) {
  const Primitive& p = obstruction.primitive;
  if (p.kind == PrimitiveKind::kHandOver || !blockedNow(p.arm, p.rod)) return false;
  ++learned_;
  return true;
}

}  // namespace tamp::domains::hanoi

#include "tamp/domains/hanoi/hanoi_knowledge_base.h"

#include <algorithm>
#include <deque>
#include <functional>
#include <limits>

namespace tamp::domains::hanoi {

std::vector<Primitive> MovePlan::primitives() const {
  std::vector<Primitive> plan;
  if (!picked) plan.push_back({PrimitiveKind::kPick, arm, move.from});
  if (hand_over) plan.push_back({PrimitiveKind::kHandOver, arm, move.from});
  plan.push_back({PrimitiveKind::kPlace, hand_over ? otherArm(arm) : arm, move.to});
  return plan;
}

namespace {

HanoiState after(HanoiState state, const MovePlan& plan) {
  for (const Primitive& p : plan.primitives()) state.apply(p);
  return state;
}

std::optional<Arm> holder(const HanoiState& state) {
  for (const Arm arm : {Arm::kLeft, Arm::kRight})
    if (state.held(arm)) return arm;
  return std::nullopt;
}

constexpr std::uint32_t kUnmapped = std::numeric_limits<std::uint32_t>::max();

// A configuration with the hands free is where each disk is: disk k's rod is its k-th base-3
// digit.
std::size_t configurationIndex(const HanoiState& state) {
  std::size_t index = 0;
  for (int r = 0; r < kRods; ++r)
    for (const int disk : state.rod(r)) {
      std::size_t digit = static_cast<std::size_t>(r);
      for (int k = 0; k < disk; ++k) digit *= kRods;
      index += digit;
    }
  return index;
}

HanoiState configurationAt(int disks, std::size_t index) {
  std::array<std::vector<int>, kRods> rods;
  std::vector<int> rod_of(static_cast<std::size_t>(disks));
  for (int k = 0; k < disks; ++k, index /= kRods)
    rod_of[static_cast<std::size_t>(k)] = static_cast<int>(index % kRods);
  for (int k = disks - 1; k >= 0; --k)  // bottom to top: the largest first
    rods[static_cast<std::size_t>(rod_of[static_cast<std::size_t>(k)])].push_back(k);
  return HanoiState(disks, std::move(rods), std::nullopt, std::nullopt);
}

std::string infeasibilityKey(const HanoiState& state, Grip grip, const Primitive& p) {
  // A hand-over's unused rod is not in it; the grip only with a disk in a hand.
  return state.key() + '|' + (state.handsFree() ? "" : toString(grip)) + '|' + toString(p);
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
  for (const Arm arm : {Arm::kLeft, Arm::kRight})
    for (int rod = 0; rod < kRods; ++rod)
      ever_blocked_ = ever_blocked_ || geometry_.everBlocked(arm, rod);
}

std::uint64_t HanoiKnowledgeBase::perceive(const HanoiState& reading) {
  if (reading == state_) return configurations_;
  if (reading.handsFree() && !state_.handsFree()) {
    // A disk was placed: one move completed, unless it was put back where it was picked from.
    if (reading == beforePick()) {
      ++put_backs_;
    } else {
      ++moves_made_;
      smallest_moved_last_ = state_.held(Arm::kLeft) == 0 || state_.held(Arm::kRight) == 0;
    }
    selected_.reset();
  }
  if (state_.handsFree() && !reading.handsFree())
    for (int r = 0; r < kRods; ++r)
      if (reading.height(r) < state_.height(r)) held_from_ = r;
  if (!reading.handsFree()) grip_ = gripIn(reading);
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

bool HanoiKnowledgeBase::knownInfeasible(const HanoiState& state, const Primitive& p,
                                         Grip grip) const {
  if (infeasible_.empty()) return false;  // the common case: no key to build
  return infeasible_.count(infeasibilityKey(state, grip, p)) > 0;
}

bool HanoiKnowledgeBase::feasible(const HanoiState& state, Grip grip, const Primitive& p) const {
  return geometricallyFeasible(geometry_, state, p) && !knownInfeasible(state, p, grip);
}

Grip HanoiKnowledgeBase::gripIn(const HanoiState& state) const {
  if (state == state_) return grip_;
  if (state_.handsFree()) return Grip::kPicked;
  // Held by the other arm than in state_: handed over since (one disk in a hand at a time).
  return holder(state) == holder(state_) ? grip_ : Grip::kTaken;
}

std::optional<MovePlan> HanoiKnowledgeBase::planIn(const HanoiState& state, Move move) const {
  const std::optional<Arm> holding = holder(state);
  if (holding) {
    // Only the held disk's move goes on, from where it was picked (state_'s disk only), or it is
    // put back there (move.to == move.from).
    const auto onto = state.top(move.to);
    if (move.from != held_from_ || (onto && *onto < *state.held(*holding))) return std::nullopt;
  } else if (!state.legal(move)) {
    return std::nullopt;
  }
  std::optional<MovePlan> best;
  int best_slack = -1;
  for (const bool hand_over : {false, true}) {
    for (const Arm arm : {Arm::kLeft, Arm::kRight}) {
      if (holding && arm != *holding) continue;
      MovePlan plan{move, arm, hand_over, holding.has_value()};
      HanoiState scratch = state;
      std::optional<Grip> grip = gripIn(state);
      int worst = HanoiGeometry::kNever;
      bool ok = true;
      for (const Primitive& p : plan.primitives()) {
        if (!scratch.possible(p) || !feasible(scratch, *grip, p)) {
          ok = false;
          break;
        }
        worst = std::min(worst, clearance(scratch, p));
        scratch.apply(p);
        grip = gripAfter(grip, p);
      }
      if (ok && worst > best_slack) {
        best = plan;
        best_slack = worst;
      }
    }
    if (best) return best;  // a direct move before any hand-over
  }
  return best;
}

std::optional<MovePlan> HanoiKnowledgeBase::planFor(Move move) const {
  return planIn(state_, move);
}

HanoiState HanoiKnowledgeBase::beforePick() const {
  HanoiState state = state_;
  if (const auto arm = holder(state_)) state.apply({PrimitiveKind::kPlace, *arm, held_from_});
  return state;
}

void HanoiKnowledgeBase::mapMovesToGoal() const {
  const int n = state_.disks();
  std::size_t count = 1;
  for (int k = 0; k < n; ++k) count *= kRods;
  moves_to_goal_.assign(count, kUnmapped);
  const HanoiState goal(n, goal_rod_);
  moves_to_goal_[configurationIndex(goal)] = 0;
  std::deque<std::size_t> open{configurationIndex(goal)};
  for (; !open.empty(); open.pop_front()) {
    const HanoiState here = configurationAt(n, open.front());
    const std::uint32_t moves = moves_to_goal_[open.front()] + 1;
    // Every configuration one move before `here`: the top disk of rod `to` came from `from`.
    for (int to = 0; to < kRods; ++to)
      for (int from = 0; from < kRods; ++from) {
        if (from == to || !here.legal(Move{to, from})) continue;
        HanoiState before = here;
        before.apply({PrimitiveKind::kPick, Arm::kLeft, to});
        before.apply({PrimitiveKind::kPlace, Arm::kLeft, from});
        const std::size_t index = configurationIndex(before);
        if (moves_to_goal_[index] != kUnmapped || !planIn(before, Move{from, to})) continue;
        moves_to_goal_[index] = moves;
        open.push_back(index);
      }
  }
  mapped_ = true;
}

std::optional<std::uint64_t> HanoiKnowledgeBase::knownMovesToGoal(
    const HanoiState& hands_free) const {
  if (hands_free.disks() > kMaxMappedDisks || (!ever_blocked_ && infeasible_.empty()))
    return std::nullopt;
  if (!mapped_) mapMovesToGoal();
  const std::uint32_t moves = moves_to_goal_[configurationIndex(hands_free)];
  if (moves == kUnmapped) return std::nullopt;
  return moves;
}

bool HanoiKnowledgeBase::forgetWhenCutOff() {
  if (infeasible_.empty() || configurations_ == reconsidered_at_) return false;
  const HanoiState from = beforePick();
  if (from.disks() > kMaxMappedDisks || knownMovesToGoal(from)) return false;
  reconsidered_at_ = configurations_;
  std::unordered_set<std::string> learned;
  learned.swap(infeasible_);
  mapped_ = false;
  if (!ever_blocked_ || knownMovesToGoal(from)) {
    failed_executions_ = ExecutionFailures{};
    ++forgotten_;
    return true;
  }
  infeasible_.swap(learned);  // the derived facts alone leave no way: nothing to forget
  mapped_ = false;
  return false;
}

double HanoiKnowledgeBase::policyCost(const MovePlan& held_plan) const {
  // A move under way (the disk held) costs what it cost before its pick.
  const HanoiState from = beforePick();
  MovePlan plan = held_plan;
  plan.picked = false;
  switch (policy_) {
    case MovePolicy::kSchedule:
      return plan.move == scheduleMove(from, start_rod_, goal_rod_, smallest_moved_last_) ? 0.0
                                                                                          : 1.0;
    case MovePolicy::kOracle:
      return plan.move == oracleMove(from, goal_rod_) ? 0.0 : 1.0;
    case MovePolicy::kUniform: {
      const auto seen = last_seen_.find(after(from, plan).key());
      if (seen == last_seen_.end()) return 0.0;
      // The more recently seen, the dearer: a least-recently-visited walk.
      const double age = static_cast<double>(configurations_ - seen->second);
      return 1.0 + 1.0 / (1.0 + age);
    }
    case MovePolicy::kLookahead: {
      // Lexicographic: the fewest moves to the goal from where the move leads, then the fewer
      // actions (a hand-over costs two). Where a move can lack a plan, the fewest the KB knows
      // a plan of every move for (the map); a move to where no known way leads, while one
      // leads from here, is dearer than any that leads on. Otherwise (no map, or no known way
      // from here either) the recursive solution's length, plus one when the oracle's move
      // there has no motion (blocking knowledge).
      const HanoiState next = after(from, plan);
      const double actions = plan.hand_over ? 2.0 : 1.0;
      if (knownMovesToGoal(from)) {
        // The map changes only with what is learned, so following it makes no cycle: no
        // revisit cost (it would send the run off a way around that goes back where it was).
        const auto known = knownMovesToGoal(next);
        return 4.0 * (known ? static_cast<double>(*known)
                            : static_cast<double>(moves_to_goal_.size())) +
               actions;
      }
      double ahead = static_cast<double>(movesToGoal(next, goal_rod_));
      if (const auto then = oracleMove(next, goal_rod_))
        if (!planIn(next, *then)) ahead += 1.0;
      // Configurations seen before cost more each time: with blocking, the shortest way of the
      // unblocked puzzle may lead back where the run has been.
      const auto seen = visits_.find(next.key());
      const double revisits = seen == visits_.end() ? 0.0 : static_cast<double>(seen->second);
      return 4.0 * (ahead + 2.0 * revisits) + actions;
    }
  }
  return 0.0;
}

double HanoiKnowledgeBase::putBackCost(int rod) const {
  const auto plan = planFor(Move{rod, rod});
  return plan ? policyCost(*plan) : kInfeasible;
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
  if (state_.handsFree()) {
    const Primitive pick{PrimitiveKind::kPick, arm, rod};
    return state_.top(rod) && !feasible(state_, grip_, pick);
  }
  const auto disk = state_.held(Arm::kLeft) ? state_.held(Arm::kLeft) : state_.held(Arm::kRight);
  const auto onto = state_.top(rod);
  if (onto && *onto < *disk) return false;  // illegal, not blocked
  // By the arm holding the disk, or by the other one after the hand-over: when that is known to
  // fail, the other arm's place is blocked too (the encoding has no blocked hand-over).
  HanoiState placing = state_;
  Grip grip = grip_;
  if (!placing.held(arm)) {
    const Primitive hand_over{PrimitiveKind::kHandOver, otherArm(arm), rod};
    if (!placing.possible(hand_over) || !feasible(placing, grip, hand_over)) return true;
    placing.apply(hand_over);
    grip = Grip::kTaken;
  }
  return !feasible(placing, grip, {PrimitiveKind::kPlace, arm, rod});
}

bool HanoiKnowledgeBase::saidNow(const HanoiState& configuration, Grip grip,
                                 const Primitive& p) const {
  if (p.kind == PrimitiveKind::kHandOver) return false;
  if (configuration == state_) return blockedNow(p.arm, p.rod);
  // The place after a pick from here by the same arm (a pick simulated with its place): the
  // problem's (no-place ...) of that top disk (hanoi_problem_writer.cpp).
  if (p.kind != PrimitiveKind::kPlace || !state_.handsFree() || grip != Grip::kPicked) return false;
  for (int from = 0; from < kRods; ++from) {
    const Primitive pick{PrimitiveKind::kPick, p.arm, from};
    if (!state_.possible(pick)) continue;
    HanoiState held = state_;
    held.apply(pick);
    if (held == configuration) return knownInfeasible(configuration, p, grip);
  }
  return false;
}

bool HanoiKnowledgeBase::learn(const HanoiObstruction& obstruction) {
  const Primitive& p = obstruction.primitive;
  const Grip grip = obstruction.grip.value_or(gripIn(obstruction.configuration));
  const bool news = infeasible_.insert(infeasibilityKey(obstruction.configuration, grip, p)).second;
  if (news) mapped_ = false;  // the map of the moves to the goal is made again when asked
  if (!news && !saidNow(obstruction.configuration, grip, p)) return false;
  ++learned_;
  return true;
}

void HanoiKnowledgeBase::executionFailed(const HanoiState& before, const Primitive& p, bool drawn) {
  const Grip grip = gripIn(before);
  if (!drawn && failed_executions_.failed(infeasibilityKey(before, grip, p)))
    learn({p, before, grip});
  deselect();
}

}  // namespace tamp::domains::hanoi

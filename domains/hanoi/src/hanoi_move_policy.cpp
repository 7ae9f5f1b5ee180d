#include "tamp/domains/hanoi/hanoi_move_policy.h"

#include <vector>

namespace tamp::domains::hanoi {

const char* toString(MovePolicy policy) {
  switch (policy) {
    case MovePolicy::kSchedule:
      return "schedule";
    case MovePolicy::kOracle:
      return "oracle";
    case MovePolicy::kUniform:
      return "uniform";
    case MovePolicy::kLookahead:
      return "lookahead";
  }
  return "?";
}

std::optional<MovePolicy> parseMovePolicy(const std::string& name) {
  for (MovePolicy p :
       {MovePolicy::kSchedule, MovePolicy::kOracle, MovePolicy::kUniform, MovePolicy::kLookahead})
    if (name == toString(p)) return p;
  return std::nullopt;
}

const char* movePolicyChoices() {
  return "schedule, oracle, uniform or lookahead";
}

namespace {

// The rod each disk is on (every disk on a rod).
std::vector<int> rodsOfDisks(const HanoiState& state) {
  std::vector<int> rod_of(static_cast<std::size_t>(state.disks()), -1);
  for (int r = 0; r < kRods; ++r)
    for (int disk : state.rod(r)) rod_of[static_cast<std::size_t>(disk)] = r;
  return rod_of;
}

}  // namespace

std::uint64_t movesToGoal(const HanoiState& state, int goal) {
  // Disk k not on its target costs moving the smaller ones aside (2^k - 1 once they are
  // stacked there) plus its own move; the smaller ones' target becomes the third rod.
  const std::vector<int> rod_of = rodsOfDisks(state);
  std::uint64_t moves = 0;
  int target = goal;
  for (int k = state.disks() - 1; k >= 0; --k) {
    const int r = rod_of[static_cast<std::size_t>(k)];
    if (r == target) continue;
    moves += std::uint64_t{1} << k;  // its move plus 2^k - 1 for the smaller ones after it
    target = kRods - r - target;
  }
  return moves;
}

std::optional<Move> oracleMove(const HanoiState& state, int goal) {
  const std::vector<int> rod_of = rodsOfDisks(state);
  std::optional<Move> move;
  int target = goal;
  for (int k = state.disks() - 1; k >= 0; --k) {
    const int r = rod_of[static_cast<std::size_t>(k)];
    if (r == target) continue;
    move = Move{r, target};  // the smallest disk off its target moves first
    target = kRods - r - target;
  }
  return move;
}

std::optional<Move> scheduleMove(const HanoiState& state, int start, int goal,
                                 bool smallest_moved_last) {
  const int other = kRods - start - goal;
  // The cycle of the smallest disk.
  std::array<int, kRods> next{};
  if (state.disks() % 2 == 0) {
    next[static_cast<std::size_t>(start)] = other;
    next[static_cast<std::size_t>(other)] = goal;
    next[static_cast<std::size_t>(goal)] = start;
  } else {
    next[static_cast<std::size_t>(start)] = goal;
    next[static_cast<std::size_t>(goal)] = other;
    next[static_cast<std::size_t>(other)] = start;
  }
  int smallest_rod = -1;
  for (int r = 0; r < kRods; ++r)
    if (state.top(r) == 0) smallest_rod = r;
  if (smallest_rod < 0) return std::nullopt;
  if (!smallest_moved_last) return Move{smallest_rod, next[static_cast<std::size_t>(smallest_rod)]};
  for (const Move m : kMoves)
    if (m.from != smallest_rod && m.to != smallest_rod && state.legal(m)) return m;
  return std::nullopt;
}

}  // namespace tamp::domains::hanoi

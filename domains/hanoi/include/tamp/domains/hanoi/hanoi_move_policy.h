#pragma once
// How the knowledge base grounds the costs of the Hanoi graph's move choices (the select_move_ij
// hyper-arcs, cost 0 in the spec): the graph-net search then takes the cheapest feasible move, so
// the move is chosen by the graph's costs, not by a script. Illegal moves and moves without a
// motion are infeasible whatever the policy (the knowledge base refuses them).
//
// - schedule: the classic iterative rule. The smallest disk moves cyclically (start -> other ->
//   goal for an even number of disks, start -> goal -> other for odd), every other move is the
//   only legal move not involving it. 2^n - 1 moves when every move it chooses is feasible.
//   After a move it did not choose (one it chose was blocked) it goes on by the same rule, which
//   no longer guarantees the optimum (nor the goal: the network's depth limit ends such a run).
// - oracle: the recursive solution's next move from the current configuration (the largest disk
//   not on its target decides; the paper's ROS code accepted only this move). 2^n - 1 moves
//   when nothing is blocked; recomputed from wherever a deviation leads, so it keeps heading for
//   the goal by the shortest unblocked-world path.
// - uniform: every legal move costs the same, what the graph alone knows; with only that, the
//   cheapest-first search undoes its last move forever, so the knowledge base's history breaks the
//   ties: a move back into a configuration already seen costs more the more recently it was seen
//   (a least-recently-visited walk over the configurations). It reaches the goal whenever the
//   feasible configurations connect it to the start, with no bound better than exploring them.
// - lookahead: uses the blocking knowledge. A move is ranked first by the recursive solution's
//   length from the configuration it leads to, plus one when the oracle's move there would have
//   no motion (a stack in the way), plus two for every earlier visit of that configuration (the
//   knowledge base's history), then by its actions (a direct move before a hand-over). With
//   nothing blocked that is the oracle's move (2^n - 1 moves: the shortest way never revisits);
//   with blocking it prefers moves after which the next step is open, and the growing cost of
//   revisits pushes it out of cycles (no bound on the moves).

#include <array>
#include <optional>
#include <string>

#include "tamp/domains/hanoi/hanoi_state.h"

namespace tamp::domains::hanoi {

enum class MovePolicy : std::uint8_t { kSchedule, kOracle, kUniform, kLookahead };
const char* toString(MovePolicy policy);
/// "schedule", "oracle", "uniform" or "lookahead"; nothing otherwise.
std::optional<MovePolicy> parseMovePolicy(const std::string& name);
/// "schedule, oracle, uniform or lookahead".
const char* movePolicyChoices();

/// The six moves in the order of the graph's select_move_ij arcs: 1->2, 1->3, 2->1, 2->3, 3->1,
/// 3->2 (rods 0-based here).
inline constexpr std::array<Move, 6> kMoves{Move{0, 1}, Move{0, 2}, Move{1, 0},
                                            Move{1, 2}, Move{2, 0}, Move{2, 1}};

/// Moves of the recursive solution from `state` (every disk on a rod) to all disks on `goal`.
std::uint64_t movesToGoal(const HanoiState& state, int goal);
/// The recursive solution's next move from `state` to `goal`; nothing at the goal.
std::optional<Move> oracleMove(const HanoiState& state, int goal);
/// The classic iterative rule's move in `state` (header comment); `smallest_moved_last`: the
/// previous move moved disk 0. Nothing when no move is legal.
std::optional<Move> scheduleMove(const HanoiState& state, int start, int goal,
                                 bool smallest_moved_last);

}  // namespace tamp::domains::hanoi

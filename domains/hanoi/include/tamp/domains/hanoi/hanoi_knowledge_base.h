#pragma once
// The Knowledge Base of the Hanoi domain (paper 6.1.2): the configuration as perceived, its
// history, and the facts derived from the geometric scene (hanoi_geometry.h) that ground the
// graph's symbolic choices. It answers, for the current configuration: which moves are legal and
// have a motion, the best arm to move a disk (computed at run time, as in the paper: an arm that
// picks it and places it directly, else one that picks it and hands it over to the other arm,
// which places it), which approaches stacks block now, and the cost of each move under the run's
// move policy (hanoi_move_policy.h). Both planners read this one KB; in the symbolic world
// perception is exact.
//
// What the motion level finds is learned here, for both loops alike: a primitive without motion
// in a configuration (an in-the-loop query that found none, or an execution that failed there
// kExecutionTries times for want of a motion; a failure the failure model drew teaches nothing)
// is known infeasible there from then on (until what was learned closes every way to the goal:
// forgetWhenCutOff); a place or hand-over of a held disk for the grip it is
// held in only (picked by that arm, or taken in a hand-over: another hold, with which the place
// is tried again). The best arm of a move, the move
// costs and the PDDL problem's `(blocked ?a ?r)` all leave it out, so the next graph or the next
// plan takes the other arm, a hand-over or another move. A failed place or hand-over leaves the
// disk in a hand: the move of that disk from the rod it came from goes on from there
// (MovePlan::picked), or the disk is put back on that rod (a plan of the move rod -> same rod),
// the way out when no other place of it has a motion.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "tamp/domains/execution_failures.h"
#include "tamp/domains/hanoi/hanoi_geometry.h"
#include "tamp/domains/hanoi/hanoi_move_policy.h"
#include "tamp/domains/hanoi/hanoi_state.h"
#include "tamp/domains/hanoi/symbolic_hanoi_world.h"

namespace tamp::domains::hanoi {

/// How one move is carried out: `arm` picks from move.from; with a hand-over the other arm
/// places on move.to. move.from == move.to only for a held disk put back (picked).
struct MovePlan {
  Move move;
  Arm arm = Arm::kLeft;
  bool hand_over = false;
  /// `arm` holds the disk already (its place or hand-over failed): no pick.
  bool picked = false;
  bool operator==(const MovePlan&) const = default;
  /// The primitives: pick (unless picked), (hand-over,) place.
  std::vector<Primitive> primitives() const;
};

class HanoiKnowledgeBase {
 public:
  HanoiKnowledgeBase(const HanoiGeometry& geometry, const HanoiState& start, int start_rod,
                     int goal_rod, MovePolicy policy);

  /// Scene perception's new reading: a new configuration id when anything moved.
  std::uint64_t perceive(const HanoiState& reading);
  std::uint64_t configuration() const { return configurations_; }
  const HanoiState& state() const { return state_; }
  int goalRod() const { return goal_rod_; }
  bool goalReached() const { return state_.handsFree() && state_.allOn(goal_rod_); }
  const HanoiGeometry& geometry() const { return geometry_; }
  MovePolicy policy() const { return policy_; }
  /// Moves completed (a disk placed on another rod than it was picked from).
  std::size_t movesMade() const { return moves_made_; }
  /// The rod the held disk was picked from (meaningless with the hands free).
  int heldFrom() const { return held_from_; }
  /// How the held disk is held: picked by the arm holding it, or taken in a hand-over
  /// (meaningless with the hands free).
  Grip grip() const { return grip_; }
  /// Held disks put back on the rod they were picked from (not moves).
  std::size_t putBacks() const { return put_backs_; }

  /// The best way to make `move` now (legal, every primitive with a motion as far as the KB
  /// knows: the derived facts and what it learned): a direct move before a hand-over; among
  /// equals the arm whose approaches keep the most clearance to the blocking heights. With a disk
  /// in a hand, only the move of that disk from the rod it was picked from, by the arm holding
  /// it; Move{r, r}, r that rod: the disk put back (by the arm holding it, or by the other one
  /// after a hand-over). Nothing when the move is illegal or has no motion.
  std::optional<MovePlan> planFor(Move move) const;
  /// The policy's cost of each of kMoves now; kInfeasible for moves without a plan.
  static constexpr double kInfeasible = 1e6;
  std::array<double, 6> moveCosts() const;
  /// The policy's cost of putting the held disk back on `rod` (where it leads: the configuration
  /// before its pick); kInfeasible without a plan (hands free, another rod, no motion).
  double putBackCost(int rod) const;

  /// The move the live graph selected (select_move_ij) and its plan; cleared when it is placed
  /// or an execution failed.
  void select(const MovePlan& plan) { selected_ = plan; }
  void deselect() { selected_.reset(); }
  const std::optional<MovePlan>& selected() const { return selected_; }

  /// Whether `arm`'s approach to `rod` is blocked now: to pick the rod's top disk when both hands
  /// are free, to place the held disk otherwise (by the arm holding it, or by the other one
  /// after a hand-over, blocked when that hand-over is known to fail): the PDDL problem's
  /// `(blocked ?a ?r)`, from the derived facts and what the KB learned. Only for rods the arm
  /// reaches (HanoiGeometry::reaches): the others are out of reach, not blocked.
  bool blockedNow(Arm arm, int rod) const;
  /// What the motion level found: the primitive is infeasible in that configuration from now on,
  /// for a held disk in that grip only (the obstruction's, or the one the disk is held in now:
  /// after a hand-over the place is tried again with the taker's hold). True when planning again
  /// can give something else: it is news, or the problem written from the KB now says it (a PDDL
  /// plan that came back to a known obstruction, in this configuration or in the place after a
  /// pick from here); false otherwise.
  bool learn(const HanoiObstruction& obstruction);
  /// An execution of `p` from `before` failed: the move selected is dropped (the next graph
  /// selects again, from what perception reads). `drawn`: the failure model drew it (an
  /// actuation error), which says nothing about the motion: nothing is learned, the next try
  /// draws again. Otherwise it found no motion, and after kExecutionTries such failures in that
  /// configuration and grip `p` is learned as an obstruction there.
  static constexpr int kExecutionTries = ExecutionFailures::kTries;
  void executionFailed(const HanoiState& before, const Primitive& p, bool drawn = false);
  /// Whether `p` is known to have no motion in `state` (learned, not derived), the held disk in
  /// `grip` (not read with the hands free).
  bool knownInfeasible(const HanoiState& state, const Primitive& p,
                       Grip grip = Grip::kPicked) const;
  /// When what was learned leaves no way from the configuration (before the held disk's pick)
  /// to the goal that the KB knows a motion of every move for, and the derived facts alone
  /// leave one: forgets what was learned (a query or execution without motion may be its
  /// samples' chance; the motion level is asked again, with others). At most once per
  /// configuration perceived; only where the KB keeps a map (kMaxMappedDisks). True when it
  /// forgot. Without it a policy walks the configurations still open until its limit.
  bool forgetWhenCutOff();
  /// How many times forgetWhenCutOff() forgot.
  std::size_t forgotten() const { return forgotten_; }
  /// Obstructions learned that planning again can avoid (learn() returned true; failed
  /// executions included).
  std::size_t obstructionsLearned() const { return learned_; }

 private:
  double policyCost(const MovePlan& plan) const;
  /// Lookahead: the fewest moves from the configuration `hands_free` to the goal, each move
  /// with a plan as far as the KB knows (the derived facts and what it learned); nothing when
  /// no known way leads there or the KB keeps no map of the configurations (below).
  std::optional<std::uint64_t> knownMovesToGoal(const HanoiState& hands_free) const;
  /// Breadth-first from the goal over every configuration with the hands free (3^n), kept
  /// until something more is learned. Only where a move can lack a plan (a blocking height, or
  /// something learned) and n <= kMaxMappedDisks; elsewhere movesToGoal is exact or the map
  /// too large for a move's cost.
  static constexpr int kMaxMappedDisks = 10;
  void mapMovesToGoal() const;
  int clearance(const HanoiState& state, const Primitive& p) const;
  /// The way to make `move` in `state`, the best first (planFor).
  std::optional<MovePlan> planIn(const HanoiState& state, Move move) const;
  /// Whether `p` has a motion in `state`, the held disk in `grip`, as far as the KB knows.
  bool feasible(const HanoiState& state, Grip grip, const Primitive& p) const;
  /// The grip of the disk held in `state`: a configuration of the move under way since the KB
  /// perceived (grip_ there; picked after a pick, taken after a hand-over).
  Grip gripIn(const HanoiState& state) const;
  /// The configuration before the held disk was picked (state_ when the hands are free).
  HanoiState beforePick() const;
  /// Whether the problem written now says that `p` has no motion in `configuration`, the held
  /// disk in `grip`: `(blocked ...)` of this configuration, or `(no-place ...)` of a place after
  /// a pick from here.
  bool saidNow(const HanoiState& configuration, Grip grip, const Primitive& p) const;

  const HanoiGeometry& geometry_;
  HanoiState state_;
  int start_rod_, goal_rod_;
  MovePolicy policy_;
  std::uint64_t configurations_ = 0;
  std::size_t moves_made_ = 0;
  std::size_t put_backs_ = 0;
  bool smallest_moved_last_ = false;
  std::optional<MovePlan> selected_;
  std::unordered_map<std::string, std::uint64_t> last_seen_;  // configuration key -> id
  std::unordered_map<std::string, std::uint64_t> visits_;     // configuration key -> times seen
  int held_from_ = 0;                           ///< the rod the held disk was picked from
  Grip grip_ = Grip::kPicked;                   ///< how the held disk is held
  std::unordered_set<std::string> infeasible_;  ///< learned: configuration key, grip, primitive
  ExecutionFailures failed_executions_;         ///< by the same keys
  std::size_t learned_ = 0;
  bool ever_blocked_ = false;  ///< some stack height blocks some approach (derived facts)
  /// knownMovesToGoal by configuration index (hanoi_knowledge_base.cpp); kUnmapped: no way.
  mutable std::vector<std::uint32_t> moves_to_goal_;
  mutable bool mapped_ = false;  ///< moves_to_goal_ is of what the KB knows now
  std::uint64_t reconsidered_at_ = ~std::uint64_t{0};  ///< configuration of the last forgetting
  std::size_t forgotten_ = 0;
};

}  // namespace tamp::domains::hanoi

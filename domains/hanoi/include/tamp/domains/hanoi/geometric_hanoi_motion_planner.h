#pragma once
// The in-the-loop simulation of the geometric Hanoi world: whether each primitive of a plan has a
// motion in the configuration it would be executed in (the plan's earlier primitives applied),
// asked of the scene with the disks where that configuration has them (the disks, rods,
// pedestals and table as obstacles, the robot at its start configuration), checked as the
// world's skills check it before they plan their free motion:
// - pick: a rim grasp of the disk at its level with a collision-free IK solution, a pre-grasp in
//   the grasp's IK branch and a straight lift in it until the disk clears the rod's top
//   (geometry's pickGoal, the pick skill's own test);
// - place: a release at a rim grasp of the disk at its level (any of the scene's pitches and
//   rolls: the pick's, or the taker's after a hand-over, are chosen at execution) with an IK
//   branch that rises straight over the rod's top to a valid configuration (geometry's
//   descentGoals, the place skill's own goals);
// - hand-over (in the air): always.
// A plan's first primitive, asked in the configuration the world is in, is asked of the world
// as it is (its simulator's scene, robot and hold: what the skill will see), and the motions
// found are offered to the world (offerPicks, offerPlaces), which executes them. A place right
// after such a pick is asked with the disk held as each of the pick's motions would hold it, the
// robot at the lift's end, for every grasp of the pick that has a motion; the pick motion whose
// place has a descent is offered first, and where none has, the place has no motion (it would
// have none after the pick either: the place asked after the pick asks the same hold). The
// idealised query (any of the scene's holds, the held disk not in the scene, IK from home) is
// optimistic there: it finds descents that no hold of the pick gives, and the disk would be
// picked only for its place to be learned impossible (test_hanoi_offered_motions.cpp). After a
// hand-over (the
// taker's grasp is chosen at execution) the place is asked as above, at any of the scene's
// holds, and again of the world as it is when it comes.
// Each (configuration, primitive) is asked once and counted once (the world's configuration by
// its executions so far); of the world as it is, one without motion is asked a second time,
// with other samples, before it is answered so. The free motions themselves are planned (OMPL) when
// the world executes the primitive; a failure there is learned by the knowledge base
// (hanoi_knowledge_base.h).

#include <array>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "tamp/domains/hanoi/geometric_hanoi_world.h"
#include "tamp/geometry/planning/seed_stream.h"

namespace tamp::domains::hanoi {

class GeometricHanoiMotionPlanner final : public HanoiMotionPlanner {
 public:
  /// `world` must outlive the planner (its scene, robot and seeds; the motions it is offered).
  explicit GeometricHanoiMotionPlanner(GeometricHanoiWorld& world) : world_(world) {}
  int simulate(const std::vector<Primitive>& plan, const HanoiState& state) override;
  std::size_t attempts() const override { return attempts_[0] + attempts_[1]; }
  double seconds() const override { return seconds_[0] + seconds_[1]; }
  std::size_t attempts(Arm arm) const { return attempts_[static_cast<int>(arm)]; }
  double seconds(Arm arm) const { return seconds_[static_cast<int>(arm)]; }
  std::optional<HanoiObstruction> lastObstruction() const override { return obstruction_; }
  /// Queries without motion by primitive: "pick_no_motion", "place_no_motion".
  const std::map<std::string, std::size_t>& failureCounts() const { return failures_; }

 private:
  /// What a query found: whether there is a motion, and for one asked of the world as it is, the
  /// motions (pick: pickGoal's, `preferred` first when offered; place: the descents).
  struct Answer {
    bool motion = false;
    std::vector<geometry::PickMotion> picks;
    std::size_t preferred = 0;
    std::vector<geometry::DescentGoal> places;
  };
  /// The pick's query (header) in the idealised scene of `state`.
  bool pickMotion(const HanoiState& state, const Primitive& p);
  /// The pick's motions of `disk`, the top of p.rod at `level`, standing at `centre` in `ctx`:
  /// pickGoal's for each rim grasp in turn (the gripper opened in `ctx`, the disk itself an
  /// obstacle), at most `most` of them.
  std::vector<geometry::PickMotion> pickGoals(geometry::PlanningContext& ctx, const Primitive& p,
                                              int disk, int level, const Eigen::Vector3d& centre,
                                              std::size_t most);
  /// The place's query (header) in the idealised scene of `state`, at any hold.
  bool placeMotion(const HanoiState& state, const Primitive& p);
  /// The pick's query of the world as it is: every grasp of the top disk with its pickGoal.
  Answer livePick(const Primitive& p);
  /// The place's query of the world as it is, the disk as the hand holds it.
  Answer livePlace(const Primitive& p);
  /// The place `p` onto `level` after `pick` (found live): the pick motion, by index, after which
  /// it has a descent; nothing when none has.
  std::optional<std::size_t> placeAfter(const Answer& pick, const Primitive& pick_primitive,
                                        const Primitive& p, int level);
  /// The pick's motions offered to the world, the preferred one first.
  void offerPicks(const Primitive& p, const Answer& answer);
  std::mt19937_64 queryRng(std::uint64_t tag) {
    return std::mt19937_64(geometry::SeedStream::mix({world_.seed(), tag, queries_++}));
  }

  GeometricHanoiWorld& world_;
  std::array<std::size_t, 2> attempts_{};
  std::array<double, 2> seconds_{};
  std::optional<HanoiObstruction> obstruction_;
  std::uint64_t queries_ = 0;
  std::unordered_map<std::string, Answer> answers_;  ///< configuration + primitive -> motion
  std::map<std::string, std::size_t> failures_;      ///< queries without motion by kind
};

}  // namespace tamp::domains::hanoi

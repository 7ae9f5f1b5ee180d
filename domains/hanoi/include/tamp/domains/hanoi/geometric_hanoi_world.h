#pragma once
// The `geometric` Hanoi world: the ground truth is geometry's Bullet Simulator with the PR2 of
// hanoi_scene.h (base fixed), the table, rods and pedestals as fixed bodies and the disks as
// movable ones; each primitive is carried out by one of geometry's skills, and the HanoiState the
// loops read is what the simulator shows, checked after every execution.
//
// Primitives:
// - pick(arm, rod): the pick skill with the scene's rim grasps of the top disk (rimGrasps), a
//   grasp kept when its IK branch lifts the disk straight until its bottom clears the rod's top;
//   OMPL to the pre-grasp, the straight approach, the lift.
// - place(arm, rod): the place skill's placeAt on the rod: the disk centred on the rod at its
//   level (turned about its axis so that the tool comes from the arm's shoulder), OMPL to a
//   configuration straight above it over the rod's top, straight down, release; then the
//   retreat skill back to the start configuration.
// A pick or place the motion planner's simulation found motions for in this configuration
// (offerPicks, offerPlaces) executes those: their grasps, IK solutions, lift or descent, with
// OMPL planning only the free motion to them (pickThrough, placeThrough); the skill samples its
// own only when none was offered for this configuration.
// - hand_over(arm): the dual-arm hand-over skill at a point in front of the robot above the rods,
//   the giver's hand turned to its own side of the disk, the taker grasping the rim on its side;
//   then the giver goes back to the start configuration (retreat).
// The disks are simulated as rings around a hole (SimulatorOptions::ring_holes): the rod holds
// a disk on it, and a disk leaves its rod only over the top. Planning sees them as solid
// cylinders and the rods as obstacles (a held disk clears a rod only over its top).
//
// After every execution the simulator is read (readState): every disk upright on a rod at its
// level, the levels of each rod filled from the bottom, no larger disk on a smaller one, or held
// by a hand. Anything else (a disk fallen, knocked off its level, between rods) throws
// HanoiWorldViolation: the run ends there, with what the simulator showed.
//
// Seeds: the OMPL attempts of an execution and its IK samples come from (run seed, n-th
// execution). Failures: the seeded draws of hanoi_failures.h, one per execution (off by
// default): the drawn execution's skill fails where the model says (a pick closes on nothing and
// backs off, a place keeps the disk in the hand before its free motion, a hand-over's taker backs
// off and the giver keeps the disk). Not thread safe (one simulator).

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "tamp/common/deadline.h"
#include "tamp/domains/hanoi/hanoi_failures.h"
#include "tamp/domains/hanoi/hanoi_scene.h"
#include "tamp/domains/hanoi/symbolic_hanoi_world.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/offered_motions.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::domains::hanoi {

/// The simulator shows a configuration the puzzle does not allow (header).
class HanoiWorldViolation : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Motion planning of one arm's executions: its skills' goal IK and OMPL time, and attempts.
struct ArmMotionFigures {
  double seconds = 0.0;
  std::size_t attempts = 0;
  std::size_t executions = 0;
  void count(const geometry::ActionResult& r) {
    seconds += r.planning_time;
    attempts += static_cast<std::size_t>(r.plan_attempts);
  }
};

struct GeometricHanoiOptions {
  double time_limit = 1.0;  ///< s per OMPL attempt (the paper's 1 s)
  int attempts = 3;         ///< OMPL attempts per goal at execution
  Deadline deadline;        ///< the run's overall deadline: no OMPL attempt runs past it
  clutter::FailureModel failures = clutter::FailureModel::none();  ///< drawn failures (header)
};

class GeometricHanoiWorld final : public HanoiWorld {
 public:
  GeometricHanoiWorld(const HanoiScene& scene, const HanoiState& start, std::uint64_t seed,
                      GeometricHanoiOptions options = {});
  ~GeometricHanoiWorld() override;

  bool execute(const Primitive& p) override;
  bool lastFailureDrawn() const override { return last_failure_drawn_; }
  const HanoiState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return failed_; }

  /// The configuration the simulator shows now; throws HanoiWorldViolation (header).
  HanoiState readState() const;
  const geometry::Simulator& simulator() const { return *sim_; }
  const HanoiScene& scene() const { return scene_; }
  std::uint64_t seed() const { return seed_; }
  /// The robot at its start configuration (the idle arm and the one that plans go back there).
  const Eigen::VectorXd& home() const { return home_; }
  /// The shoulder of `arm` at home, where its approaches come from.
  const Eigen::Vector3d& shoulder(Arm arm) const { return shoulders_[static_cast<int>(arm)]; }
  /// Motion figures of `arm`'s executions (a hand-over counts for the giver).
  const ArmMotionFigures& figures(Arm arm) const { return figures_[static_cast<int>(arm)]; }
  /// Failed executions by primitive and cause: "executed_pick_no_plan" (the skill's status,
  /// geometry::actionStatusName), "executed_place_unexpected_configuration" (the skill
  /// succeeded, the simulator shows another configuration than the one expected),
  /// "executed_pick_drawn" (the failure model's draw).
  const std::map<std::string, std::size_t>& failureCauses() const { return failure_causes_; }
  /// The pick motions (pickGoal's: grasp, pre-grasp, lift; best first) the motion planner's
  /// simulation found for pick `p` in the configuration the world is in now: the next execution
  /// of `p` tries them, in this order, instead of sampling its own. Replaces an earlier offer.
  void offerPicks(const Primitive& p, std::vector<geometry::PickMotion> motions) {
    offered_picks_.offer(p, std::move(motions), executions_);
  }
  /// The same for place `p`: the descents (placeAtGoals') its next execution plans to.
  void offerPlaces(const Primitive& p, std::vector<geometry::DescentGoal> goals) {
    offered_places_.offer(p, std::move(goals), executions_);
  }
  std::vector<geometry::PickMotion> offeredPicks() const {
    return offered_picks_.pending(executions_);
  }
  std::vector<geometry::DescentGoal> offeredPlaces() const {
    return offered_places_.pending(executions_);
  }
  /// What the executions carried out from offers, in order (what tests compare with the offers):
  /// per pick, the motions it was given; per place, the goals.
  const std::vector<std::vector<geometry::PickMotion>>& executedPicks() const {
    return executed_picks_;
  }
  const std::vector<std::vector<geometry::DescentGoal>>& executedPlaces() const {
    return executed_places_;
  }
  /// Where a disk is handed over: its centre, in front of the robot above the rods.
  Eigen::Vector3d handOverPoint() const;
  /// The pick skill's options for the top disk at `level` (no grasps: the caller gives them):
  /// the lift in Cartesian steps until the disk's bottom clears the rod's top.
  geometry::PickOptions pickOptions(int level) const;
  /// The place skill's options onto `level`: the straight descent from over the rod's top.
  geometry::PlaceOptions placeOptions(int level) const;
  /// The poses a place of `arm` puts a disk at on `rod` at `level`, held with the tool at
  /// `tool_in_disk` (disk frame): centred on the rod, turned about its axis so that the tool
  /// comes from the arm's shoulder, and by a few offsets either way.
  std::vector<Eigen::Isometry3d> placePoses(Arm arm, int rod, int level,
                                            const Eigen::Vector3d& tool_in_disk) const;
  /// Those of place `p` onto `level` for the disk as `ctx` has it in the arm's hand.
  std::vector<Eigen::Isometry3d> placePoses(const Primitive& p, int level,
                                            const geometry::PlanningContext& ctx) const;

 private:
  ArmMotionFigures& figures(Arm arm) { return figures_[static_cast<int>(arm)]; }
  // `fail`: the failure model drew this execution to fail (header).
  geometry::ActionStatus pick(const Primitive& p, std::mt19937_64& rng, bool fail);
  geometry::ActionStatus place(const Primitive& p, std::mt19937_64& rng, bool fail);
  geometry::ActionStatus handOver(const Primitive& p, std::mt19937_64& rng, bool fail);
  void goHome(Arm arm, std::mt19937_64& rng, geometry::ActionResult& result);
  geometry::MotionOptions motion() const;

  HanoiScene scene_;
  GeometricHanoiOptions options_;
  std::uint64_t seed_;
  HanoiState state_;
  HanoiFailureDraws draws_;
  Eigen::VectorXd home_;
  std::array<Eigen::Vector3d, 2> shoulders_;
  std::unique_ptr<geometry::Simulator> sim_;
  std::uint64_t ompl_seeds_ = 0;  ///< queries seeded so far (the seed of the next one follows)
  std::array<ArmMotionFigures, 2> figures_{};
  std::size_t executions_ = 0;
  std::size_t failed_ = 0;
  bool last_failure_drawn_ = false;
  std::map<std::string, std::size_t> failure_causes_;
  geometry::OfferedMotions<Primitive, geometry::PickMotion> offered_picks_;
  geometry::OfferedMotions<Primitive, geometry::DescentGoal> offered_places_;
  std::vector<std::vector<geometry::PickMotion>> executed_picks_;
  std::vector<std::vector<geometry::DescentGoal>> executed_places_;
};

}  // namespace tamp::domains::hanoi

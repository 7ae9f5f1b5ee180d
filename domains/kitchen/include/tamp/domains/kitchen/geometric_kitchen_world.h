#pragma once
// The geometric kitchen world (paper 6.1.3) on GeometricKitchenScene: the PR2 and the blocks in
// the Bullet simulator, the symbolic KitchenState kept beside it as what the world reports.
//
// Navigation: the base's path planned by OMPL in SE(2) on the floor plan (geometry's
// planBaseMotion) from the base pose now to the area's, then driven in the simulator with both
// arms at home (raised above the furniture). Pick: the pick skill from the base pose reached
// (geometry's pick: side grasps, OMPL to the pre-grasp, approach, grasp, lift), then the arm
// carries the item back to its home posture (when it cannot, the pick fails and the item goes
// back down where it was picked, failing that on another free aside, staging or dishwasher pose
// of the area: an arm left out over the table would be in the way of the other arm and of the
// drive; when no place lets it go, the item stays in the hand, and the state says so). Place: the
// place skill into a small region around the place's point (a radish put back lands within 1.5 cm
// of its initial pose before it settles), then the retreat skill back home (failing that, planned
// home out of its contacts); an arm that still cannot get home fails the place, the item down on
// its spot (the state says so). Every pick, place and drive starts with both arms home: an arm left
// out is planned home first, and the primitive fails, nothing else moved, when it cannot be. Wash,
// cook and wait change the symbolic state only. Each OMPL attempt counts, with its time, for its
// agent (right arm, left arm, base).
//
// Perception: when the world starts and after every execution, the state is read back from the
// simulator: an item standing (within `tolerance`) on another free place that takes it than the
// one the state has it on is on that place now (a radish knocked onto its aside pose is no longer
// in front of its cabbage). Plates and cups are final. An item on no place (knocked between two,
// toppled, fallen) keeps the place the state had: the skills act on where the simulator has it,
// so one still upright is picked where it stands. Then the simulator is compared with the state
// (misplaced()): each item in the hand the state says, or upright on a fixed body within
// `tolerance` of its place's point; the others are lost (KitchenState::lost): nothing is done
// with them, and the table is not set while one is (the goal as the simulator shows it: every
// radish upright within `tolerance` of its initial pose, the cabbages and glasses upright on
// their plates and cups, nothing toppled, fallen or dropped).
//
// Recovery: a block the simulator has lying on one of its long sides on a fixed body of the
// area the base is at (toppled by a neighbour's pick, or found so), the state having it on a
// place, is righted as soon as it is perceived, when the world starts and after every execution,
// before the planner reads the state: an arm with an empty hand (the one on the block's side
// first) picks it from above, square to its faces, and stands it on its end on the place the
// state has for it (geometry's rightBox), then goes home. Nothing about the item changes but its
// pose, so the plan goes on as if it had not toppled; both loops get it alike. A righting that
// fails leaves the item lost (put back down where it was picked, when the place failed).
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/common/deadline.h"
#include "tamp/domains/kitchen/geometric_kitchen_scene.h"
#include "tamp/domains/kitchen/symbolic_kitchen_world.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::domains::kitchen {

struct GeometricKitchenOptions {
  int attempts = 3;         ///< OMPL attempts per motion
  double time_limit = 1.0;  ///< s per attempt (the paper's 1 s)
  Deadline deadline;        ///< the run's: no motion is planned past it
  double tolerance = 0.03;  ///< m: an item this close to its place's point is on it
};

/// Motion planning by agent (Agent order), shared by the world's executions and the in-the-loop
/// simulation: both plan motions.
using KitchenMotionFigures = std::array<AgentFigures, kAgents>;

class GeometricKitchenWorld final : public KitchenWorld {
 public:
  GeometricKitchenWorld(const GeometricKitchenScene& scene, KitchenState start, std::uint64_t seed,
                        KitchenMotionFigures& figures, GeometricKitchenOptions options = {});
  ~GeometricKitchenWorld() override;
  /// Throws std::logic_error for a primitive that is not possible (a planner bug).
  bool execute(const Primitive& p) override;
  const KitchenState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return failures_; }
  const KitchenExecutionCounts& counts() const override { return counts_; }

  const GeometricKitchenScene& scene() const { return scene_; }
  const geometry::Simulator& simulator() const { return *sim_; }
  /// The items the simulator has elsewhere than the state, each with why ("radish2: toppled, 4
  /// cm from radish_home2"): fallen, in no hand or another hand than the state's, leaning more
  /// than 10 degrees, or farther than the tolerance from their place's point. Perception reads
  /// them as lost (KitchenState::lost).
  std::vector<std::string> misplaced() const;
  /// The state's unmet goal and misplaced(): the goal holds in the simulator when it is empty.
  std::vector<std::string> goalUnmet() const override;
  /// Executions after which misplaced() was not empty (before any righting).
  std::size_t executionsWithMisplacedItems() const { return misplaced_after_; }
  /// Toppled items righted (class comment), and rightings tried.
  std::size_t rightings() const { return rightings_; }
  std::size_t rightingsTried() const { return rightings_tried_; }
  /// How far (m, horizontally) the simulator has `item` from `target`'s point.
  double distanceFrom(const Item& item, const Place& target) const;

 private:
  geometry::MotionOptions motion(bool allow_start_contacts = false) const;
  bool navigate(Area area);
  /// What a pick did: whether the item ended in the hand (the pick's effect, what the simulator
  /// shows), and whether the pick succeeded (the item in the hand and the arm home).
  struct PickOutcome {
    bool in_hand = false;
    bool ok = false;
  };
  PickOutcome pick(Arm arm, const Item& item);
  /// Puts what the arm holds down on a free place of the base's area (putDownPlaces); false when
  /// no place let it go.
  bool putDown(Arm arm, const Item& item);
  /// What a place did: whether the item was let go on its spot, and whether the arm got back
  /// home after (the retreat, else planned home out of its contacts).
  struct PlaceOutcome {
    bool released = false;
    bool home = false;
  };
  PlaceOutcome place(Arm arm, const Place& target);
  /// Plans the arm back to its home posture (with what it holds); false when no attempt solved.
  bool goHome(Arm arm);
  /// Whether the simulator has the arm's joints at its home posture.
  bool atHome(Arm arm) const;
  /// Plans home every arm that is not (goHome); false when one could not be.
  bool bringArmsHome();
  /// Reads back from the simulator where the items stand (class comment).
  void perceive();
  /// Rights every toppled item of the base's area it can (class comment), then perceives again.
  void rightToppled();
  /// Whether `arm` stood `item` on its end on the state's place for it, the arm home after.
  bool right(Arm arm, const Item& item);
  std::optional<Item> itemNamed(const std::string& body) const;
  /// Whether the simulator's `o` stands on `place` (its bottom within the tolerance).
  bool standsOn(const geometry::ObjectState& o, const Place& place) const;
  static bool upright(const geometry::ObjectState& o);
  /// Why the simulator's `o` is not where the state has `item`; nothing when it is.
  std::optional<std::string> whyMisplaced(const geometry::ObjectState& o, const Item& item) const;
  void count(Arm arm, const geometry::ActionResult& r);
  std::uint64_t nextSeed() { return seeds_(); }

  const GeometricKitchenScene& scene_;
  KitchenState state_;
  KitchenMotionFigures& figures_;
  GeometricKitchenOptions options_;
  geometry::MotionOptions motion_;  ///< the skills' (options_ in geometry's terms)
  std::unique_ptr<geometry::Simulator> sim_;
  std::uint64_t seed_;
  std::mt19937_64 rng_, seeds_;  ///< of the current execution: grasps and spots; OMPL seeds
  KitchenExecutionCounts counts_;
  std::size_t executions_ = 0, failures_ = 0, misplaced_after_ = 0;
  std::size_t rightings_ = 0, rightings_tried_ = 0;
};

/// The in-the-loop simulation on the geometric world: a plan's primitives are checked against
/// the task's rules and the layout (a cabbage behind its radish has no motion) in order, and the
/// first geometric one is queried in the simulator's scene now: a navigation's base path is
/// planned (OMPL, SE(2)); a pick from the base pose it starts at needs a collision-free side grasp
/// with a straight pre-grasp (the pick skill's goals; IK, up to 3 draws, one attempt of the arm
/// each). Arm paths and places are planned when executed. One candidate per plan that passes.
class GeometricKitchenMotionPlanner final : public KitchenMotionPlanner {
 public:
  GeometricKitchenMotionPlanner(const KitchenLayout& layout, const GeometricKitchenWorld& world,
                                KitchenMotionFigures& figures, std::uint64_t seed);
  int simulate(const std::vector<Primitive>& plan, const KitchenState& state) override;
  std::size_t attempts() const override { return totalAttempts(figures_); }
  double seconds() const override { return totalSeconds(figures_); }
  const std::array<AgentFigures, kAgents>& agents() const override { return figures_; }
  std::optional<KitchenObstruction> lastObstruction() const override { return obstruction_; }

 private:
  /// Whether `p` has a motion from the simulator's configuration now (class comment).
  bool query(const Primitive& p);
  const KitchenLayout& layout_;
  const GeometricKitchenWorld& world_;
  KitchenMotionFigures& figures_;
  std::uint64_t seed_, queries_ = 0;
  std::optional<KitchenObstruction> obstruction_;
};

}  // namespace tamp::domains::kitchen

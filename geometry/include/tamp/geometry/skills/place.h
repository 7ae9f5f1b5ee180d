#pragma once
// The place skill: OMPL straight to a tool pose that puts the held object just above a free
// spot of a region (placePoses), the object kept upright and turned about the vertical by a few
// yaws so that the arm may come from several sides; then the fingers open while the object is
// still attached (released from between pressed fingers, Bullet pushes it out and tall objects
// tip over) and the object is released. The caller retreats (retreat.h). A release pose whose
// opened fingers would touch a neighbour is not a goal (fingersOpenClear): in a crowded region
// they would knock it off its support.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

/// What a place that fails (the caller's failure draw) does.
enum class PlaceFailure {
  KeepInHand,  ///< the gripper slips before the pose: nothing moves, the object stays held
  Drop,        ///< the object is dropped where the arm is
};

struct PlaceOptions {
  MotionOptions motion;
  int poses = 3;  ///< spots tried in the region
  /// m between a spot's footprint and every other object's (placePoses): room a neighbour
  /// needs, e.g. for another arm's fingers to grasp the object there.
  double spot_clearance = 0.01;
  std::vector<double> yaws{0.0, -0.5, 0.5, -1.0, 1.0, -1.5, 1.5};  ///< rad about the vertical
  double release_height = 0.003;  ///< m above the surface at release
  /// Drop release poses whose opened fingers touch a neighbour (fingersOpenClear) or come within
  /// `finger_clearance` (m) of one: in the simulator a finger opened 0.6 mm from a stored
  /// cylinder pushed it, and the release flung it off the table.
  bool check_open_fingers = true;
  double finger_clearance = 0.01;
  /// Spots drawn per spot kept, so that the check still leaves `poses` spots in a crowded region.
  int spot_oversampling = 3;
  PlaceFailure failure = PlaceFailure::KeepInHand;
  /// m: the free motion ends this far straight above the release pose, and the object then
  /// goes straight down to it (straightToolPath, not collision checked): onto a rod, whose top
  /// the object must clear on its way. 0: the free motion ends at the release pose. The goals
  /// are planned from the release: IK there in descent_branches branches, each with a straight
  /// rise (an IK branch can end in a joint limit on the way).
  double descent = 0.0;
  double descent_step = 0.01;  ///< m per Cartesian step of the descent
  int descent_branches = 3;    ///< IK solutions tried per release pose
};

/// Whether the fingers of `agent`, opened at `tool_pose` (closed as in `context.state`), are
/// clear of everything `open_checker` sees (neighbourClearance's world: a neighbour just short of
/// the fingers is touched in the simulator, whose contacts have margins): decided at one IK
/// solution of the closed hand valid for `checker` (true when there is none: the motion planner
/// decides that pose).
bool fingersOpenClear(const PlanningContext& context, const Agent& agent, CollisionChecker& checker,
                      CollisionChecker& open_checker, const Eigen::Isometry3d& tool_pose,
                      std::mt19937_64& rng);

/// The release tool poses of a place that puts the object held at `object_to_tool` (the tool's
/// pose in the object's frame) at one of `object_poses`, raised by
/// options.release_height; with options.check_open_fingers only those whose opened fingers are
/// clear in `checker` (fingersOpenClear). placeAt's goals before its descent.
std::vector<Eigen::Isometry3d> releasePoses(const PlanningContext& context, const Agent& agent,
                                            const Eigen::Isometry3d& object_to_tool,
                                            const std::vector<Eigen::Isometry3d>& object_poses,
                                            const PlaceOptions& options, CollisionChecker& checker,
                                            std::mt19937_64& rng);

/// A goal of a place with a descent: the agent's joints straight above a release configuration
/// and the way down to it (the rise reversed, the release configuration last, all variables).
struct DescentGoal {
  Eigen::VectorXd top;
  std::vector<Eigen::VectorXd> down;
};

/// The goals of a place with a descent (options.descent > 0) onto the release tool poses
/// `releases`, as placeAt plans them: per pose, IK in options.descent_branches branches valid in
/// `checker` (from `context.state`), each with a straight rise of options.descent whose top is
/// valid too. An in-the-loop simulation asks it to know whether a place onto a rod can be done.
std::vector<DescentGoal> descentGoals(const PlanningContext& context, const Agent& agent,
                                      const std::vector<Eigen::Isometry3d>& releases,
                                      const PlaceOptions& options, CollisionChecker& checker,
                                      std::mt19937_64& rng);

/// The goals of placeAt from `context` (what placeAt computes before its free motion: the release
/// poses of `object_poses` for the object `agent` holds, as the context has it, and their
/// descents; options.descent > 0): what an in-the-loop simulation finds and the place then
/// carries out (placeThrough). Empty when the agent holds nothing or no goal is found.
std::vector<DescentGoal> placeAtGoals(const PlanningContext& context, const std::string& agent,
                                      const std::vector<Eigen::Isometry3d>& object_poses,
                                      const PlaceOptions& options, std::mt19937_64& rng);

/// Places what `agent` holds through `goals` (placeAtGoals' or descentGoals', found before): OMPL
/// to one of their tops, its descent, the release; no new IK. Status NoPlacePose when `goals`
/// is empty; `fail` as place()'s.
ActionResult placeThrough(Simulator& sim, const std::string& agent, std::vector<DescentGoal> goals,
                          const PlaceOptions& options,
                          const std::function<std::uint64_t()>& next_seed, bool fail = false);

/// Carries out a place planned before (e.g. by an in-the-loop simulation): `path` to the
/// release configuration (all variables, from where the robot is), the fingers opened with the
/// object still attached, the release. NotHolding when the hand is empty; `fail` as place()'s.
ActionResult releaseAlong(Simulator& sim, const std::string& agent,
                          const std::vector<Eigen::VectorXd>& path, const PlaceOptions& options,
                          bool fail = false);

/// `context` with every movable body but the held ones grown by `padding` on every side: a
/// checker of it keeps the robot and what it holds `padding` away from the neighbours.
PlanningContext neighbourClearance(PlanningContext context, double padding);

/// Places what `agent` holds in `region`. `rng` samples the spots, `next_seed` seeds each OMPL
/// attempt; `fail`: this execution fails (options.failure says how).
ActionResult place(Simulator& sim, const std::string& agent, const Region& region,
                   const PlaceOptions& options, std::mt19937_64& rng,
                   const std::function<std::uint64_t()>& next_seed, bool fail = false);

/// Places what `agent` holds with the object at one of `object_poses` (world frame, any one will
/// do; the caller chose them, e.g. on a rod), released options.release_height above it, as
/// place() does after choosing spots in a region. Pose goals whose opened fingers touch
/// something are dropped when options.check_open_fingers.
ActionResult placeAt(Simulator& sim, const std::string& agent,
                     const std::vector<Eigen::Isometry3d>& object_poses,
                     const PlaceOptions& options, std::mt19937_64& rng,
                     const std::function<std::uint64_t()>& next_seed, bool fail = false);

}  // namespace tamp::geometry

#pragma once
// The motion planner of the `geometric` clutter world (geometric_clutter_world.h).

#include <map>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/seed_stream.h"

namespace tamp::domains::clutter {

/// The in-the-loop simulation of Workflow 1 on geometry: the symbolic preconditions of every
/// primitive on the state's relation (a blocked object has no motion; a caller that wants the
/// geometry alone to decide passes a state over a relation without those blockers, as TMP-IDAN's
/// interface does for the target), and for a grasp or a push real OMPL queries in the world's
/// current scene: `candidates` attempts of the world's planner (RRT by default, as the paper;
/// RRTConnect as an option; distinct seeds, time bound per attempt,
/// timedPlannerTerminationCondition inside geometry's MotionPlanner) from the robot's current
/// state. A grasp plans to the pick skill's own goals (a pre-grasp in each collision-free grasp's
/// IK branch, pick.h; the straightest grasps first, the next angle only when no attempt reached
/// these, as the pick orders them), so each solution is a complete pick motion: FBT sorts them by
/// cost (the path's joint-space length over the arm's joints) and offers them to the world, which
/// executes them in that order instead of planning the pick again
/// (GeometricClutterWorld::offerPicks); the motion is planned, and counted, once. A push plans to
/// the hover configurations of the pushes the world would try, and the world executes those
/// plans the same way, cheapest first (GeometricClutterWorld::offerPushes). The solved attempts
/// are the candidate motions (0: no motion). A place in storage that is the transition's first
/// motion (the object already held) plans to the release poses of the store the world would
/// make (its first free storage slots, geometry::storePoses and releasePoses), and the world
/// executes those plans the same way (GeometricClutterWorld::offerStores). Only the plan's
/// first motion is simulated (simulatesFirstMotionOnly): TMP-IDAN's interface simulates a later
/// one (a store after a hand-over) once the earlier ones have executed. A hand-over itself is
/// planned when executed, but its start is checked when it comes first: held or not, an arm
/// touching a movable object cannot start one (placeCanStart). Each is a query without motion
/// like any other when it finds none (after ClutterKnowledgeBase::kNoMotionTries of them in one
/// configuration the knowledge base believes the arm cannot move the object from there, and
/// both loops stop asking).
///
/// The seeds of a query are a function of (run seed, primitive kind, object, arm, n-th query on
/// them), not of how many queries the planner made before, so two planners that ask for the same
/// motion in the same configuration get the same plans (and the world's failure draws are per
/// (kind, object, n-th execution) too).
///
/// A query without motion tells what was in the way (lastObstruction): for a grasp, the objects
/// the arm touches at its best grasp angle now (geometry/arm_obstruction.h); for a push, the
/// objects on its least obstructed path. Motion-planning time (seconds()) is the wall time of
/// every simulation, whole: grasp and push candidates (IK, collision checks), OMPL, and that
/// obstruction reasoning.
class GeometricClutterMotionPlanner final : public ClutterMotionPlanner {
 public:
  GeometricClutterMotionPlanner(GeometricClutterWorld& world, GeometricMotionStats& stats,
                                int candidates = 2);
  int simulate(const std::vector<Primitive>& plan, const ClutterState& state) override;
  std::size_t attempts() const override { return stats_.attempts; }
  double seconds() const override { return stats_.seconds; }
  std::map<std::string, std::size_t> failureCounts() const override;
  std::optional<MotionObstruction> lastObstruction() const override { return obstruction_; }
  bool decidesGraspFeasibility() const override { return true; }
  bool simulatesFirstMotionOnly() const override { return true; }

 private:
  int simulatePlan(const std::vector<Primitive>& plan, const ClutterState& state);
  /// Side grasps of `o` by `agent` in `now` whose IK solutions touch nothing but `o`.
  std::vector<geometry::Grasp> freeGrasps(const geometry::PlanningContext& now, ObjectId o,
                                          const geometry::Agent& agent, std::mt19937_64& rng) const;
  /// The graspable objects of `ways`: by their closest arm, a pick goal now (the stages of a
  /// grasp query before OMPL, pickGoals).
  std::vector<ObjectId> graspableNow(const std::vector<std::vector<ObjectId>>& ways) const;
  /// A grasp query's goals: for each of `grasps` of `o` (in order) whose pick the skill can
  /// execute from here, the pick motion at the grasp and the pre-grasp joints OMPL plans to (a
  /// straight approach, collision-free, that touches nothing but `o` on its way in);
  /// `full_checker`: the scene now, everything in it.
  struct PickGoal {
    geometry::PickMotion motion;
    Eigen::VectorXd pre_grasp;
  };
  std::vector<PickGoal> pickGoals(const geometry::PlanningContext& now, ObjectId o,
                                  const std::vector<geometry::Grasp>& grasps,
                                  const geometry::Agent& agent,
                                  geometry::CollisionChecker& full_checker,
                                  std::mt19937_64& rng) const;
  /// What the arm meets at its best grasp angle of p.object now (arm_obstruction.h), and which
  /// of those are graspable now (graspableNow).
  MotionObstruction armObstruction(const geometry::PlanningContext& now, const Primitive& p,
                                   std::mt19937_64& rng);
  /// A request of an in-the-loop query by `agent` from `start` (all variables): the world's
  /// planner, time bound per attempt and deadline.
  geometry::PlanRequest queryRequest(const std::string& agent, const Eigen::VectorXd& start) const;
  /// Seeds the next query on p from (run seed, kind, object, arm, n-th query on them).
  void beginQuery(const Primitive& p);
  int planGrasp(const Primitive& p);
  int planPush(const Primitive& p);
  int planStore(const Primitive& p);
  /// Whether the place (or the hand-over's place) p can start planning from the robot's state
  /// now: no contact with a movable object, which the place skill does not plan out of. When
  /// not, a query without motion (invalid_start) with nothing in the way to learn.
  bool placeCanStart(const Primitive& p);
  /// Counts the failure of a query whose attempts all ended in `status` (not Solved).
  void countFailure(geometry::PlanStatus status);
  /// `now` with the agent's gripper open, as for a grasp.
  static geometry::PlanningContext opened(geometry::PlanningContext now,
                                          const geometry::Agent& agent);
  GeometricClutterWorld& world_;  ///< also receives the planned picks (offerPicks)
  GeometricMotionStats& stats_;
  int candidates_;
  geometry::SeedStream seeds_;  ///< of the current query (beginQuery; the .cpp names them)
  std::uint64_t query_key_ = 0;
  std::map<std::tuple<PrimitiveKind, ObjectId, Arm>, std::uint64_t> queries_;  ///< n per key
  std::optional<MotionObstruction> obstruction_;  // of the last simulate() without motion
};

}  // namespace tamp::domains::clutter

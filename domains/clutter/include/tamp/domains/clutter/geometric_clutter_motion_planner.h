#pragma once
// The motion planner of the `geometric` clutter world (geometric_clutter_world.h).

#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/seed_stream.h"

namespace tamp::domains::clutter {

/// The in-the-loop simulation of Workflow 1 on geometry: the symbolic preconditions of every
/// primitive (the blocking relation comes from geometry, so a blocked object has no motion), and
/// for a grasp or a push real OMPL queries in the world's current scene: `candidates`
/// RRTConnect attempts (distinct seeds, time bound per attempt, timedPlannerTerminationCondition
/// inside geometry's MotionPlanner) from the robot's current state to the object's pre-grasp
/// poses, or to the hover configurations of the pushes the world would try; the solved ones are
/// the candidate motions (0: no motion). A query without motion tells what was in the way
/// (lastObstruction): for a grasp, the objects the arm touches at its best grasp angle now
/// (geometry/arm_obstruction.h); for a push, the objects on its least obstructed path. That
/// reasoning is geometric and its time counts as motion planning.
class GeometricClutterMotionPlanner final : public ClutterMotionPlanner {
 public:
  GeometricClutterMotionPlanner(const GeometricClutterWorld& world, GeometricMotionStats& stats,
                                int candidates = 2);
  int simulate(const std::vector<Primitive>& plan, const ClutterState& state) override;
  std::size_t attempts() const override { return stats_.attempts; }
  double seconds() const override { return stats_.seconds; }
  std::map<std::string, std::size_t> failureCounts() const override;
  std::optional<MotionObstruction> lastObstruction() const override { return obstruction_; }

 private:
  /// Side grasps of `o` by `agent` in `now` whose IK solutions touch nothing but `o`.
  std::vector<geometry::Grasp> freeGrasps(const geometry::PlanningContext& now, ObjectId o,
                                          const geometry::Agent& agent, std::mt19937_64& rng) const;
  /// The graspable objects of `ways`: by their closest arm, a collision-free grasp and a valid
  /// pre-grasp configuration now (the stages of a grasp query before OMPL).
  std::vector<ObjectId> graspableNow(const std::vector<std::vector<ObjectId>>& ways) const;
  bool hasValidPreGrasp(const geometry::PlanningContext& now,
                        const std::vector<geometry::Grasp>& grasps, const geometry::Agent& agent,
                        std::mt19937_64& rng) const;
  /// What the arm meets at its best grasp angle of p.object now (arm_obstruction.h).
  MotionObstruction armObstruction(const geometry::PlanningContext& now, const Primitive& p,
                                   std::mt19937_64& rng);
  int planGrasp(const Primitive& p);
  int planPush(const Primitive& p);
  /// Counts the failure of a query whose attempts all ended in `status` (not Solved).
  void countFailure(geometry::PlanStatus status);
  /// `now` with the agent's gripper open, as for a grasp.
  static geometry::PlanningContext opened(geometry::PlanningContext now,
                                          const geometry::Agent& agent);
  const GeometricClutterWorld& world_;
  GeometricMotionStats& stats_;
  int candidates_;
  geometry::SeedStream seeds_;                    ///< of every query (the .cpp names them)
  std::optional<MotionObstruction> obstruction_;  // of the last simulate() without motion
};

}  // namespace tamp::domains::clutter

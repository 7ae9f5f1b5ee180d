#pragma once
// The first step of the paper's obstacle identification (5.2.1) as the paper takes it: a grasp
// angle in [-pi/2, pi/2] is feasible when a motion to a side grasp at that angle exists with the
// obstacles ignored (the paper plans one per angle). Here the obstacles are the context's other
// movable objects: they are left out of the scene, while fixed bodies and the robot's other
// agents stay. An angle is feasible when its side grasp has an IK solution (sideGrasps, the
// gripper closing freely), the pick has what it needs before its free motion (pickGoal: a
// pre-grasp on the grasp's IK branch and the straight approach, the gripper open) and OMPL finds
// a path from the context's state to that pre-grasp (options.motion: planner budget and
// attempts). IK alone would keep angles the arm cannot reach from where it stands.

#include <cstdint>
#include <string>
#include <vector>

#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/skills/pick.h"

namespace tamp::geometry {

struct FreeGraspAngles {
  std::vector<double> angles;  ///< the feasible ones, ascending
  int plan_attempts = 0;       ///< OMPL attempts made (angles without IK make none)
  double seconds = 0.0;        ///< wall time of the whole query: IK, approach checks, OMPL
};

/// The feasible angles of options.grasp's discretisation (angle_count over [min_angle,
/// max_angle]) for `agent` grasping `object` from the context's state. OMPL attempt k of the
/// angle at index i is seeded by SeedStream::mix({seed, i, k}): the answer is a function of the
/// scene, the state and `seed`. Throws GeometryError for an object not in the scene.
FreeGraspAngles freeGraspAngles(const PlanningContext& context, const Agent& agent,
                                const std::string& object, const PickOptions& options,
                                std::uint64_t seed);

}  // namespace tamp::geometry

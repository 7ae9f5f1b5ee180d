#pragma once
// The rim grasps of a Hanoi disk with their IK solutions: what the geometric world's pick and the
// hand-over's taker grasp with, what its in-the-loop query asks, and what the derived facts
// (hanoi_geometry.h) check against the stacks, so that both worlds decide reach and blocking
// from the same grasps.

#include <random>
#include <vector>

#include "tamp/domains/hanoi/hanoi_scene.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::domains::hanoi {

/// Rim grasps of disk `size` centred at `centre` by `arm` approaching from `from`, one per approach
/// pitch of the scene that has an IK solution valid in `checker` (from the context's state),
/// with pre-grasps backed off along the approach: the grasps of the pick and of the hand-over's
/// taker.
std::vector<geometry::Grasp> rimGrasps(const HanoiScene& scene,
                                       const geometry::PlanningContext& ctx,
                                       const geometry::Agent& agent, const Eigen::Vector3d& centre,
                                       const Eigen::Vector3d& from, int size,
                                       geometry::CollisionChecker& checker, std::mt19937_64& rng);

}  // namespace tamp::domains::hanoi

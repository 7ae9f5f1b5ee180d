#pragma once
// The world and motion planner a clutter run uses, for the problem's world kind: `symbolic`
// (the blocking structure, symbolic_clutter_world.h) or `geometric` (geometry/: Bullet world,
// OMPL, geometric_clutter_world.h, on the problem's scene).

#include <functional>
#include <memory>
#include <string>

#include "tamp/common/deadline.h"
#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/symbolic_clutter_world.h"

namespace tamp::geometry {
class Simulator;
}

namespace tamp::domains::clutter {

/// Called after every execution of the world with the primitive, whether it succeeded, and the
/// world after it: where tests check invariants that must hold at every step of a run.
using ExecutionObserver =
    std::function<void(const ClutterWorld& world, const Primitive& p, bool succeeded)>;

struct ClutterBackendOptions {
  bool failures = false;
  FailureModel failure_model = FailureModel::experiments();
  int candidates = 2;
  /// The geometric world's OMPL planner (geometry::MotionPlanner::plannerNames()): the paper's
  /// RRT by default, or RRTConnect; the symbolic world has none.
  std::string motion_planner = "RRT";
  ExecutionObserver after_execution;  ///< empty: none
  Deadline deadline;                  ///< the run's overall deadline (geometric OMPL attempts)
  /// Geometric world: called at every state a path brings the robot to; empty: none.
  std::function<void(const geometry::Simulator&)> on_waypoint;
  std::string hand_over = "in_air";  ///< geometric world: GeometricWorldOptions::hand_over
  bool steady_contacts = false;      ///< geometric world: GeometricWorldOptions::steady_contacts
};

struct ClutterBackend {
  /// What world and planner refer to (the geometric scene, shared figures); declared first so
  /// that it is destroyed last.
  std::shared_ptr<void> context;
  std::unique_ptr<ClutterWorld> world;
  std::unique_ptr<ClutterMotionPlanner> motion_planner;
};

/// The backend of `problem.world` on `problem` (which must outlive it). Throws
/// std::invalid_argument for a geometric problem without a scene.
ClutterBackend makeClutterBackend(const ClutterProblem& problem,
                                  const ClutterBackendOptions& options);

}  // namespace tamp::domains::clutter

#pragma once
// The trace form (run_trace.h) of geometry's poses, shapes, scenes and simulator states: what a
// geometric domain gives its run trace and what `tamp render --scene` draws of a scene file.

#include <Eigen/Geometry>

#include "tamp/domains/run_trace.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {
class Simulator;
}

namespace tamp::domains {

TracePose tracePose(const Eigen::Isometry3d& pose);
TraceShape traceShape(const geometry::Shape& shape);
/// Fixed bodies (role fixed), movable objects (role target when the scene marks them, else
/// other) and regions; no robot.
TraceScene traceSceneOf(const geometry::Scene& scene);
/// The simulator's robot state with the objects its grippers hold and, in `moved`, every other
/// object at its simulated pose.
TraceWaypoint traceWaypointOf(const geometry::Simulator& sim);
/// Each of `objects` at the simulator's pose of it (the simulator's objects in the same order,
/// as a geometric world's trace steps list them).
void useSimulatedPoses(const geometry::Simulator& sim, std::vector<TraceObjectState>& objects);

}  // namespace tamp::domains

#pragma once
// The trace form (run_trace.h) of geometry's poses, shapes and scenes: what a recorder writes
// and what `tamp render --scene` draws of a scene file.

#include <Eigen/Geometry>

#include "tamp/domains/run_trace.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::domains {

TracePose tracePose(const Eigen::Isometry3d& pose);
TraceShape traceShape(const geometry::Shape& shape);
/// Fixed bodies (role fixed), movable objects (role target when the scene marks them, else
/// other) and regions; no robot.
TraceScene traceSceneOf(const geometry::Scene& scene);

}  // namespace tamp::domains

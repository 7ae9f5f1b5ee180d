#pragma once
// The geometric world's first step of obstacle identification (paper 5.2.1), as the paper takes
// it: for every robot and target, the grasp angles of the plane's discretisation (GraspModel's
// angle_steps over [-pi/2, pi/2]) at which the Panda has a motion to a side grasp with every
// other object ignored (geometry's freeGraspAngles, from the robots' home configuration, the
// other robot there too). The rest of the identification (segments, triangle, O_{r,t}) is the
// plane's, on these angles. The paper identifies the obstacles of targets only; the sets of the
// other objects (what blocks an obstacle: the testbed's closure) keep the plane's angles.
// Planned once per instance, before either planner starts, so that both read the same relation
// and pay the same for it (the runs add it to their motion planning and say how much).

#include <cstdint>

#include "tamp/domains/multi_clutter/geometric_multi_clutter_scene.h"
#include "tamp/domains/multi_clutter/multi_clutter_instance.h"
#include "tamp/domains/multi_clutter/multi_clutter_scene.h"

namespace tamp::domains::multi_clutter {

struct GraspAnglePlanning {
  double time_limit = 1.0;  ///< s per OMPL attempt
  int attempts = 1;         ///< per angle with a grasp: obstacle-free queries rarely need more
};

/// The feasible angles of every robot and object of `plane` in `scene` (its geometric lifting):
/// planned for the targets, seeded by (plane.seed, robot, object), the plane's for the others.
GivenGraspAngles planGraspAngles(const MultiClutterScene& plane,
                                 const GeometricMultiClutterScene& scene,
                                 const GraspAnglePlanning& options = {});

}  // namespace tamp::domains::multi_clutter

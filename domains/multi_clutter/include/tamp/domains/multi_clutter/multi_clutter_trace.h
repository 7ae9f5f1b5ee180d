#pragma once
// What a multi_clutter run gives a run trace (run_trace_recorder.h): the table of cylinders in
// the symbolic world's trace frame (x to robot1's right, y away from it, the top at z = 0; the
// scene's table [0, side]^2 shifted to centre x on 0), the robots' bases, and each executed
// primitive with every object after it. The symbolic world has no poses off the table: a held
// object is drawn above its robot's base, a stored one on a shelf beside the table on its
// robot's half, a retrieved target in a row behind its robot. The geometric world's trace has
// its 3-D scene in the scene's table frame (geometric_multi_clutter_scene.h), the robots' bases
// as arm bases, and the simulator's poses.

#include "tamp/domains/multi_clutter/geometric_multi_clutter_scene.h"
#include "tamp/domains/multi_clutter/multi_clutter_state.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains::multi_clutter {

/// The instance's scene, objects by role: target, blocking (in a target's blocking closure for
/// the robot whose closure of it is smallest) or other.
TraceScene traceSceneOf(const MultiClutterInstance& instance);
/// The same roles on `geometric`, the instance's scene in 3-D. It lists no robot model: the two
/// Pandas are one team model (robot_library.h's loadRobotTeam), which a trace cannot name; every
/// path state is the team's variables.
TraceScene traceSceneOf(const MultiClutterInstance& instance,
                        const GeometricMultiClutterScene& geometric);

/// The execution of `p` in `world` with every object after it (the geometric world's at its
/// simulated pose).
TraceStep traceStepOf(const MultiClutterWorld& world, const Primitive& p, bool succeeded);

}  // namespace tamp::domains::multi_clutter

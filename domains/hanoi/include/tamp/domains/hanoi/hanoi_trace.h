#pragma once
// What a Hanoi run gives a run trace (run_trace_recorder.h): the geometric scene its symbolic
// world is derived from (the PR2 at its idle posture, the table, rods and pedestals, the disks on
// their rods) and each executed primitive with every disk after it. Disks are named disk1 (the
// smallest) to diskN; a disk on a rod is at its level's pose, a held one (the symbolic world has
// no arm poses) in front of the robot at the side of its arm, above the tallest stack.

#include "tamp/domains/hanoi/hanoi_runs.h"
#include "tamp/domains/hanoi/hanoi_scene.h"
#include "tamp/domains/hanoi/hanoi_state.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains::hanoi {

/// The scene with the disks of `start`. Throws geometry::GeometryError when the PR2 cannot be
/// loaded.
TraceScene traceSceneOf(const HanoiScene& scene, const HanoiState& start);
/// The scene of a run: its scene's start with every disk on the start rod. Throws
/// std::invalid_argument for an unknown scene name.
TraceScene traceSceneOf(const HanoiRunConfig& config);

/// The execution of `p`, `after` the state it left.
TraceStep traceStepOf(const HanoiScene& scene, const HanoiState& after, const Primitive& p,
                      bool succeeded);

}  // namespace tamp::domains::hanoi

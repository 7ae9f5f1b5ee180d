#pragma once
// What a clutter run gives a run trace (run_trace_recorder.h): the problem's scene (the geometric
// scene with its Baxter, or the symbolic table with nominal object heights) and each executed
// primitive with every object after it.

#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains::clutter {

/// Height given to the symbolic world's objects, which have none (pictures and replay only).
inline constexpr double kSymbolicObjectHeight = 0.12;

/// The scene of `problem` as a trace has it, with object roles (target, blocking, large, other).
TraceScene traceSceneOf(const ClutterProblem& problem);

/// The execution of `p` in `world` with every object after it: the geometric
/// world's simulated poses; in the symbolic world the object's table pose while on the table,
/// else where the pictures draw it (stored: a shelf right of the table, pushed aside: left of
/// it, held: above its arm's base).
TraceStep traceStepOf(const ClutterWorld& world, const Primitive& p, bool succeeded);

}  // namespace tamp::domains::clutter

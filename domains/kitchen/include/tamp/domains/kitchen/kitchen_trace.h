#pragma once
// What a kitchen run gives a run trace (run_trace_recorder.h). The kitchen is a symbolic world:
// its pictures use a floor plan of this testbed's (the working table ahead of the start, the meal
// table to its left, the dishwasher behind; metres, z up, tables 0.75 m high) on which each place
// stands where the layout's lateral offset puts it along its table, plates and cups side by side
// per diner. A held item is drawn beside the base at the side of its arm; the base itself is not
// an object of the trace (the arms' bases are drawn at the start).

#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_state.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains::kitchen {

/// The furniture and every item at its initial pose. Roles: cabbages behind a radish are
/// `target`, radishes `blocking`, the rest `other`.
TraceScene traceSceneOf(const KitchenLayout& layout);

/// The execution of `p`, `after` the state it left (non-geometric primitives move nothing).
TraceStep traceStepOf(const KitchenLayout& layout, const KitchenState& after, const Primitive& p,
                      bool succeeded);

}  // namespace tamp::domains::kitchen

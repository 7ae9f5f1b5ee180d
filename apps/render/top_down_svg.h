#pragma once
// Top-down SVG pictures of a trace's scene: the start (objects coloured by role: target,
// blocking set, large, others; fixed bodies, storage and hand-over regions, the robot's links at
// its start configuration or the symbolic world's arm bases), and the end (objects where they
// ended, each re-arranged object's path from where it stood and its order number). Seen from
// above with the robot at the bottom of the picture.

#include <string>

#include "replay_frames.h"
#include "tamp/domains/run_trace.h"

namespace tamp::apps::render {

enum class SceneMoment { kStart, kEnd };

/// The picture of `trace` at `moment`; `frames` are replayFrames(trace) (robot, display poses).
std::string topDownSvg(const domains::RunTrace& trace, const ReplayFrames& frames,
                       SceneMoment moment);

/// The colour of an object's role (target, blocking, large, other), as SVG and page use it.
const char* roleColour(const std::string& role);

}  // namespace tamp::apps::render

#pragma once
// A run trace as the frames a replay shows: the robot's link poses at every recorded state of
// every executed path (forward kinematics of the robot model the trace names), where each object
// is drawn at that state, and the step each frame belongs to. Between recorded states the page
// interpolates nothing: the states are the commanded waypoints the simulator moved through.
//
// Objects: a held object, and one that was pushed or knocked off its pose, is where the trace
// says it was at that state; any other object is at its pose after the previous step until the
// step's last frame, then at its pose after the step. Poses are the trace's as they are (a
// symbolic world's objects off the table where its domain put them).

#include <array>
#include <string>
#include <vector>

#include "tamp/domains/run_trace.h"

namespace tamp::apps::render {

using Pose7 = std::array<double, 7>;  ///< x, y, z, qw, qx, qy, qz

struct LinkShapes {
  std::string link;
  std::vector<domains::TraceLinkShape> shapes;
};

struct ReplayFrame {
  int step = -1;             ///< the step it shows, -1: the start
  bool end = false;          ///< the step's last frame: objects are at their poses after it
  std::vector<Pose7> links;  ///< by ReplayFrames::links
  /// Objects off their pose after the previous step: held, pushed (object index, pose).
  std::vector<std::pair<std::size_t, Pose7>> moving;
};

struct ReplayFrames {
  std::vector<LinkShapes> links;          ///< the robot's links that have shapes (none: symbolic)
  std::vector<Pose7> initial;             ///< object display poses at the start
  std::vector<std::vector<Pose7>> after;  ///< by step: object display poses after it
  std::vector<ReplayFrame> frames;        ///< frame 0 is the start
};

Pose7 pose7(const domains::TracePose& pose);

/// The frames of `trace`; `robots_dir` holds the URDF models the trace names. Throws
/// geometry::GeometryError when a robot cannot be loaded, domains::TraceError when a path state
/// does not fit the robot.
ReplayFrames replayFrames(const domains::RunTrace& trace, const std::string& robots_dir);

}  // namespace tamp::apps::render

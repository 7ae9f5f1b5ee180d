#pragma once
// The symbolic structure of a clutter scene, as the PDDL encodings need it: which object blocks
// which (per viewpoint), which arm or robot reaches which object, which objects are too large to
// grasp, and the targets. The clutter domain's problem writer fills one from its knowledge base at
// every replan, so the PDDL baseline plans on the instance TMP-IDAN runs on (and `tamp pddl-write
// clutter` writes the first of those problems: tamp/domains/pddl_problem.h); the multi_clutter
// writer fills one per robot (viewpoint) likewise.
#include <utility>
#include <vector>

namespace tamp::domains::pddl_writers {

struct ClutterScene {
  int objects = 0;
  std::vector<double> x, y;  ///< positions on the unit table (for reference only)
  std::vector<bool> large;
  /// reach[agent][object]: clutter: agent 0 = left arm, 1 = right arm; multi_clutter: robots.
  std::vector<std::vector<bool>> reach;
  /// blocks[viewpoint] = (blocker, blocked) pairs; clutter has one viewpoint, multi_clutter two.
  std::vector<std::vector<std::pair<int, int>>> blocks;
  std::vector<int> targets;
  /// held[agent]: the object that agent holds, or -1 (a replan after an interrupted
  /// re-arrangement starts with an object in hand). Empty: every agent is free.
  std::vector<int> held;
  /// multi_clutter: place_blocked[agent]: the agent cannot put down what it holds in this
  /// configuration (its executions found no motion). Empty: none.
  std::vector<bool> place_blocked;

  /// Number of blockers of each object seen from `viewpoint`.
  std::vector<int> blockerCounts(int viewpoint) const;
  /// `reach` less what no plan can use: agent a's reach of o stays only when every blocker of o
  /// from a's viewpoint (clutter's one viewpoint serves both arms; multi_clutter's robot a's)
  /// can itself leave the table through some agent's usable reach, recursively (the least such
  /// set: blockers that wait for each other never leave, nor does what waits for one no agent
  /// reaches). A grasp or push of o through a needs all of those blockers gone first, so the
  /// problem keeps its plans; and a delete relaxation that decrements a blocker count through the
  /// same blocker twice (counts encoding) no longer reaches a goal no plan reaches.
  std::vector<std::vector<bool>> usableReach() const;
};

}  // namespace tamp::domains::pddl_writers

#pragma once
// Problem writers of the PDDL encodings of the testbed's four domains (domain knowledge, so they
// live in domains/, not in the domain-independent baseline_pddl/). The domain files are real
// files under domains/<domain>/pddl/ (see domains/README.md); the writers produce problems from
// sizes and a seed (or from a ClutterScene) so that any external planner can run on the very same
// encodings. Problems by domain name, size and seed: tamp/domains/pddl_problem.h (`tamp
// pddl-write`), which generates clutter instances with the clutter domain's one generator.
#include <array>
#include <string>
#include <vector>

#include "tamp/domains/pddl_writers/clutter_scene.h"

namespace tamp::domains::pddl_writers {

/// Encodings of a domain, the default first; throws PddlError for an unknown domain.
const std::vector<std::string>& encodingNames(const std::string& domain);

/// The domain file of an encoding, relative to the domains/ directory, e.g.
/// "clutter/pddl/clutter-counts.pddl". Throws PddlError for an unknown domain or encoding.
std::string domainFile(const std::string& domain, const std::string& encoding);

/// The PDDL name of object `k` (0-based) of a ClutterScene in the problems written from it
/// (clutter, multi_clutter): "o1", "o2", ...
std::string sceneObjectName(int k);
/// The PDDL name of clutter agent `agent` (ClutterScene::reach's index): "left", "right" (the
/// encodings' constants).
const char* clutterArmName(int agent);

/// encoding: "conditional", "counts" or "chain".
std::string writeClutterProblem(const ClutterScene& scene, const std::string& encoding);
std::string writeMultiClutterProblem(const ClutterScene& scene);
/// encoding: "arms" (two arms, hand-overs) or "classic" (IPC). The arms problem is the one of
/// the start picture: every disc on rod 1, the goal rod 3, the left arm reaching rods 1-2 and the
/// right arm rods 2-3, nothing blocked.
std::string writeHanoiProblem(int discs, const std::string& encoding);

/// A Hanoi configuration as the two-arm encoding (hanoi-arms) sees it: discs by size (0 the
/// smallest, PDDL `d1`), rods 0-2 (`rod1`..`rod3`), arms 0 left, 1 right.
struct HanoiPicture {
  int discs = 0;
  std::vector<std::vector<int>> rods{{}, {}, {}};  ///< bottom to top
  int held = -1;                                   ///< the disc in a hand, -1: none
  int holding_arm = -1;                            ///< 0 left, 1 right
  bool reach[2][3] = {{true, true, false}, {false, true, true}};
  bool blocked[2][3] = {};  ///< the approach is blocked in this configuration
  /// (arm, disc, rod): that arm's place of that disc (held, or picked first) on that rod has no
  /// motion in this configuration.
  std::vector<std::array<int, 3>> no_place;
  int held_from = -1;  ///< the rod the held disc was picked from (its origin)
  int goal_rod = 2;
};
/// The hanoi-arms problem of `picture`: its configuration, reach and blocking, every disc on the
/// goal rod as the goal.
std::string writeHanoiArmsProblem(const HanoiPicture& picture);

}  // namespace tamp::domains::pddl_writers

#pragma once
// Whether a feasible grasping trajectory to the target exists (paper 5.1.2) as a motion-planning
// query, the same for both loops: once per configuration in which the knowledge base's blocking
// relation calls the target blocked, the motion planner is asked for the target's grasp with
// nothing blocking it, everything else in place. A motion contradicts the relation (5.2.1's
// triangle enlarged by the gripper is cautious): the KB drops the target's blockers, and the
// loops plan with a free target; the plans found are the world's (FBT), so the grasp that
// follows executes them without planning again. No motion leaves the relation's verdict for the
// configuration; the relation (5.2.1 obstacle identification and the arm's collisions) still
// chooses which object to remove first.
//
// TMP-IDAN's interface asks before each transition it is asked for, the PDDL loop before each
// problem it writes and after each execution (pddl::PddlTampConfig::ask_motion_level), so both
// ask in the same configurations. Only a motion planner that plans grasps against the real scene
// (decidesGraspFeasibility: the geometric world) is asked; the symbolic world's feasibility is
// the relation itself. The query's time and attempts are the motion planner's.

#include <cstdint>
#include <optional>

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_world.h"

namespace tamp::domains::clutter {

class TargetGraspQuery {
 public:
  /// `enabled` false: never asks (the relation decides, ClutterRunConfig::target_by_motion).
  TargetGraspQuery(ClutterKnowledgeBase& kb, ClutterMotionPlanner& planner, bool enabled);
  /// Asks, if not yet in this configuration and the relation calls the target blocked; true
  /// when a motion was found (the KB's relation changed).
  bool ask();

 private:
  ClutterKnowledgeBase& kb_;
  ClutterMotionPlanner& planner_;
  bool enabled_;
  std::optional<std::uint64_t> asked_in_;  // the configuration last asked in
};

}  // namespace tamp::domains::clutter

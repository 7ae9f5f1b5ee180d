#pragma once
// The TMP Interface between TMP-IDAN's task planner and the clutter domain (paper 5.1.1 and
// 6.1.1): grounds a hyper-arc's symbolic arguments with the knowledge base (the target, the
// largest blocker, the blocker closest to the target or to the arms, the held object) and its
// `arm` role with geometry (the arm closest to the object), has the motion planner simulate the
// transition, executes it in the world trying the next candidate while execution fails, and
// reports the new configuration, NULL, or that the arc cannot be grounded.
//
// With `target_by_motion` (off by default), whether a feasible grasping trajectory to the target
// exists (paper 5.1.2) is a motion-planning query where the motion planner can answer it
// (decidesGraspFeasibility: the geometric world): in each configuration the target's grasp is
// asked of the motion planner once even when the knowledge base's blocking relation calls it
// blocked; only when that query found no motion does the relation's verdict stand for the
// configuration, and the relation (5.2.1 obstacle identification and the arm's collisions)
// chooses which object to remove first. Off, the relation decides, as it does for the PDDL
// baseline, whose loop has no such query.

#include <optional>
#include <vector>

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::domains::clutter {

class ClutterIdanInterface final : public idan::TmpInterface {
 public:
  ClutterIdanInterface(ClutterWorld& world, ClutterKnowledgeBase& kb, ClutterMotionPlanner& planner,
                       bool target_by_motion = false);

  idan::ConfigurationId currentConfiguration() override { return kb_.configuration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override;

  /// Time spent grounding with the knowledge base (the run record's kb_time_s).
  double knowledgeBaseSeconds() const override { return grounding_seconds_; }

 private:
  /// The primitives realising `arc` from the KB's state; nothing when an argument or arm cannot
  /// be grounded. `asks_target` is set when the plan grasps the target against the relation.
  std::optional<std::vector<Primitive>> ground(const idan::HyperArc& arc, bool& asks_target) const;

  ClutterWorld& world_;
  ClutterKnowledgeBase& kb_;
  ClutterMotionPlanner& planner_;
  double grounding_seconds_ = 0.0;
  bool target_by_motion_;
  /// The configuration in which the motion planner was last asked about the target's grasp
  /// while the relation called the target blocked (nothing: not yet).
  std::optional<idan::ConfigurationId> target_asked_in_;
};

}  // namespace tamp::domains::clutter

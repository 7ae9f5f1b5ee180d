#pragma once
// The TMP Interface between TMP-IDAN's task planner and the clutter domain (paper 5.1.1 and
// 6.1.1): grounds a hyper-arc's symbolic arguments with the knowledge base (the target, the
// largest blocker, the blocker closest to the target or to the arms, the held object) and its
// `arm` role with geometry (the arm closest to the object), has the motion planner simulate the
// transition, executes it in the world trying the next candidate while execution fails, and
// reports the new configuration, NULL, or that the arc cannot be grounded.
//
// Before each transition it is asked for, the interface lets the motion planner say whether the
// target has a grasp against the relation (target_grasp_query.h, when one is given), as the PDDL
// loop does before it plans.

#include <optional>
#include <vector>

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/target_grasp_query.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::domains::clutter {

class ClutterIdanInterface final : public idan::TmpInterface {
 public:
  ClutterIdanInterface(ClutterWorld& world, ClutterKnowledgeBase& kb, ClutterMotionPlanner& planner,
                       TargetGraspQuery* target_query = nullptr);

  idan::ConfigurationId currentConfiguration() override { return kb_.configuration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override;

  /// Time spent grounding with the knowledge base (the run record's kb_time_s).
  double knowledgeBaseSeconds() const override { return grounding_seconds_; }

 private:
  /// The primitives realising `arc` from the KB's state; nothing when an argument or arm cannot
  /// be grounded.
  std::optional<std::vector<Primitive>> ground(const idan::HyperArc& arc) const;

  ClutterWorld& world_;
  ClutterKnowledgeBase& kb_;
  ClutterMotionPlanner& planner_;
  double grounding_seconds_ = 0.0;
  TargetGraspQuery* target_query_;
};

}  // namespace tamp::domains::clutter

#pragma once
// The TMP Interface between TMP-IDAN's task planner and the kitchen domain (paper 5.1.1, 6.1.3):
// grounds the graph's symbolic arguments with the knowledge base (the serving's cabbage, glass
// and plate, the blocking radish, a free dishwasher pose), its `arm` role to the best arm for the
// item at run time and every navigation to the base, decides the symbolic steps (nothing blocks
// or a radish was moved, a radish to restore or none, the table set or one more serving), has the
// motion planner simulate each transition and executes it in the world. A navigation to the area
// the base is already at is left out.
//
// The spec (domains/kitchen/kitchen.graph.yaml, or the folded kitchen_folded.graph.yaml) is read
// by hyper-arc name; an arc the interface does not know is an error in the spec
// (std::invalid_argument). An arc whose step a graph of the same serving did already grounds to
// nothing to do. A query of the motion level that finds no motion is told to the KB, which counts
// it as a failed execution: the arc answers NULL (a graph with the same configuration grounds it
// again) while that teaches the KB something.
#include <optional>
#include <vector>

#include "tamp/domains/kitchen/kitchen_knowledge_base.h"
#include "tamp/domains/kitchen/symbolic_kitchen_world.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::domains::kitchen {

class KitchenIdanInterface final : public idan::TmpInterface {
 public:
  KitchenIdanInterface(KitchenWorld& world, KitchenKnowledgeBase& kb,
                       KitchenMotionPlanner& planner);
  idan::ConfigurationId currentConfiguration() override { return kb_.configuration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override;
  double knowledgeBaseSeconds() const override { return kb_seconds_; }

 private:
  /// The primitives of `arc` in the KB's state; nothing when it does not apply there.
  std::optional<std::vector<Primitive>> ground(const idan::HyperArc& arc);
  KitchenWorld& world_;
  KitchenKnowledgeBase& kb_;
  KitchenMotionPlanner& planner_;
  double kb_seconds_ = 0.0;
};

}  // namespace tamp::domains::kitchen

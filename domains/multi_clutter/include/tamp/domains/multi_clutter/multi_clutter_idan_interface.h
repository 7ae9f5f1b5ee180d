#pragma once
// The TMP Interface between one robot's task planner and the multi_clutter domain (paper
// 5.2.4): each robot has its own graph network and its own interface, on the one shared world
// and knowledge base. It grounds a hyper-arc's arguments for its robot and current target, has
// the motion planner simulate the transition, executes it trying the next candidate while
// execution fails, and reports the new configuration, NULL (every execution failed, or no motion
// and the knowledge base learnt what was in the way), or that no motion exists.

#include <optional>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_knowledge_base.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::domains::multi_clutter {

class MultiClutterIdanInterface final : public idan::TmpInterface {
 public:
  MultiClutterIdanInterface(MultiClutterWorld& world, MultiClutterKnowledgeBase& kb,
                            MultiClutterMotionPlanner& planner, RobotId robot);

  /// The task the robot works on next (it takes one only after finishing the current one):
  /// retrieve `target`, or, with `store`, take it off the table for another robot (the graph's
  /// lift then stores it in the robot's safe space).
  void setTarget(ObjectId target, bool store = false) {
    target_ = target;
    store_target_ = store;
  }

  idan::ConfigurationId currentConfiguration() override { return kb_.configuration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override;
  double knowledgeBaseSeconds() const override { return grounding_seconds_; }

 private:
  std::optional<std::vector<Primitive>> ground(const idan::HyperArc& arc) const;

  MultiClutterWorld& world_;
  MultiClutterKnowledgeBase& kb_;
  MultiClutterMotionPlanner& planner_;
  RobotId robot_;
  ObjectId target_ = 0;
  bool store_target_ = false;
  double grounding_seconds_ = 0.0;
};

}  // namespace tamp::domains::multi_clutter

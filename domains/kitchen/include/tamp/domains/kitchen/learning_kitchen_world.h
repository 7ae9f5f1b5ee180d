#pragma once
// The kitchen world as both loops execute in it: every failed execution is told to the knowledge
// base (KitchenKnowledgeBase::executionFailed) with the state it was tried from, so that what one
// loop learns from a repeated failure the other learns the same way; then the run's observers.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tamp/domains/kitchen/kitchen_knowledge_base.h"
#include "tamp/domains/kitchen/symbolic_kitchen_world.h"

namespace tamp::domains::kitchen {

class LearningKitchenWorld final : public KitchenWorld {
 public:
  /// Told after every execution, with whether it succeeded (run observers); empty: none.
  using AfterExecution = std::function<void(const Primitive& p, bool done)>;
  LearningKitchenWorld(KitchenWorld& world, KitchenKnowledgeBase& kb, AfterExecution after = {})
      : world_(world), kb_(kb), after_(std::move(after)) {}
  bool execute(const Primitive& p) override {
    const KitchenState before = world_.state();
    const bool done = world_.execute(p);
    if (!done) kb_.executionFailed(before, p);
    if (after_) after_(p, done);
    return done;
  }
  const KitchenState& state() const override { return world_.state(); }
  std::size_t executions() const override { return world_.executions(); }
  std::size_t failures() const override { return world_.failures(); }
  const KitchenExecutionCounts& counts() const override { return world_.counts(); }
  std::vector<std::string> goalUnmet() const override { return world_.goalUnmet(); }

 private:
  KitchenWorld& world_;
  KitchenKnowledgeBase& kb_;
  AfterExecution after_;
};

}  // namespace tamp::domains::kitchen

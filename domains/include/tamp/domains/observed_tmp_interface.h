#pragma once
// A TMP interface that tells a RunObserver every transition answered by the interface it wraps;
// everything else is the wrapped interface's.

#include "tamp/domains/run_observer.h"

namespace tamp::domains {

class ObservedTmpInterface final : public idan::TmpInterface {
 public:
  /// `observer` may be null (then this only forwards).
  ObservedTmpInterface(idan::TmpInterface& inner, RunObserver* observer)
      : inner_(inner), observer_(observer) {}
  idan::ConfigurationId currentConfiguration() override { return inner_.currentConfiguration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override {
    const idan::TransitionResult r = inner_.execute(graph, arc);
    if (observer_) observer_->afterTransition(graph, arc, r);
    return r;
  }
  double knowledgeBaseSeconds() const override { return inner_.knowledgeBaseSeconds(); }
  std::vector<std::pair<idan::ArcId, double>> groundCosts(
      const idan::AugmentedGraph& graph) override {
    return inner_.groundCosts(graph);
  }

 private:
  idan::TmpInterface& inner_;
  RunObserver* observer_;
};

}  // namespace tamp::domains

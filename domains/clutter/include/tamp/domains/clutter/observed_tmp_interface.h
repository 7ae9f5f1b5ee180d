#pragma once
// A TMP interface that tells a ClutterRunObserver every transition answered by the interface it
// wraps; everything else is the wrapped interface's.

#include "tamp/domains/clutter/clutter_run_observer.h"

namespace tamp::domains::clutter {

class ObservedTmpInterface final : public idan::TmpInterface {
 public:
  /// `observer` may be null (then this only forwards).
  ObservedTmpInterface(idan::TmpInterface& inner, ClutterRunObserver* observer)
      : inner_(inner), observer_(observer) {}
  idan::ConfigurationId currentConfiguration() override { return inner_.currentConfiguration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override {
    const idan::TransitionResult r = inner_.execute(graph, arc);
    if (observer_) observer_->afterTransition(graph, arc, r);
    return r;
  }
  double knowledgeBaseSeconds() const override { return inner_.knowledgeBaseSeconds(); }

 private:
  idan::TmpInterface& inner_;
  ClutterRunObserver* observer_;
};

}  // namespace tamp::domains::clutter

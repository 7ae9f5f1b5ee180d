#include "tamp/domains/clutter/target_grasp_query.h"

namespace tamp::domains::clutter {

TargetGraspQuery::TargetGraspQuery(ClutterKnowledgeBase& kb, ClutterMotionPlanner& planner,
                                   bool enabled)
    : kb_(kb), planner_(planner), enabled_(enabled && planner.decidesGraspFeasibility()) {}

bool TargetGraspQuery::ask() {
  if (!enabled_ || asked_in_ == kb_.configuration()) return false;
  const ClutterState& state = kb_.state();
  const ObjectId target = kb_.instance().target;
  if (state.location(target) != Location::kTable || kb_.currentBlockingSet().empty()) return false;
  const auto arm = kb_.armFor(state, target);
  if (!arm) return false;
  asked_in_ = kb_.configuration();
  ClutterInstance unblocked = kb_.instance();
  unblocked.blockers[target].clear();
  const Primitive grasp{PrimitiveKind::kGrasp, target, *arm};
  if (planner_.simulate({grasp}, state.over(unblocked)) == 0) return false;
  kb_.targetHasAGrasp();
  return true;
}

}  // namespace tamp::domains::clutter

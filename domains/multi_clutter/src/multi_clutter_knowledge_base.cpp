#include "tamp/domains/multi_clutter/multi_clutter_knowledge_base.h"

namespace tamp::domains::multi_clutter {

MultiClutterKnowledgeBase::MultiClutterKnowledgeBase(const MultiClutterInstance& instance)
    : instance_(&instance), state_(instance) {}

std::uint64_t MultiClutterKnowledgeBase::perceive(const MultiClutterState& reading) {
  if (!(reading == state_)) {
    state_ = reading;
    ++history_;
  }
  return configuration();
}

const std::vector<ObjectId>& MultiClutterKnowledgeBase::closure(RobotId r, ObjectId t) const {
  auto it = closures_.find({r, t});
  if (it == closures_.end())
    it = closures_
             .emplace(std::pair{r, t},
                      instance_->blockingClosure(r, t).value_or(std::vector<ObjectId>{}))
             .first;
  return it->second;
}

std::vector<ObjectId> MultiClutterKnowledgeBase::blockingSet(RobotId r, ObjectId t) const {
  std::vector<ObjectId> out;
  for (ObjectId o : closure(r, t))
    if (state_.onTable(o)) out.push_back(o);
  return out;
}

std::optional<ObjectId> MultiClutterKnowledgeBase::ground(std::string_view argument, RobotId r,
                                                          ObjectId target) const {
  if (argument == "target") return target;
  if (argument == "held_object") return state_.held(r);
  if (argument == "blocking_object_closest_to_robot") {
    std::optional<ObjectId> best;
    for (ObjectId o : closure(r, target)) {
      if (!state_.onTable(o) || !state_.isFree(r, o)) continue;
      if (!best || instance_->distanceToRobot(r, o) < instance_->distanceToRobot(r, *best))
        best = o;
    }
    return best;
  }
  return std::nullopt;
}

}  // namespace tamp::domains::multi_clutter

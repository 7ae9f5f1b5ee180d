#include "tamp/domains/multi_clutter/multi_clutter_knowledge_base.h"

#include <algorithm>
#include <string>

namespace tamp::domains::multi_clutter {

MultiClutterKnowledgeBase::MultiClutterKnowledgeBase(const MultiClutterInstance& instance)
    : instance_(&instance), state_(instance) {}

std::uint64_t MultiClutterKnowledgeBase::perceive(const MultiClutterState& reading) {
  if (!(reading == state_)) {
    state_ = reading.over(*instance_);
    ++history_;
    no_way_in_.clear();  // the robots or the objects moved
    place_blocked_.clear();
  }
  return configuration();
}

bool MultiClutterKnowledgeBase::learn(const GraspObstruction& obstruction) {
  const RobotId r = obstruction.grasp.robot;
  const ObjectId x = obstruction.grasp.object;
  if (!instance_->reachable(r, x)) return false;
  const auto contains = [](const std::vector<ObjectId>& v, ObjectId o) {
    return std::find(v.begin(), v.end(), o) != v.end();
  };
  const auto waitsFor = [&](ObjectId o, ObjectId of) {
    return contains(*instance_->blockingClosure(r, o), of);
  };
  // What the geometry says must leave before b, when that refutes the plane's b waiting for x:
  // nothing when b has a way in now (with x in place); else the movable objects in b's own way,
  // when x is not among them and some are (none of which waits for b or x).
  const auto refutation = [&](ObjectId b) -> std::optional<std::vector<ObjectId>> {
    if (contains(obstruction.graspable, b)) return std::vector<ObjectId>{};
    const auto way = obstruction.their_way.find(b);
    if (way == obstruction.their_way.end() || contains(way->second, x)) return std::nullopt;
    std::vector<ObjectId> first;
    for (ObjectId o : way->second)
      if (o != b && !instance_->isTarget(o) && state_.onTable(o) && instance_->reachable(r, o) &&
          !waitsFor(o, b) && !waitsFor(o, x))
        first.push_back(o);
    if (first.empty()) return std::nullopt;
    return first;
  };
  const std::vector<ObjectId> known = *instance_->obstacles(r, x);
  std::vector<ObjectId> added;
  bool freed = false;
  for (ObjectId b : obstruction.in_the_way) {
    if (b == x || !state_.onTable(b) || !instance_->reachable(r, b) || contains(known, b)) continue;
    // b -> x would close a cycle when x must leave before b. When the geometry refutes what b
    // waits for, b's obstacles become what the geometry found in its way, and b goes first.
    // A target is never re-arranged (its task retrieves it), so never an obstacle; but a target
    // waiting for x is freed the same way: its task grasps it next.
    std::optional<std::vector<ObjectId>> refuted;
    if (waitsFor(b, x)) {
      refuted = refutation(b);
      if (!refuted && !instance_->isTarget(b)) continue;
    }
    if (refuted) {
      revise();
      dropped_blockers_ += revised_->obstacles(r, b)->size();
      revised_->clearObstacles(r, b);
      revised_->addObstacles(r, b, *refuted);
      learned_blockers_ += refuted->size();
      freed = true;
    }
    if (!instance_->isTarget(b)) added.push_back(b);
  }
  // Nothing movable to learn: the grasp has no way in here (a freed target aside, which is no
  // way in to x either).
  const bool noted = added.empty() && no_way_in_.insert({r, x}).second;
  if (noted) ++no_motion_noted_;
  if (!added.empty()) {
    revise();
    revised_->addObstacles(r, x, added);
    learned_blockers_ += added.size();
  }
  // What the motion level found in the way of a neighbour without a way in is learnt for it as
  // for x (the movable objects, none closing a cycle), so that they go before it.
  bool theirs = false;
  for (const auto& [b, way] : obstruction.their_way) {
    if (instance_->isTarget(b) || !state_.onTable(b) || !instance_->reachable(r, b)) continue;
    for (ObjectId o : way) {
      if (o == b || instance_->isTarget(o) || !state_.onTable(o) || !instance_->reachable(r, o) ||
          contains(*instance_->obstacles(r, b), o) || waitsFor(o, b))
        continue;
      revise();
      revised_->addObstacles(r, b, {o});
      ++learned_blockers_;
      theirs = true;
    }
  }
  // An object the robot has a way in to now, as things stand, waits for nothing: the geometry
  // refutes the obstacles the relation has for it, so it may go first (a target: its task grasps
  // it next).
  for (ObjectId g : obstruction.graspable_now) {
    if (!state_.onTable(g) || !instance_->reachable(r, g) || instance_->obstacles(r, g)->empty())
      continue;
    revise();
    dropped_blockers_ += revised_->obstacles(r, g)->size();
    revised_->clearObstacles(r, g);
    freed = true;
  }
  closures_.clear();
  return noted || freed || !added.empty() || theirs;
}

void MultiClutterKnowledgeBase::revise() {
  if (revised_) return;
  revised_ = std::make_unique<MultiClutterInstance>(*instance_);
  instance_ = revised_.get();
  state_ = state_.over(*instance_);
}

bool MultiClutterKnowledgeBase::executionFailed(const Primitive& p) {
  const std::string key = std::to_string(configuration()) + '#' + toString(p.kind) + ' ' +
                          std::to_string(p.object) + ' ' + std::to_string(p.robot);
  if (!failed_.failed(key)) return false;
  const bool news = p.kind == Primitive::Kind::kGrasp
                        ? no_way_in_.insert({p.robot, p.object}).second
                        : place_blocked_.insert(p.robot).second;
  if (news) ++learned_from_executions_;
  return news;
}

void MultiClutterKnowledgeBase::learnFromExecutions(MultiClutterWorld& world) {
  // Told inside execute(), before the loop perceives the outcome: the KB's configuration is the
  // one the primitive was executed from (a failure leaves the state as it was).
  world.observeExecutions([this, &world](const Primitive& p, bool succeeded) {
    if (!succeeded && !world.lastFailureDrawn()) executionFailed(p);
  });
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
      if (!state_.onTable(o) || !state_.isFree(r, o) || noWayIn(r, o)) continue;
      if (!best || instance_->distanceToRobot(r, o) < instance_->distanceToRobot(r, *best))
        best = o;
    }
    return best;
  }
  return std::nullopt;
}

}  // namespace tamp::domains::multi_clutter

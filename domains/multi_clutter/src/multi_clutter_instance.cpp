#include "tamp/domains/multi_clutter/multi_clutter_instance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "tamp/domains/multi_clutter/obstacle_identification.h"

namespace tamp::domains::multi_clutter {

MultiClutterInstance::MultiClutterInstance(MultiClutterScene scene) : scene_(std::move(scene)) {
  known_.assign(numRobots(), std::vector<bool>(numObjects(), false));
  obstacles_.assign(numRobots(), std::vector<std::optional<std::vector<ObjectId>>>(numObjects()));
}

MultiClutterInstance::MultiClutterInstance(MultiClutterScene scene, GivenGraspAngles given)
    : MultiClutterInstance(std::move(scene)) {
  if (given.angles.size() != numRobots() ||
      std::any_of(given.angles.begin(), given.angles.end(),
                  [&](const auto& by_object) { return by_object.size() != numObjects(); }))
    throw std::invalid_argument("MultiClutterInstance: given grasp angles for " +
                                std::to_string(given.angles.size()) + " robots, expected " +
                                std::to_string(numRobots()) + " robots x " +
                                std::to_string(numObjects()) + " objects");
  given_ = std::move(given);
}

const std::optional<std::vector<ObjectId>>& MultiClutterInstance::obstacles(RobotId r,
                                                                            ObjectId o) const {
  if (!known_[r][o]) {
    obstacles_[r][o] = given_ ? identifyObstacles(scene_, r, o, given_->angles[r][o])
                              : identifyObstacles(scene_, r, o);
    known_[r][o] = true;
  }
  return obstacles_[r][o];
}

std::optional<std::vector<ObjectId>> MultiClutterInstance::blockingClosure(
    RobotId r, ObjectId object, const std::vector<bool>& gone) const {
  if (!reachable(r, object)) return std::nullopt;
  // Iterative post-order: a blocker is listed after its own blockers. O_{r,x} holds only objects
  // nearer the robot than x, so the relation is acyclic and every member is reachable; what
  // addObstacles adds keeps both.
  std::vector<ObjectId> order;
  std::vector<char> seen(numObjects(), 0);
  std::vector<std::pair<ObjectId, std::size_t>> stack{{object, 0}};
  seen[object] = 1;
  while (!stack.empty()) {
    auto& [o, next] = stack.back();
    const std::vector<ObjectId>& blockers = *obstacles(r, o);
    if (next < blockers.size()) {
      const ObjectId b = blockers[next++];
      if (!seen[b] && !(b < gone.size() && gone[b]) && reachable(r, b)) {
        seen[b] = 1;
        stack.push_back({b, 0});
      }
      continue;
    }
    if (o != object) order.push_back(o);
    stack.pop_back();
  }
  return order;
}

void MultiClutterInstance::addObstacles(RobotId r, ObjectId o,
                                        const std::vector<ObjectId>& objects) {
  obstacles(r, o);  // identified first, so the plane's set is kept
  std::vector<ObjectId>& set = *obstacles_[r][o];
  for (ObjectId b : objects)
    if (std::find(set.begin(), set.end(), b) == set.end()) set.push_back(b);
  std::sort(set.begin(), set.end());
}

void MultiClutterInstance::clearObstacles(RobotId r, ObjectId o) {
  obstacles(r, o);  // identified first, so that it is not identified again later
  obstacles_[r][o]->clear();
}

double MultiClutterInstance::distanceToRobot(RobotId r, ObjectId o) const {
  const Point b = scene_.robots[r].base, c = scene_.objects[o].center;
  return std::hypot(c.x - b.x, c.y - b.y);
}

idan::AllocationProblem MultiClutterInstance::allocationProblem() const {
  idan::AllocationProblem p;
  p.robots = numRobots();
  p.tasks = numTasks();
  p.obstacles.resize(p.robots);
  for (RobotId r = 0; r < p.robots; ++r)
    for (std::size_t t = 0; t < p.tasks; ++t) {
      const auto& set = obstacles(r, target(t));
      p.obstacles[r].push_back(
          set ? std::optional<std::vector<idan::AllocationObject>>(
                    std::vector<idan::AllocationObject>(set->begin(), set->end()))
              : std::nullopt);
    }
  return p;
}

}  // namespace tamp::domains::multi_clutter

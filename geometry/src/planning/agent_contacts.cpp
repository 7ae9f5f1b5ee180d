#include "tamp/geometry/planning/agent_contacts.h"

#include <set>

#include "tamp/geometry/robot/robot_library.h"

namespace tamp::geometry {

std::vector<std::pair<std::string, std::string>> agentContacts(const PlanningContext& context,
                                                               const Agent& a, const Agent& b) {
  const auto partsOf = [&](const Agent& agent) {
    std::set<std::string> names;
    for (int l : agentLinks(*context.robot, agent)) names.insert(context.robot->links()[l].name);
    if (const auto held = context.heldBy(agent.spec.name)) names.insert(*held);
    return names;
  };
  const std::set<std::string> of_a = partsOf(a), of_b = partsOf(b);
  // Only the robot and what it holds: the scene's bodies are no part of the question.
  CollisionWorld world = context.collisionWorld();
  world.obstacles.clear();
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [x, y] : context.checker(world)->collidingPairs(context.state))
    if ((of_a.count(x) && of_b.count(y)) || (of_a.count(y) && of_b.count(x)))
      out.emplace_back(x, y);
  return out;
}

}  // namespace tamp::geometry

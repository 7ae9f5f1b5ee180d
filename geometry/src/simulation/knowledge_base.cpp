#include "tamp/geometry/simulation/knowledge_base.h"

#include <functional>
#include <random>

namespace tamp::geometry {

KnowledgeBase::KnowledgeBase(std::shared_ptr<const RobotModel> robot,
                             const Eigen::Isometry3d& robot_base, Configuration initial,
                             GraspOptions grasp_options, std::uint64_t seed)
    : robot_(std::move(robot)),
      robot_base_(robot_base),
      grasp_options_(grasp_options),
      seed_(seed) {
  history_.push_back(std::move(initial));
}

void KnowledgeBase::update(Configuration configuration) {
  history_.push_back(std::move(configuration));
}

const ObstacleIdentification& KnowledgeBase::obstacles(const std::string& target,
                                                       const std::string& agent) {
  const auto key = std::make_tuple(currentIndex(), target, agent);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  // Seeded per question so that the answer does not depend on the order of questions.
  std::mt19937_64 rng(seed_ * 0x9E3779B97F4A7C15ull ^
                      std::hash<std::string>{}(target + "|" + agent) ^
                      static_cast<std::uint64_t>(currentIndex()));
  const Configuration& c = current();
  ObstacleIdentification r = identifyObstacles(c.scene, target, *robot_, robot_->agent(agent),
                                               robot_base_, c.robot_state, rng, grasp_options_);
  return cache_.emplace(key, std::move(r)).first->second;
}

std::map<std::string, std::vector<std::string>> KnowledgeBase::blockingRelation(
    const std::string& agent) {
  std::map<std::string, std::vector<std::string>> out;
  for (const Body& b : current().scene.movable) out[b.name] = blockers(b.name, agent);
  return out;
}

}  // namespace tamp::geometry

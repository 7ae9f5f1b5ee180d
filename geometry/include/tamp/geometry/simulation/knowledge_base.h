#pragma once
// KnowledgeBase: the robot's belief. It keeps the current configuration (scene + robot state),
// the history of configurations, and facts derived from geometry on demand, cached per
// configuration: which objects block the grasp corridor of a target for an agent (obstacle
// identification of paper 5.2.1, planning/obstacle_identification.h).

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "tamp/geometry/planning/obstacle_identification.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

struct Configuration {
  Scene scene;
  Eigen::VectorXd robot_state;
};

class KnowledgeBase {
 public:
  KnowledgeBase(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& robot_base,
                Configuration initial, GraspOptions grasp_options = {}, std::uint64_t seed = 1);

  /// A new configuration (e.g. from ScenePerception after an execution) becomes current.
  void update(Configuration configuration);
  const Configuration& current() const { return history_.back(); }
  int currentIndex() const { return static_cast<int>(history_.size()) - 1; }
  const std::vector<Configuration>& history() const { return history_; }

  /// Obstacle identification for `target` and `agent` in the current configuration (cached).
  const ObstacleIdentification& obstacles(const std::string& target, const std::string& agent);
  /// The objects to move before `agent` can grasp `target` (empty when none or unreachable).
  const std::vector<std::string>& blockers(const std::string& target, const std::string& agent) {
    return obstacles(target, agent).obstacles;
  }
  /// blockers() for every movable object.
  std::map<std::string, std::vector<std::string>> blockingRelation(const std::string& agent);

 private:
  std::shared_ptr<const RobotModel> robot_;
  Eigen::Isometry3d robot_base_;
  GraspOptions grasp_options_;
  std::uint64_t seed_;
  std::vector<Configuration> history_;
  std::map<std::tuple<int, std::string, std::string>, ObstacleIdentification> cache_;
};

}  // namespace tamp::geometry

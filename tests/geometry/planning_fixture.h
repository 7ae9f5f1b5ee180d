#pragma once
// Shared by the planning tests and benchmarks: a Panda at the origin in front of a seeded table
// scene, and seeded random valid states.

#include <random>
#include <string>

#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tamp::geometry::testing {

inline std::string robotsDir() {
  return std::string(TAMP_DOMAINS_DIR) + "/robots";
}

inline TableSceneOptions pandaTableOptions(int objects, std::uint64_t seed) {
  TableSceneOptions o;
  o.object_count = objects;
  o.seed = seed;
  o.reach = {{Eigen::Vector3d(0, 0, 0.333), 0.8}};
  o.table_size = Eigen::Vector3d(0.7, 1.4, 0.04);
  if (objects > 40) {  // dense clutter: smaller objects packed closer, as in the paper's 64
    o.min_radius = 0.015;
    o.max_radius = 0.025;
    o.clearance = 0.01;
  }
  return o;
}

/// Panda "ready" configuration (franka_ros), fingers closed.
inline Eigen::VectorXd pandaReady(const RobotModel& robot) {
  Eigen::VectorXd q = robot.defaultState();
  const double ready[7] = {0, -0.785, 0, -2.356, 0, 1.571, 0.785};
  for (int i = 0; i < 7; ++i) q[i] = ready[i];
  return q;
}

/// Uniform random states (all variables) until one is valid.
inline Eigen::VectorXd randomValidState(const RobotModel& robot, CollisionChecker& checker,
                                        std::mt19937_64& rng, const Eigen::VectorXd& base) {
  const Agent& arm = robot.agents().front();
  for (;;) {
    Eigen::VectorXd q = base;
    for (int v : arm.variables)
      q[v] = std::uniform_real_distribution<double>(robot.lowerLimit(v), robot.upperLimit(v))(rng);
    if (checker.isValid(q)) return q;
  }
}

}  // namespace tamp::geometry::testing

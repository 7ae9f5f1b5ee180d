#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "tamp/geometry/robot/robot_model.h"

namespace tamp::geometry {

/// The project's three robot models from domains/robots/ with their agents and grippers:
/// "panda" (agent "arm"), "baxter" ("left_arm", "right_arm"), "pr2" ("left_arm", "right_arm",
/// "torso", "base"). `robots_dir` is the folder holding the URDF files.
std::shared_ptr<const RobotModel> loadRobot(const std::string& name, const std::string& robots_dir);

/// One copy of a robot in a team: its name and where its root link stands in the world.
struct TeamMember {
  std::string name;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
};

/// Several copies of one of the project's robots as one model, so that every query and the
/// Simulator see them together: copy i's links and joints are renamed `name_i + "_" + name`, its
/// root is fixed to a common root link "world" (at the identity: plan with the identity base) at
/// `base_i`, and its agents are named `name_i` (a one-agent robot such as the Panda) or
/// `name_i + "_" + agent`. Moving one agent leaves the others where they are, as self-collision
/// obstacles at their configuration: each robot plans around the others as they stand. Throws
/// GeometryError for an unknown robot, no members or two members of one name.
std::shared_ptr<const RobotModel> loadRobotTeam(const std::string& name,
                                                const std::string& robots_dir,
                                                const std::vector<TeamMember>& members);

/// The links of `agent`: its chain's base link and every link below it (fingers included).
std::vector<int> agentLinks(const RobotModel& robot, const Agent& agent);

}  // namespace tamp::geometry

#pragma once

#include <memory>
#include <string>

#include "tamp/geometry/robot/robot_model.h"

namespace tamp::geometry {

/// The project's three robot models from domains/robots/ with their agents and grippers:
/// "panda" (agent "arm"), "baxter" ("left_arm", "right_arm"), "pr2" ("left_arm", "right_arm",
/// "torso", "base"). `robots_dir` is the folder holding the URDF files.
std::shared_ptr<const RobotModel> loadRobot(const std::string& name, const std::string& robots_dir);

}  // namespace tamp::geometry

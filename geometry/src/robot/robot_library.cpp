#include "tamp/geometry/robot/robot_library.h"

#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {

std::shared_ptr<const RobotModel> loadRobot(const std::string& name,
                                            const std::string& robots_dir) {
  const std::string path = robots_dir + "/" + name + ".urdf";
  if (name == "panda") {
    GripperSpec g{"panda_hand_tcp",
                  Eigen::Vector3d::UnitZ(),
                  Eigen::Vector3d::UnitY(),
                  {"panda_finger_joint1", "panda_finger_joint2"},
                  0.08,
                  0.1034 - 0.066};  // TCP to the front of the hand box
    return RobotModel::loadFile(path, {{"arm", "panda_link0", "panda_hand_tcp", g}});
  }
  if (name == "baxter") {
    std::vector<AgentSpec> agents;
    std::vector<LinkPair> disabled;
    for (const std::string side : {"left", "right"}) {
      GripperSpec g{side + "_gripper",
                    Eigen::Vector3d::UnitZ(),
                    Eigen::Vector3d::UnitY(),
                    {side + "_gripper_l_finger_joint", side + "_gripper_r_finger_joint"},
                    0.016 + 2 * 0.020833,  // pad gap 0.016 closed plus twice the stroke
                    0.1327 - 0.029,        // endpoint to the gripper base cylinder
                    0.016};
      agents.push_back({side + "_arm", side + "_arm_mount", side + "_gripper", g});
      // The pairs of the forearm, wrist and hand that baxter_moveit_config's SRDF
      // (baxter_base.srdf.xacro) disables as "Never" in collision: their URDF cylinders (6 cm
      // radius) overlap in many wrist poses the real links reach without touching.
      for (const auto& [a, b] : {std::pair{"lower_elbow", "lower_forearm"},
                                 {"lower_elbow", "wrist"},
                                 {"upper_forearm", "wrist"},
                                 {"lower_elbow", "hand"},
                                 {"upper_forearm", "hand"},
                                 {"lower_forearm", "hand"}})
        disabled.emplace_back(side + "_" + a, side + "_" + b);
    }
    return RobotModel::loadFile(path, agents, disabled);
  }
  if (name == "pr2") {
    std::vector<AgentSpec> agents;
    for (const std::string side : {"left", "right"}) {
      const std::string p = side.substr(0, 1);
      GripperSpec g{p + "_gripper_tool_frame",
                    Eigen::Vector3d::UnitX(),
                    Eigen::Vector3d::UnitY(),
                    {p + "_gripper_l_finger_joint", p + "_gripper_r_finger_joint"},
                    0.09,
                    0.18 - 0.125};  // tool frame to the palm box front
      agents.push_back({side + "_arm", "torso_lift_link", p + "_gripper_tool_frame", g});
    }
    agents.push_back({"torso", "base_link", "torso_lift_link", std::nullopt});
    agents.push_back({"base", "odom", "base_footprint", std::nullopt});
    return RobotModel::loadFile(path, agents);
  }
  throw GeometryError("loadRobot: unknown robot '" + name + "' (expected panda, baxter or pr2)");
}

}  // namespace tamp::geometry

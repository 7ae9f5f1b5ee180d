#include "tamp/geometry/robot/robot_library.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {
namespace {

// What loadRobot gives RobotModel besides the URDF file.
struct RobotDescription {
  std::vector<AgentSpec> agents;
  std::vector<LinkPair> disabled;
};

RobotDescription describe(const std::string& name) {
  RobotDescription d;
  if (name == "panda") {
    GripperSpec g{"panda_hand_tcp",
                  Eigen::Vector3d::UnitZ(),
                  Eigen::Vector3d::UnitY(),
                  {"panda_finger_joint1", "panda_finger_joint2"},
                  0.08,
                  0.1034 - 0.066};  // TCP to the front of the hand box
    d.agents = {{"arm", "panda_link0", "panda_hand_tcp", g}};
    return d;
  }
  if (name == "baxter") {
    for (const std::string side : {"left", "right"}) {
      GripperSpec g{side + "_gripper",
                    Eigen::Vector3d::UnitZ(),
                    Eigen::Vector3d::UnitY(),
                    {side + "_gripper_l_finger_joint", side + "_gripper_r_finger_joint"},
                    0.016 + 2 * 0.020833,  // pad gap 0.016 closed plus twice the stroke
                    0.1327 - 0.029,        // endpoint to the gripper base cylinder
                    0.016};
      d.agents.push_back({side + "_arm", side + "_arm_mount", side + "_gripper", g});
      // The pairs of the forearm, wrist and hand that baxter_moveit_config's SRDF
      // (baxter_base.srdf.xacro) disables as "Never" in collision: their URDF cylinders (6 cm
      // radius) overlap in many wrist poses the real links reach without touching.
      for (const auto& [a, b] : {std::pair{"lower_elbow", "lower_forearm"},
                                 {"lower_elbow", "wrist"},
                                 {"upper_forearm", "wrist"},
                                 {"lower_elbow", "hand"},
                                 {"upper_forearm", "hand"},
                                 {"lower_forearm", "hand"}})
        d.disabled.emplace_back(side + "_" + a, side + "_" + b);
    }
    return d;
  }
  if (name == "pr2") {
    for (const std::string side : {"left", "right"}) {
      const std::string p = side.substr(0, 1);
      GripperSpec g{p + "_gripper_tool_frame",
                    Eigen::Vector3d::UnitX(),
                    Eigen::Vector3d::UnitY(),
                    {p + "_gripper_l_finger_joint", p + "_gripper_r_finger_joint"},
                    0.09,
                    0.18 - 0.125};  // tool frame to the palm box front
      d.agents.push_back({side + "_arm", "torso_lift_link", p + "_gripper_tool_frame", g});
    }
    d.agents.push_back({"torso", "base_link", "torso_lift_link", std::nullopt});
    d.agents.push_back({"base", "odom", "base_footprint", std::nullopt});
    return d;
  }
  throw GeometryError("loadRobot: unknown robot '" + name + "' (expected panda, baxter or pr2)");
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw GeometryError(path + ": cannot open URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The text without its XML comments (an unterminated one is kept, as text).
std::string withoutComments(const std::string& text) {
  std::string out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t open = text.find("<!--", at);
    const std::size_t close = open == std::string::npos ? open : text.find("-->", open + 4);
    if (close == std::string::npos) return out.append(text, at, std::string::npos);
    out.append(text, at, open - at);
    at = close + 3;
  }
}

// Every name="...", link="..." and joint="..." attribute with `prefix` before its value.
std::string prefixedReferences(const std::string& text, const std::string& prefix) {
  static const std::string kAttributes[] = {"name=\"", "link=\"", "joint=\""};
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::string* match = nullptr;
    if (i == 0 || !word(text[i - 1]))
      for (const std::string& a : kAttributes)
        if (text.compare(i, a.size(), a) == 0) match = &a;
    if (match) {
      out += *match + prefix;
      i += match->size();
    } else {
      out += text[i++];
    }
  }
  return out;
}

// The URDF's elements inside <robot>, every name, link and joint reference prefixed.
std::string prefixedBody(const std::string& urdf, const std::string& path,
                         const std::string& prefix) {
  const std::string without_comments = withoutComments(urdf);
  const std::size_t open = without_comments.find("<robot");
  const std::size_t body = open == std::string::npos ? open : without_comments.find('>', open);
  const std::size_t close = without_comments.rfind("</robot>");
  if (body == std::string::npos || close == std::string::npos || close < body)
    throw GeometryError(path + ": expected one <robot> element");
  const std::string inner = without_comments.substr(body + 1, close - body - 1);
  return prefixedReferences(inner, prefix);
}

std::string originXml(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d ypr = pose.linear().eulerAngles(2, 1, 0);  // R = Rz(y) Ry(p) Rx(r)
  std::ostringstream out;
  out << std::setprecision(17) << "<origin xyz=\"" << pose.translation().x() << " "
      << pose.translation().y() << " " << pose.translation().z() << "\" rpy=\"" << ypr.z() << " "
      << ypr.y() << " " << ypr.x() << "\"/>";
  return out.str();
}

}  // namespace

std::shared_ptr<const RobotModel> loadRobot(const std::string& name,
                                            const std::string& robots_dir) {
  const RobotDescription d = describe(name);
  return RobotModel::loadFile(robots_dir + "/" + name + ".urdf", d.agents, d.disabled);
}

std::shared_ptr<const RobotModel> loadRobotTeam(const std::string& name,
                                                const std::string& robots_dir,
                                                const std::vector<TeamMember>& members) {
  const RobotDescription d = describe(name);
  const std::string path = robots_dir + "/" + name + ".urdf";
  if (members.empty()) throw GeometryError("loadRobotTeam: no members");
  std::set<std::string> names;
  for (const TeamMember& m : members)
    if (!names.insert(m.name).second)
      throw GeometryError("loadRobotTeam: two members named '" + m.name + "'");
  const std::string urdf = readFile(path);
  const std::string root = loadRobot(name, robots_dir)->links().front().name;
  std::ostringstream team;
  team << "<?xml version=\"1.0\"?>\n<robot name=\"" << name
       << "_team\">\n  <link name=\"world\"/>\n";
  std::vector<AgentSpec> agents;
  std::vector<LinkPair> disabled;
  for (const TeamMember& m : members) {
    const std::string p = m.name + "_";
    team << prefixedBody(urdf, path, p) << "  <joint name=\"" << p << "mount\" type=\"fixed\">"
         << "<parent link=\"world\"/><child link=\"" << p << root << "\"/>" << originXml(m.base)
         << "</joint>\n";
    for (AgentSpec a : d.agents) {
      a.name = d.agents.size() == 1 ? m.name : p + a.name;
      a.base_link = p + a.base_link;
      a.tip_link = p + a.tip_link;
      if (a.gripper) {
        a.gripper->tool_link = p + a.gripper->tool_link;
        for (std::string& j : a.gripper->finger_joints) j = p + j;
      }
      agents.push_back(a);
    }
    for (const auto& [a, b] : d.disabled) disabled.emplace_back(p + a, p + b);
  }
  team << "</robot>\n";
  return RobotModel::loadString(
      team.str(), path + " (team of " + std::to_string(members.size()) + ")", agents, disabled);
}

std::vector<int> agentLinks(const RobotModel& robot, const Agent& agent) {
  std::vector<int> out;
  const auto& links = robot.links();
  std::vector<bool> below(links.size(), false);
  for (std::size_t l = 0; l < links.size(); ++l) {  // parents come before children
    const int joint = links[l].parent_joint;
    below[l] = static_cast<int>(l) == agent.base_link ||
               (joint >= 0 && below[robot.joints()[joint].parent_link]);
    if (below[l]) out.push_back(static_cast<int>(l));
  }
  return out;
}

}  // namespace tamp::geometry

#pragma once
// RobotModel: a robot loaded from URDF (urdfdom), with its collision geometry and the agents
// (kinematic chains such as "left_arm", "right_arm", "base") that planners move independently.
//
// A robot state is one Eigen::VectorXd over all movable joints ("variables", depth-first from the
// root link). forwardKinematics() computes every link pose in the robot's root frame with a
// plain tree walk (used by collision checking, ~1 us); each agent also gets a KDL chain
// (kinematicChain()) for IK. The model is immutable after loading and safe to share between
// threads.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tamp/geometry/shape.h"

namespace tamp::geometry {

class KinematicChain;

enum class JointType { Fixed, Revolute, Continuous, Prismatic };

struct LinkCollision {
  Shape shape;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
};

struct Link {
  std::string name;
  int parent_joint = -1;  ///< -1 for the root
  std::vector<LinkCollision> collisions;
};

struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  int variable = -1;  ///< index into the state vector, -1 when fixed
  double lower = 0.0;
  double upper = 0.0;
  int mimic_variable = -1;  ///< when the URDF says <mimic>: value = multiplier * q[mimic] + offset
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;
};

/// Gripper facts the grasp generator needs (not in URDF, so given by the robot's description).
struct GripperSpec {
  std::string tool_link;                                     ///< frame between the finger tips
  Eigen::Vector3d approach_axis = Eigen::Vector3d::UnitZ();  ///< in the tool frame
  Eigen::Vector3d closing_axis = Eigen::Vector3d::UnitY();   ///< in the tool frame
  std::vector<std::string> finger_joints;  ///< each moves by half the change of the gap
  double max_opening = 0.08;               ///< gap between the pads when fully open
  double palm_depth = 0.03;                ///< distance from the tool frame back to the palm
  double closed_gap = 0.0;                 ///< gap with the finger joints at 0
};

/// An independently planned kinematic chain of a robot.
struct AgentSpec {
  std::string name;
  std::string base_link;
  std::string tip_link;
  std::optional<GripperSpec> gripper;
};

struct Agent {
  AgentSpec spec;
  int base_link = -1;
  int tip_link = -1;
  std::vector<int> variables;  ///< robot state indices of the chain's joints, base to tip
  std::vector<int> gripper_variables;
  std::shared_ptr<const KinematicChain> chain;
};

/// Two links by name whose self-collision is never checked (an SRDF `disable_collisions` entry).
using LinkPair = std::pair<std::string, std::string>;

class RobotModel {
 public:
  /// Loads a URDF file; throws GeometryError naming the file and what is wrong (also for a link
  /// of `disabled_collisions` the file does not have).
  static std::shared_ptr<const RobotModel> loadFile(
      const std::string& path, const std::vector<AgentSpec>& agents,
      const std::vector<LinkPair>& disabled_collisions = {});
  /// Same from a string; `source` names it in error messages.
  static std::shared_ptr<const RobotModel> loadString(
      const std::string& urdf_xml, const std::string& source, const std::vector<AgentSpec>& agents,
      const std::vector<LinkPair>& disabled_collisions = {});

  const std::string& name() const { return name_; }
  const std::vector<Link>& links() const { return links_; }  ///< parents before children
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<Agent>& agents() const { return agents_; }
  int variableCount() const { return static_cast<int>(variable_joints_.size()); }
  const std::string& variableName(int v) const { return joints_[variable_joints_[v]].name; }
  double lowerLimit(int v) const { return joints_[variable_joints_[v]].lower; }
  double upperLimit(int v) const { return joints_[variable_joints_[v]].upper; }

  std::optional<int> linkIndex(const std::string& name) const;
  std::optional<int> variableIndex(const std::string& joint_name) const;
  /// Throws GeometryError listing the known agents when `name` is unknown.
  const Agent& agent(const std::string& name) const;

  /// All variables at 0, clamped into their limits.
  Eigen::VectorXd defaultState() const;
  bool withinLimits(const Eigen::VectorXd& state, double tolerance = 1e-9) const;

  /// Pose of every link in the root frame; `poses` is resized to links().size().
  void forwardKinematics(const Eigen::VectorXd& state, std::vector<Eigen::Isometry3d>& poses) const;
  Eigen::Isometry3d linkPose(const Eigen::VectorXd& state, int link) const;

  /// True when no movable joint lies between the root and `link` (it can never move).
  bool isStaticLink(int link) const { return static_link_[link]; }
  /// Nearest ancestor link that carries collision geometry, or -1.
  int geometricParent(int link) const;
  /// Whether self-collision between links `a` and `b` is disabled (loadFile's list).
  bool collisionDisabled(int a, int b) const;

  /// Sets the agent's finger joints so that the pads are `gap` apart (clamped to the stroke).
  void setGripperOpening(const Agent& agent, double gap, Eigen::VectorXd& state) const;

 private:
  RobotModel() = default;
  void finalize(const std::vector<AgentSpec>& agents,
                const std::vector<LinkPair>& disabled_collisions, const std::string& source);

  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> variable_joints_;
  std::vector<bool> static_link_;
  std::vector<Agent> agents_;
  std::vector<std::pair<int, int>> disabled_collisions_;  // (smaller, larger) link index, sorted
  friend class RobotModelBuilder;
};

}  // namespace tamp::geometry

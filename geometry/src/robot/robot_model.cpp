#include "tamp/geometry/robot/robot_model.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <map>
#include <sstream>

#include "kdl_conversions.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/robot/kinematic_chain.h"

namespace tamp::geometry {
namespace {

using detail::toKdl;

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::string where(const std::string& source, const std::string& what) {
  return source + ": " + what;
}

// URDF has no capsule; our files (like franka_ros) write one as a cylinder plus two spheres of
// the same radius on its axis ends. Fusing them back gives one capsule, which both collision
// backends handle analytically and which is three times fewer shapes to check.
void fuseCapsules(std::vector<LinkCollision>& shapes) {
  constexpr double kTol = 1e-6;
  std::vector<bool> used(shapes.size(), false);
  std::vector<LinkCollision> out;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    if (used[i] || shapes[i].shape.type != ShapeType::Cylinder) continue;
    const LinkCollision& c = shapes[i];
    const Eigen::Vector3d axis = c.origin.linear().col(2);
    const Eigen::Vector3d end_a = c.origin.translation() + 0.5 * c.shape.length * axis;
    const Eigen::Vector3d end_b = c.origin.translation() - 0.5 * c.shape.length * axis;
    int sa = -1;
    int sb = -1;
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      const LinkCollision& s = shapes[j];
      if (used[j] || j == i || s.shape.type != ShapeType::Sphere ||
          std::abs(s.shape.radius - c.shape.radius) > kTol)
        continue;
      if (sa < 0 && (s.origin.translation() - end_a).norm() < kTol)
        sa = static_cast<int>(j);
      else if (sb < 0 && (s.origin.translation() - end_b).norm() < kTol)
        sb = static_cast<int>(j);
    }
    if (sa >= 0 && sb >= 0) {
      used[i] = used[sa] = used[sb] = true;
      out.push_back({Shape::capsule(c.shape.radius, c.shape.length), c.origin});
    }
  }
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (!used[i]) out.push_back(shapes[i]);
  shapes = std::move(out);
}

}  // namespace

class RobotModelBuilder {
 public:
  static std::shared_ptr<const RobotModel> build(const urdf::ModelInterface& urdf,
                                                 const std::string& source,
                                                 const std::vector<AgentSpec>& agents,
                                                 const std::vector<LinkPair>& disabled_collisions);
};

std::shared_ptr<const RobotModel> RobotModel::loadFile(
    const std::string& path, const std::vector<AgentSpec>& agents,
    const std::vector<LinkPair>& disabled_collisions) {
  std::ifstream in(path);
  if (!in) throw GeometryError(path + ": cannot open URDF file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return loadString(buffer.str(), path, agents, disabled_collisions);
}

std::shared_ptr<const RobotModel> RobotModel::loadString(
    const std::string& urdf_xml, const std::string& source, const std::vector<AgentSpec>& agents,
    const std::vector<LinkPair>& disabled_collisions) {
  // urdfdom logs its reason through console_bridge and returns null; we add the file name.
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(urdf_xml);
  if (!urdf)
    throw GeometryError(
        where(source,
              "not a valid URDF (urdfdom rejected it: expected a <robot> with "
              "named links, joints with parent/child/limits; see the message above)"));
  return RobotModelBuilder::build(*urdf, source, agents, disabled_collisions);
}

std::shared_ptr<const RobotModel> RobotModelBuilder::build(
    const urdf::ModelInterface& urdf, const std::string& source,
    const std::vector<AgentSpec>& agents, const std::vector<LinkPair>& disabled_collisions) {
  std::shared_ptr<RobotModel> model(new RobotModel());  // private constructor: no make_shared
  model->name_ = urdf.getName();
  urdf::LinkConstSharedPtr root = urdf.getRoot();
  if (!root) throw GeometryError(where(source, "URDF has no root link"));

  // Depth-first from the root: parents come before children and each arm's joints are contiguous.
  std::vector<urdf::LinkConstSharedPtr> order;
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    order.push_back(l);
    for (auto it = l->child_links.rbegin(); it != l->child_links.rend(); ++it) stack.push_back(*it);
  }
  std::map<std::string, int> link_index;
  for (const auto& l : order) link_index[l->name] = static_cast<int>(link_index.size());

  for (const auto& l : order) {
    Link link;
    link.name = l->name;
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      LinkCollision lc;
      lc.origin = toEigen(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*c->geometry);
          lc.shape = Shape::box(b.dim.x, b.dim.y, b.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          lc.shape = Shape::cylinder(cy.radius, cy.length);
          break;
        }
        case urdf::Geometry::SPHERE:
          lc.shape = Shape::sphere(static_cast<const urdf::Sphere&>(*c->geometry).radius);
          break;
        case urdf::Geometry::MESH:
          throw GeometryError(where(source, "link '" + l->name +
                                                "' <collision><geometry>: mesh is not supported; "
                                                "expected box, cylinder or sphere"));
      }
      const Shape& s = lc.shape;
      const bool bad = (s.type == ShapeType::Box && (s.box_size.array() <= 0.0).any()) ||
                       (s.type != ShapeType::Box && s.radius <= 0.0) ||
                       (s.type == ShapeType::Cylinder && s.length <= 0.0);
      if (bad)
        throw GeometryError(where(source, "link '" + l->name + "' <collision> " +
                                              std::string(shapeTypeName(s.type)) +
                                              ": expected positive dimensions"));
      link.collisions.push_back(lc);
    }
    fuseCapsules(link.collisions);
    model->links_.push_back(std::move(link));
  }

  // Joints in the same order as their child links; variables in that order too.
  std::map<std::string, int> joint_index;
  for (std::size_t li = 1; li < order.size(); ++li) {
    const urdf::JointConstSharedPtr& uj = order[li]->parent_joint;
    Joint j;
    j.name = uj->name;
    j.parent_link = link_index.at(uj->parent_link_name);
    j.child_link = static_cast<int>(li);
    j.origin = toEigen(uj->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
    switch (uj->type) {
      case urdf::Joint::FIXED:
        j.type = JointType::Fixed;
        break;
      case urdf::Joint::REVOLUTE:
        j.type = JointType::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::Prismatic;
        break;
      default:
        throw GeometryError(where(source, "joint '" + uj->name +
                                              "' type: planar/floating joints are not supported; "
                                              "expected fixed, revolute, continuous or prismatic "
                                              "(write a planar base as three joints)"));
    }
    if (j.type != JointType::Fixed) {
      if (j.axis.norm() < 1e-9)
        throw GeometryError(
            where(source, "joint '" + uj->name + "' <axis>: expected a non-zero axis"));
      j.axis.normalize();
      if (j.type == JointType::Continuous) {
        // Planned in one turn; IK and planners wrap into this range.
        j.lower = -M_PI;
        j.upper = M_PI;
      } else {
        if (!uj->limits)
          throw GeometryError(
              where(source, "joint '" + uj->name + "' <limit>: expected lower/upper"));
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
        if (!(j.lower <= j.upper))
          throw GeometryError(
              where(source, "joint '" + uj->name + "' <limit>: expected lower <= upper"));
      }
    }
    joint_index[j.name] = static_cast<int>(model->joints_.size());
    model->links_[li].parent_joint = static_cast<int>(model->joints_.size());
    model->joints_.push_back(j);
  }
  // Variables: every movable joint that does not mimic another.
  for (std::size_t ji = 0; ji < model->joints_.size(); ++ji) {
    Joint& j = model->joints_[ji];
    const auto& uj = urdf.getJoint(j.name);
    if (j.type == JointType::Fixed || uj->mimic) continue;
    j.variable = static_cast<int>(model->variable_joints_.size());
    model->variable_joints_.push_back(static_cast<int>(ji));
  }
  for (Joint& j : model->joints_) {
    const auto& uj = urdf.getJoint(j.name);
    if (j.type == JointType::Fixed || !uj->mimic) continue;
    auto it = joint_index.find(uj->mimic->joint_name);
    if (it == joint_index.end() || model->joints_[it->second].variable < 0)
      throw GeometryError(where(source, "joint '" + j.name + "' <mimic joint='" +
                                            uj->mimic->joint_name +
                                            "'>: expected the name of a movable, non-mimic joint"));
    j.mimic_variable = model->joints_[it->second].variable;
    j.mimic_multiplier = uj->mimic->multiplier;
    j.mimic_offset = uj->mimic->offset;
  }
  model->finalize(agents, disabled_collisions, source);
  return model;
}

void RobotModel::finalize(const std::vector<AgentSpec>& agents,
                          const std::vector<LinkPair>& disabled_collisions,
                          const std::string& source) {
  for (const auto& [a, b] : disabled_collisions) {
    const auto ia = linkIndex(a), ib = linkIndex(b);
    if (!ia || !ib)
      throw GeometryError(where(source, "disabled collision pair (" + a + ", " + b +
                                            "): expected two links of the model"));
    disabled_collisions_.emplace_back(std::min(*ia, *ib), std::max(*ia, *ib));
  }
  std::sort(disabled_collisions_.begin(), disabled_collisions_.end());
  static_link_.assign(links_.size(), true);
  for (std::size_t li = 1; li < links_.size(); ++li) {
    const Joint& j = joints_[links_[li].parent_joint];
    static_link_[li] = static_link_[j.parent_link] && j.type == JointType::Fixed;
  }

  // The KDL tree, converted here rather than with kdl_parser (ROS 1, ~88 packages): segments
  // carry the joint origin and the joint axis expressed in the parent frame, as kdl_parser does.
  KDL::Tree tree(links_[0].name);
  for (const Joint& j : joints_) {
    const KDL::Frame origin = toKdl(j.origin);
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    KDL::Joint kj;
    switch (j.type) {
      case JointType::Fixed:
        kj = KDL::Joint(j.name, KDL::Joint::None);
        break;
      case JointType::Revolute:
      case JointType::Continuous:
        kj = KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
        break;
      case JointType::Prismatic:
        kj = KDL::Joint(j.name, origin.p, axis, KDL::Joint::TransAxis);
        break;
    }
    tree.addSegment(KDL::Segment(links_[j.child_link].name, kj, origin),
                    links_[j.parent_link].name);
  }

  for (const AgentSpec& spec : agents) {
    Agent agent;
    agent.spec = spec;
    auto base = linkIndex(spec.base_link);
    auto tip = linkIndex(spec.tip_link);
    if (!base || !tip)
      throw GeometryError(where(source, "agent '" + spec.name + "': unknown link '" +
                                            (base ? spec.tip_link : spec.base_link) + "'"));
    agent.base_link = *base;
    agent.tip_link = *tip;
    // Walk tip -> base collecting variables; the base must be an ancestor of the tip.
    for (int l = *tip; l != *base; l = joints_[links_[l].parent_joint].parent_link) {
      if (links_[l].parent_joint < 0)
        throw GeometryError(where(source, "agent '" + spec.name + "': link '" + spec.base_link +
                                              "' is not an ancestor of '" + spec.tip_link + "'"));
      const Joint& j = joints_[links_[l].parent_joint];
      if (j.mimic_variable >= 0)
        throw GeometryError(where(source, "agent '" + spec.name + "': joint '" + j.name +
                                              "' is a mimic joint inside the chain"));
      if (j.variable >= 0) agent.variables.push_back(j.variable);
    }
    std::reverse(agent.variables.begin(), agent.variables.end());
    auto chain = std::make_unique<KDL::Chain>();
    if (!tree.getChain(spec.base_link, spec.tip_link, *chain))
      throw GeometryError(
          where(source, "agent '" + spec.name + "': KDL could not build the chain"));
    Eigen::VectorXd lo(agent.variables.size());
    Eigen::VectorXd hi(agent.variables.size());
    std::vector<bool> revolute;
    for (std::size_t i = 0; i < agent.variables.size(); ++i) {
      lo[i] = lowerLimit(agent.variables[i]);
      hi[i] = upperLimit(agent.variables[i]);
      revolute.push_back(joints_[variable_joints_[agent.variables[i]]].type !=
                         JointType::Prismatic);
    }
    agent.chain = std::make_shared<KinematicChain>(std::move(chain), lo, hi, revolute);
    if (spec.gripper) {
      if (!linkIndex(spec.gripper->tool_link))
        throw GeometryError(where(source, "agent '" + spec.name + "' gripper: unknown tool link '" +
                                              spec.gripper->tool_link + "'"));
      for (const std::string& f : spec.gripper->finger_joints) {
        auto v = variableIndex(f);
        if (!v)
          throw GeometryError(
              where(source, "agent '" + spec.name + "' gripper: unknown finger joint '" + f + "'"));
        agent.gripper_variables.push_back(*v);
      }
    }
    agents_.push_back(std::move(agent));
  }
}

std::optional<int> RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return std::nullopt;
}

std::optional<int> RobotModel::variableIndex(const std::string& joint_name) const {
  for (std::size_t v = 0; v < variable_joints_.size(); ++v)
    if (joints_[variable_joints_[v]].name == joint_name) return static_cast<int>(v);
  return std::nullopt;
}

const Agent& RobotModel::agent(const std::string& name) const {
  for (const Agent& a : agents_)
    if (a.spec.name == name) return a;
  std::string known;
  for (const Agent& a : agents_) known += (known.empty() ? "" : ", ") + a.spec.name;
  throw GeometryError("robot '" + name_ + "': unknown agent '" + name +
                      "' (expected one of: " + known + ")");
}

Eigen::VectorXd RobotModel::defaultState() const {
  Eigen::VectorXd q(variableCount());
  for (int v = 0; v < variableCount(); ++v) q[v] = std::clamp(0.0, lowerLimit(v), upperLimit(v));
  return q;
}

bool RobotModel::withinLimits(const Eigen::VectorXd& state, double tolerance) const {
  if (state.size() != variableCount()) return false;
  for (int v = 0; v < variableCount(); ++v)
    if (state[v] < lowerLimit(v) - tolerance || state[v] > upperLimit(v) + tolerance) return false;
  return true;
}

void RobotModel::forwardKinematics(const Eigen::VectorXd& state,
                                   std::vector<Eigen::Isometry3d>& poses) const {
  poses.resize(links_.size());
  poses[0].setIdentity();
  for (std::size_t li = 1; li < links_.size(); ++li) {
    const Joint& j = joints_[links_[li].parent_joint];
    Eigen::Isometry3d t = poses[j.parent_link] * j.origin;
    if (j.type != JointType::Fixed) {
      const double q = j.variable >= 0
                           ? state[j.variable]
                           : j.mimic_multiplier * state[j.mimic_variable] + j.mimic_offset;
      if (j.type == JointType::Prismatic)
        t.translate(q * j.axis);
      else
        t.rotate(Eigen::AngleAxisd(q, j.axis));
    }
    poses[li] = t;
  }
}

Eigen::Isometry3d RobotModel::linkPose(const Eigen::VectorXd& state, int link) const {
  std::vector<Eigen::Isometry3d> poses;
  forwardKinematics(state, poses);
  return poses[link];
}

bool RobotModel::collisionDisabled(int a, int b) const {
  return std::binary_search(disabled_collisions_.begin(), disabled_collisions_.end(),
                            std::make_pair(std::min(a, b), std::max(a, b)));
}

int RobotModel::geometricParent(int link) const {
  while (links_[link].parent_joint >= 0) {
    link = joints_[links_[link].parent_joint].parent_link;
    if (!links_[link].collisions.empty()) return link;
  }
  return -1;
}

void RobotModel::setGripperOpening(const Agent& agent, double gap, Eigen::VectorXd& state) const {
  const double closed = agent.spec.gripper ? agent.spec.gripper->closed_gap : 0.0;
  for (int v : agent.gripper_variables)
    state[v] = std::clamp(0.5 * (gap - closed), lowerLimit(v), upperLimit(v));
}

}  // namespace tamp::geometry

#include "tamp/geometry/planning/grasp_generator.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tamp::geometry {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) {
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + u * (hi - lo);
}

// Half extent of the object's footprint along horizontal unit direction `dir`.
double halfExtentAlong(const Body& object, const Eigen::Vector3d& dir) {
  const Shape& s = object.shape;
  if (s.type != ShapeType::Box) return s.radius;
  const Eigen::Matrix3d r = object.pose.linear();
  return 0.5 * (s.box_size.x() * std::abs(dir.dot(r.col(0))) +
                s.box_size.y() * std::abs(dir.dot(r.col(1))));
}

// Accepts the agent's joints when the gripper at them, in `full`, is clear of `checker`'s world
// from the grasp's opening until the fingers meet the object (`width` apart): the fingers are
// longer than the object is deep, so a neighbour between them behind the object would be
// squeezed by the closing and dragged along by the lift.
std::function<bool(const Eigen::VectorXd&)> closesFreely(const RobotModel& robot,
                                                         const Agent& agent, Eigen::VectorXd full,
                                                         double opening, double width,
                                                         CollisionChecker& checker) {
  return [&robot, &agent, &checker, full, opening, width](const Eigen::VectorXd& q) mutable {
    setJoints(agent, q, full);
    for (const double gap : {opening, 0.5 * (opening + width), width}) {
      robot.setGripperOpening(agent, gap, full);
      if (!checker.isValid(full)) return false;
    }
    return true;
  };
}

}  // namespace

bool sideGraspPose(const Body& object, const Agent& agent, const Eigen::Vector3d& agent_base,
                   double angle, const GraspOptions& options, Grasp& grasp) {
  if (!agent.spec.gripper)
    throw GeometryError("sideGrasps: agent '" + agent.spec.name + "' has no gripper");
  const GripperSpec& g = *agent.spec.gripper;
  const Eigen::Vector3d c = object.pose.translation();
  const double phi = std::atan2(agent_base.y() - c.y(), agent_base.x() - c.x());
  // d points from the object towards where the gripper comes from; a is the approach direction.
  const Eigen::Vector3d d(std::cos(phi + angle), std::sin(phi + angle), 0.0);
  const Eigen::Vector3d a = -d;
  const Eigen::Vector3d closing = Eigen::Vector3d::UnitZ().cross(a);
  const double opening = 2.0 * halfExtentAlong(object, closing) + options.clearance;
  if (opening > g.max_opening) return false;
  const double offset =
      std::max(0.0, halfExtentAlong(object, a) + options.clearance - g.palm_depth);
  Eigen::Matrix3d world_axes;
  world_axes << a, closing, a.cross(closing);
  Eigen::Matrix3d tool_axes;
  const Eigen::Vector3d ta = g.approach_axis.normalized();
  const Eigen::Vector3d tc = g.closing_axis.normalized();
  tool_axes << ta, tc, ta.cross(tc);
  grasp.angle = angle;
  grasp.opening = opening;
  grasp.tool_pose = Eigen::Isometry3d::Identity();
  grasp.tool_pose.linear() = world_axes * tool_axes.transpose();
  grasp.tool_pose.translation() = c + offset * d + options.height * Eigen::Vector3d::UnitZ();
  grasp.pre_grasp = grasp.tool_pose;
  grasp.pre_grasp.translation() += options.standoff * d;
  return true;
}

std::vector<double> gridAngles(const GraspOptions& options) {
  const int n = std::max(1, options.angle_count);
  std::vector<double> angles;
  for (int k = 0; k < n; ++k)
    angles.push_back(n == 1 ? 0.5 * (options.min_angle + options.max_angle)
                            : options.min_angle +
                                  (options.max_angle - options.min_angle) * k / (n - 1));
  return angles;
}

std::vector<Grasp> sideGrasps(const PlanningContext& context, const Body& object,
                              const Agent& agent, std::mt19937_64& rng, const GraspOptions& options,
                              CollisionChecker* checker) {
  const RobotModel& robot = *context.robot;
  const Eigen::VectorXd& state = context.state;
  if (object.shape.type != ShapeType::Cylinder && object.shape.type != ShapeType::Box)
    throw GeometryError("sideGrasps: object '" + object.name + "' is a " +
                        std::string(shapeTypeName(object.shape.type)) +
                        "; expected an upright cylinder or box");
  const Eigen::Isometry3d base = context.chainBase(agent);
  std::vector<Grasp> out;
  const Eigen::VectorXd seed = jointsOf(agent, state);
  std::vector<double> angles = gridAngles(options);
  if (options.square_to_box_faces && object.shape.type == ShapeType::Box) {
    // angle is measured from the bearing of the agent's base (sideGraspPose): a face's outward
    // normal at yaw + k pi/2 is approached along it from that side.
    const Eigen::Vector3d c = object.pose.translation();
    const double phi = std::atan2(base.translation().y() - c.y(), base.translation().x() - c.x());
    const Eigen::Vector3d x = object.pose.linear() * Eigen::Vector3d::UnitX();
    const double yaw = std::atan2(x.y(), x.x());
    for (int k = 0; k < 4; ++k) {
      const double angle = std::remainder(yaw + k * M_PI / 2 - phi, 2.0 * M_PI);
      const bool on_grid = std::any_of(angles.begin(), angles.end(),
                                       [&](double a) { return std::abs(a - angle) < 1e-6; });
      if (angle >= options.min_angle && angle <= options.max_angle && !on_grid)
        angles.push_back(angle);
    }
  }
  for (const double angle : angles) {
    Grasp g;
    if (!sideGraspPose(object, agent, base.translation(), angle, options, g)) continue;
    if (options.require_ik) {
      IkOptions ik = options.ik;
      if (checker)
        ik.filter =
            closesFreely(robot, agent, state, g.opening, g.opening - options.clearance, *checker);
      auto q = solveIkAt(context, agent, g.tool_pose, seed, rng, ik);
      if (!q) continue;
      g.joints = std::move(*q);
    }
    out.push_back(std::move(g));
  }
  return out;
}

bool liesOnALongSide(const Body& object, double tolerance) {
  if (object.shape.type != ShapeType::Box) return false;
  const Eigen::Vector3d& size = object.shape.box_size;
  int longest = 0;
  size.maxCoeff(&longest);
  const Eigen::Matrix3d r = object.pose.linear();
  if (std::abs(r.col(longest).z()) > std::sin(tolerance)) return false;
  for (int k = 0; k < 3; ++k)
    if (k != longest && std::abs(r.col(k).z()) >= std::cos(tolerance)) return true;
  return false;
}

std::vector<Grasp> rightingGrasps(const PlanningContext& context, const Body& object,
                                  const Agent& agent, std::mt19937_64& rng,
                                  const GraspOptions& options, CollisionChecker* checker) {
  if (!agent.spec.gripper)
    throw GeometryError("rightingGrasps: agent '" + agent.spec.name + "' has no gripper");
  std::vector<Grasp> out;
  if (!liesOnALongSide(object)) return out;
  const GripperSpec& gripper = *agent.spec.gripper;
  const Eigen::Vector3d& size = object.shape.box_size;
  const Eigen::Matrix3d r = object.pose.linear();
  int longest = 0, up = 0;
  size.maxCoeff(&longest);
  for (int k = 0; k < 3; ++k)
    if (k != longest && std::abs(r.col(k).z()) > std::abs(r.col(up).z())) up = k;
  const int across = 3 - longest - up;  // the horizontal short axis
  // Square to the faces: the closing axis along the box's own horizontal axis (levelled).
  Eigen::Vector3d closing = r.col(across);
  closing.z() = 0.0;
  closing.normalize();
  const double opening = size[across] + options.clearance;
  if (opening > gripper.max_opening) return out;
  const Eigen::Vector3d a = -Eigen::Vector3d::UnitZ();
  const double offset = std::max(0.0, 0.5 * size[up] + options.clearance - gripper.palm_depth);
  const Eigen::Vector3d ta = gripper.approach_axis.normalized();
  const Eigen::Vector3d tc = gripper.closing_axis.normalized();
  Eigen::Matrix3d tool_axes;
  tool_axes << ta, tc, ta.cross(tc);
  const Eigen::VectorXd seed = jointsOf(agent, context.state);
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Vector3d c = sign * closing;
    Eigen::Matrix3d world_axes;
    world_axes << a, c, a.cross(c);
    Grasp g;
    g.opening = opening;
    g.tool_pose = Eigen::Isometry3d::Identity();
    g.tool_pose.linear() = world_axes * tool_axes.transpose();
    g.tool_pose.translation() =
        object.pose.translation() + (offset + options.height) * Eigen::Vector3d::UnitZ();
    g.pre_grasp = g.tool_pose;
    g.pre_grasp.translation() += options.standoff * Eigen::Vector3d::UnitZ();
    if (options.require_ik) {
      IkOptions ik = options.ik;
      if (checker)
        ik.filter = closesFreely(*context.robot, agent, context.state, g.opening,
                                 g.opening - options.clearance, *checker);
      auto q = solveIkAt(context, agent, g.tool_pose, seed, rng, ik);
      if (!q) continue;
      g.joints = std::move(*q);
    }
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<Eigen::Isometry3d> placePoses(const Body& object, const Region& region,
                                          const std::vector<Body>& others, int count,
                                          std::mt19937_64& rng, double clearance) {
  std::vector<Eigen::Isometry3d> out;
  const double fr = footprintRadius(object);
  const double hx = 0.5 * region.size.x() - fr;
  const double hy = 0.5 * region.size.y() - fr;
  if (hx < 0 || hy < 0) return out;
  for (int t = 0; t < 200 * count && static_cast<int>(out.size()) < count; ++t) {
    Eigen::Isometry3d p = region.pose;
    p.translate(
        Eigen::Vector3d(uniform(rng, -hx, hx), uniform(rng, -hy, hy), object.shape.halfHeight()));
    bool clear = true;
    for (const Body& o : others) {
      if (o.name == object.name) continue;
      clear &= (p.translation() - o.pose.translation()).head<2>().norm() >=
               fr + footprintRadius(o) + clearance;
    }
    for (const Eigen::Isometry3d& q : out)
      clear &= (p.translation() - q.translation()).head<2>().norm() >= 2 * fr + clearance;
    if (clear) out.push_back(p);
  }
  return out;
}

}  // namespace tamp::geometry

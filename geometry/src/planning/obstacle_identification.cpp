#include "tamp/geometry/planning/obstacle_identification.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tamp::geometry {
namespace {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Distance from p to the filled triangle (0 inside).
double triangleDistance(const Eigen::Vector2d& p, const std::array<Eigen::Vector2d, 3>& t) {
  const double d0 = cross(t[1] - t[0], p - t[0]);
  const double d1 = cross(t[2] - t[1], p - t[1]);
  const double d2 = cross(t[0] - t[2], p - t[2]);
  const bool has_neg = d0 < 0 || d1 < 0 || d2 < 0;
  const bool has_pos = d0 > 0 || d1 > 0 || d2 > 0;
  const double area = std::abs(cross(t[1] - t[0], t[2] - t[0]));
  if (area > 1e-12 && !(has_neg && has_pos)) return 0.0;
  return std::min({segmentDistance(p, t[0], t[1]), segmentDistance(p, t[1], t[2]),
                   segmentDistance(p, t[2], t[0])});
}

}  // namespace

ObstacleIdentification identifyObstaclesForAngles(const Scene& scene, const std::string& target,
                                                  const Eigen::Vector2d& robot_xy,
                                                  const std::vector<double>& feasible_angles,
                                                  double end_effector_radius) {
  const Body* t = scene.findBody(target);
  if (!t) throw GeometryError("identifyObstacles: no object named '" + target + "' in the scene");
  ObstacleIdentification out;
  out.feasible_angles = feasible_angles;
  out.enlargement = end_effector_radius;
  const Eigen::Vector2d c = t->pose.translation().head<2>();
  out.triangle = {c, c, c};
  if (feasible_angles.empty()) return out;
  out.alpha = *std::max_element(feasible_angles.begin(), feasible_angles.end());
  out.beta = *std::min_element(feasible_angles.begin(), feasible_angles.end());
  const Eigen::Vector2d to_robot = robot_xy - c;
  const double phi = std::atan2(to_robot.y(), to_robot.x());
  const double reach = to_robot.norm();
  // Objects in the approach sector [beta, alpha] (widened by their footprint and the end
  // effector), no farther than the robot.
  const Eigen::Vector2d u0 = to_robot.normalized();
  std::vector<const Body*> sector;
  for (const Body& o : scene.movable) {
    if (o.name == target) continue;
    const Eigen::Vector2d p = o.pose.translation().head<2>() - c;
    const double dist = p.norm();
    const double r = footprintRadius(o) + end_effector_radius;
    if (dist - r > reach) continue;
    const double angle = std::atan2(cross(u0, p), u0.dot(p));
    const double widen = dist <= r ? M_PI : std::asin(r / dist);
    if (angle >= out.beta - widen && angle <= out.alpha + widen) sector.push_back(&o);
  }
  const double half = 0.5 * (out.alpha - out.beta);
  const Eigen::Vector2d bisector(std::cos(phi + 0.5 * (out.alpha + out.beta)),
                                 std::sin(phi + 0.5 * (out.alpha + out.beta)));
  const double cos_half = std::cos(half);
  double length = 0.0;
  for (const Body* o : sector) {
    const double depth = (o->pose.translation().head<2>() - c).dot(bisector) + footprintRadius(*o);
    length = std::max(length, depth / std::max(cos_half, 1e-9));
  }
  length = std::min(length, reach / std::max(cos_half, 0.5));
  auto endPoint = [&](double angle) {
    return Eigen::Vector2d(c +
                           length * Eigen::Vector2d(std::cos(phi + angle), std::sin(phi + angle)));
  };
  out.triangle = {c, endPoint(out.alpha), endPoint(out.beta)};
  for (const Body& o : scene.movable) {
    if (o.name == target) continue;
    const double d = triangleDistance(o.pose.translation().head<2>(), out.triangle);
    if (d <= end_effector_radius + footprintRadius(o)) out.obstacles.push_back(o.name);
  }
  return out;
}

ObstacleIdentification identifyObstacles(const PlanningContext& context, const Agent& agent,
                                         const std::string& target, std::mt19937_64& rng,
                                         const GraspOptions& options) {
  const Scene& scene = context.scene;
  const Body* t = scene.findBody(target);
  if (!t) throw GeometryError("identifyObstacles: no object named '" + target + "' in the scene");
  GraspOptions opt = options;
  opt.require_ik = true;
  std::vector<double> angles;
  // No checker: obstacles are ignored on purpose (step 1).
  for (const Grasp& g : sideGrasps(context, *t, agent, rng, opt)) angles.push_back(g.angle);
  const Eigen::Vector2d base = context.chainBase(agent).translation().head<2>();
  return identifyObstaclesForAngles(scene, target, base, angles,
                                    endEffectorRadius(*context.robot, agent, context.state));
}

double endEffectorRadius(const RobotModel& robot, const Agent& agent,
                         const Eigen::VectorXd& state) {
  const int tool =
      agent.spec.gripper ? *robot.linkIndex(agent.spec.gripper->tool_link) : agent.tip_link;
  const int hand = robot.links()[tool].collisions.empty() ? robot.geometricParent(tool) : tool;
  if (hand < 0) return 0.0;
  std::vector<Eigen::Isometry3d> poses;
  robot.forwardKinematics(state, poses);
  // Bounding spheres of the hand's shapes, in the hand frame; then one sphere around their box.
  std::vector<std::pair<Eigen::Vector3d, double>> spheres;
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    bool below = false;
    for (int a = static_cast<int>(l); a >= 0 && !below;) {
      below = a == hand;
      const int pj = robot.links()[a].parent_joint;
      a = pj < 0 ? -1 : robot.joints()[pj].parent_link;
    }
    if (!below) continue;
    for (const LinkCollision& c : robot.links()[l].collisions)
      spheres.emplace_back((poses[hand].inverse() * poses[l] * c.origin).translation(),
                           c.shape.boundingRadius());
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& [p, r] : spheres) {
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const auto& [p, r] : spheres) radius = std::max(radius, (p - centre).norm() + r);
  return radius;
}

}  // namespace tamp::geometry

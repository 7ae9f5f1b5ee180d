#include "tamp/domains/multi_clutter/obstacle_identification.h"

#include <algorithm>
#include <cmath>

namespace tamp::domains::multi_clutter {
namespace {

Point minus(Point a, Point b) {
  return {a.x - b.x, a.y - b.y};
}
double dot(Point a, Point b) {
  return a.x * b.x + a.y * b.y;
}
double cross(Point a, Point b) {
  return a.x * b.y - a.y * b.x;
}
double norm(Point a) {
  return std::hypot(a.x, a.y);
}
Point along(Point p, Point u, double s) {
  return {p.x + s * u.x, p.y + s * u.y};
}

double distanceToSegment(Point p, Point a, Point b) {
  const Point ab = minus(b, a);
  const double len2 = dot(ab, ab);
  const double s = len2 > 0 ? std::clamp(dot(minus(p, a), ab) / len2, 0.0, 1.0) : 0.0;
  return norm(minus(p, along(a, ab, s)));
}

bool obstacle(const MultiClutterScene& scene, ObjectId o, ObjectId object) {
  return o != object && !scene.objects[o].target;
}

}  // namespace

Point graspDirection(const MultiClutterScene& scene, RobotId robot, ObjectId object, double angle) {
  const Point p = scene.objects[object].center;
  const Point to_base = minus(scene.robots[robot].base, p);
  const double n = norm(to_base);
  const Point e{to_base.x / n, to_base.y / n};
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * e.x - s * e.y, s * e.x + c * e.y};
}

std::vector<double> feasibleGraspAngles(const MultiClutterScene& scene, RobotId robot,
                                        ObjectId object) {
  const GraspModel& m = scene.grasp;
  const Point p = scene.objects[object].center;
  const Point base = scene.robots[robot].base;
  std::vector<double> angles;
  for (int k = 0; k < m.angle_steps; ++k) {
    const double angle = m.angle_steps > 1
                             ? -std::numbers::pi / 2 + k * std::numbers::pi / (m.angle_steps - 1)
                             : 0.0;
    const Point u = graspDirection(scene, robot, object, angle);
    const Point pre = along(p, u, m.pre_grasp);
    const Point radial = minus(pre, base);
    const double r = norm(radial);
    if (r > m.reach || r == 0.0) continue;
    // The gripper moves along -u; the forearm comes along `radial`.
    const double turn = std::acos(std::clamp(-dot(u, radial) / r, -1.0, 1.0));
    if (turn <= m.wrist_limit + 1e-12) angles.push_back(angle);
  }
  return angles;
}

double segmentLength(const MultiClutterScene& scene, ObjectId object, Point u) {
  const Point p = scene.objects[object].center;
  // The gripper sweeps at least its approach distance, obstacles or not.
  double length = scene.grasp.pre_grasp;
  for (ObjectId o = 0; o < scene.objects.size(); ++o) {
    if (!obstacle(scene, o, object)) continue;
    const SceneObject& b = scene.objects[o];
    const Point d = minus(b.center, p);
    const double s = dot(d, u);
    if (s <= 0) continue;
    if (std::abs(cross(u, d)) <= b.radius) length = std::max(length, s + b.radius);
  }
  return length;
}

std::optional<GraspTriangle> graspTriangle(const MultiClutterScene& scene, RobotId robot,
                                           ObjectId object) {
  return graspTriangle(scene, robot, object, feasibleGraspAngles(scene, robot, object));
}

std::optional<GraspTriangle> graspTriangle(const MultiClutterScene& scene, RobotId robot,
                                           ObjectId object, const std::vector<double>& angles) {
  if (angles.empty()) return std::nullopt;
  GraspTriangle t;
  t.alpha = angles.back();
  t.beta = angles.front();
  t.apex = scene.objects[object].center;
  const Point ua = graspDirection(scene, robot, object, t.alpha);
  const Point ub = graspDirection(scene, robot, object, t.beta);
  t.alpha_end = along(t.apex, ua, segmentLength(scene, object, ua));
  t.beta_end = along(t.apex, ub, segmentLength(scene, object, ub));
  return t;
}

double distanceToTriangle(Point p, const GraspTriangle& t) {
  const Point a = t.apex, b = t.alpha_end, c = t.beta_end;
  const double d1 = cross(minus(b, a), minus(p, a));
  const double d2 = cross(minus(c, b), minus(p, b));
  const double d3 = cross(minus(a, c), minus(p, c));
  const bool area = std::abs(cross(minus(b, a), minus(c, a))) > 1e-15;
  if (area && ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0))) return 0.0;
  return std::min(
      {distanceToSegment(p, a, b), distanceToSegment(p, b, c), distanceToSegment(p, c, a)});
}

std::optional<std::vector<ObjectId>> identifyObstacles(const MultiClutterScene& scene,
                                                       RobotId robot, ObjectId object) {
  return identifyObstacles(scene, robot, object, feasibleGraspAngles(scene, robot, object));
}

std::optional<std::vector<ObjectId>> identifyObstacles(const MultiClutterScene& scene,
                                                       RobotId robot, ObjectId object,
                                                       const std::vector<double>& angles) {
  const auto triangle = graspTriangle(scene, robot, object, angles);
  if (!triangle) return std::nullopt;
  const Point base = scene.robots[robot].base;
  const double own = norm(minus(scene.objects[object].center, base));
  std::vector<ObjectId> inside;
  for (ObjectId o = 0; o < scene.objects.size(); ++o) {
    if (!obstacle(scene, o, object)) continue;
    const double d = norm(minus(scene.objects[o].center, base));
    if (d > own || (d == own && o > object)) continue;  // not nearer the robot
    if (distanceToTriangle(scene.objects[o].center, *triangle) <= scene.grasp.end_effector_radius)
      inside.push_back(o);
  }
  return inside;
}

}  // namespace tamp::domains::multi_clutter

#include "tamp/domains/multi_clutter/geometric_multi_clutter_scene.h"

#include <algorithm>
#include <cmath>

#include "tamp/common/data_dir.h"
#include "tamp/geometry/robot/robot_library.h"

namespace tamp::domains::multi_clutter {
namespace {

namespace tg = tamp::geometry;

constexpr double kTableThickness = 0.04;
// Side tables: of this size (along the robot's sideways and forward axes), centred this far in
// front of its base and to its side (left, right) just past the table's edge, with a gap.
// Within a Panda's reach from its base up to the 0.76 m table of 64 objects.
constexpr double kSideGap = 0.07;
constexpr double kForwardOffset = 0.10;
constexpr double kSideTableWidth = 0.30, kSideTableDepth = 0.40;
constexpr double kPlaceMargin = 0.04;
// The safe space must take every object its robot re-arranges: a 40 cm side table held 5 or 6
// of the cylinders (the place skill then found no motion to a spot between them), fewer than one
// robot re-arranges at 16 objects. So it starts behind the base, at kSafeSpaceNearEnd, and
// reaches farther ahead, up to kSafeSpaceFarEnd, as far as the other robot's retrieval table on
// the same side leaves a gap of kSideGap, and as far as its outer place spots stay within
// kSafeSpaceReach of the base.
constexpr double kSafeSpaceNearEnd = -0.25;
constexpr double kSafeSpaceFarEnd = 0.45;
constexpr double kSafeSpaceReach = 0.78;
// franka_ros's "ready" pose: the arm upright, the hand over the base, pointing down.
const double kReady[7] = {0.0, -M_PI / 4, 0.0, -3 * M_PI / 4, 0.0, M_PI / 2, M_PI / 4};

// How far ahead of its base (m) robot `k`'s safe space reaches, its side tables `sideways` off
// the base (to their centre).
double safeSpaceFarEnd(const MultiClutterScene& s, std::size_t k, double sideways) {
  const double standard = kForwardOffset + kSideTableDepth / 2;
  double far_end = kSafeSpaceFarEnd;
  const Eigen::Vector2d base(s.robots[k].base.x, s.robots[k].base.y);
  for (std::size_t q = 0; q < s.robots.size(); ++q) {
    if (q == k) continue;
    // The other robot's retrieval table, facing this one, starts this far ahead of this base.
    const double across = (Eigen::Vector2d(s.robots[q].base.x, s.robots[q].base.y) - base).norm();
    far_end = std::min(far_end, across - standard - kSideGap);
  }
  const double outer = sideways + kSideTableWidth / 2 - kPlaceMargin;
  if (outer < kSafeSpaceReach)
    far_end = std::min(far_end,
                       std::sqrt(kSafeSpaceReach * kSafeSpaceReach - outer * outer) + kPlaceMargin);
  return std::max(far_end, standard);
}
tg::Body box(const std::string& name, const Eigen::Vector2d& centre, double yaw,
             const Eigen::Vector2d& size) {
  tg::Body b;
  b.name = name;
  b.kind = "table";
  b.shape = tg::Shape::box(size.x(), size.y(), kTableThickness);
  b.pose = Eigen::Isometry3d::Identity();
  b.pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), -kTableThickness / 2);
  b.pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return b;
}

tg::Region region(const std::string& name, const tg::Body& surface, const Eigen::Vector2d& size) {
  tg::Region r;
  r.name = name;
  r.pose = surface.pose;
  r.pose.translation().z() = 0.0;
  r.size = size;
  return r;
}

}  // namespace

GeometricMultiClutterScene makeGeometricMultiClutterScene(
    const MultiClutterScene& s, const GeometricMultiClutterOptions& options) {
  GeometricMultiClutterScene g;
  const Eigen::Vector2d centre(s.table_side / 2, s.table_side / 2);
  std::vector<tg::TeamMember> members;
  std::vector<double> yaws;
  for (const SceneRobot& r : s.robots) {
    const Eigen::Vector2d base(r.base.x, r.base.y);
    const Eigen::Vector2d ahead = centre - base;
    const double yaw = std::atan2(ahead.y(), ahead.x());
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(base.x(), base.y(), 0.0);
    pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    members.push_back({r.name, pose});
    yaws.push_back(yaw);
  }
  g.robot = tg::loadRobotTeam(
      "panda", options.robots_dir.empty() ? common::domainsDir() + "/robots" : options.robots_dir,
      members);
  g.home = g.robot->defaultState();
  const Eigen::Map<const Eigen::VectorXd> ready(kReady, 7);
  for (const SceneRobot& r : s.robots) tg::setJoints(g.robot->agent(r.name), ready, g.home);

  g.scene.fixed.push_back(box("table", centre, 0.0, Eigen::Vector2d(s.table_side, s.table_side)));
  g.scene.regions.push_back(
      region("table_top", g.scene.fixed.back(), Eigen::Vector2d(s.table_side, s.table_side)));
  const double sideways = s.table_side / 2 + kSideGap + kSideTableWidth / 2;
  for (std::size_t k = 0; k < s.robots.size(); ++k) {
    const Eigen::Vector2d base(s.robots[k].base.x, s.robots[k].base.y);
    const Eigen::Vector2d forward(std::cos(yaws[k]), std::sin(yaws[k]));
    const Eigen::Vector2d left(-forward.y(), forward.x());
    const std::string& name = s.robots[k].name;
    for (const bool safe : {true, false}) {
      const double near_end = safe ? kSafeSpaceNearEnd : kForwardOffset - kSideTableDepth / 2;
      const double far_end =
          safe ? safeSpaceFarEnd(s, k, sideways) : kForwardOffset + kSideTableDepth / 2;
      const Eigen::Vector2d at =
          base + (safe ? 1.0 : -1.0) * sideways * left + (near_end + far_end) / 2 * forward;
      const Eigen::Vector2d size(far_end - near_end, kSideTableWidth);  // the box's x: forward
      g.scene.fixed.push_back(box(name + (safe ? "_safe_space" : "_retrieval"), at, yaws[k], size));
      // Objects are placed clear of the edges: one that tips over stays on the table.
      (safe ? g.safe_space : g.retrieval)
          .push_back(region(g.scene.fixed.back().name, g.scene.fixed.back(),
                            size - Eigen::Vector2d::Constant(2 * kPlaceMargin)));
      g.scene.regions.push_back((safe ? g.safe_space : g.retrieval).back());
    }
  }
  for (const SceneObject& o : s.objects) {
    tg::Body b;
    b.name = o.name;
    b.kind = "cylinder";
    b.target = o.target;
    b.shape = tg::Shape::cylinder(o.radius, options.object_height);
    b.pose = Eigen::Isometry3d::Identity();
    b.pose.translation() = Eigen::Vector3d(o.center.x, o.center.y, options.object_height / 2);
    g.scene.movable.push_back(b);
  }
  return g;
}

geometry::PlanningContext startContext(const GeometricMultiClutterScene& scene) {
  return geometry::PlanningContext::of(scene.robot, Eigen::Isometry3d::Identity(), scene.scene,
                                       scene.home);
}

}  // namespace tamp::domains::multi_clutter

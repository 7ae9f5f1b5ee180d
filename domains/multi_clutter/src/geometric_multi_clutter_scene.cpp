#include "tamp/domains/multi_clutter/geometric_multi_clutter_scene.h"

#include <algorithm>
#include <cmath>

#include "tamp/common/data_dir.h"
#include "tamp/geometry/robot/robot_library.h"

namespace tamp::domains::multi_clutter {
namespace {

namespace tg = tamp::geometry;

constexpr double kTableThickness = 0.04;
// The retrieval table: of this size (along the robot's sideways and forward axes), centred this
// far in front of its base and to its right just past the table's edge, with a gap. Within a
// Panda's reach from its base up to the 0.76 m table of 64 objects.
constexpr double kSideGap = 0.07;
constexpr double kForwardOffset = 0.10;
constexpr double kSideTableWidth = 0.30, kSideTableDepth = 0.40;
constexpr double kPlaceMargin = 0.04;
// The safe space: a table behind the robot, where the arm reaches and nothing else stands
// (the workspace table is in front, the retrieval table on the right, from kForwardOffset -
// kSideTableDepth / 2 ahead). Along the robot's forward axis from kSafeSpaceFar to kSafeSpaceNear
// (clear of the base, whose link0 reaches 0.154 m behind it), sideways kSafeSpaceHalfWidth to
// each side.
constexpr double kSafeSpaceNear = -0.20;
constexpr double kSafeSpaceFar = -0.82;
constexpr double kSafeSpaceHalfWidth = 0.82;
// Its slots: on arcs about the base, so that the hand, holding a cylinder from the side, comes
// to each slot straight from the base. The hand of a Panda is 20 cm wide across the approach
// and ends 4 cm short of the object's axis, so two slots of one arc are kSlotPitch apart
// (a neighbour's edge clears the hand); the arcs are kArcs (m from the base: the outer a
// Panda's side grasp reaches at table height, the inner where the folded arm still clears its
// base), filled outer arc first: a slot's way in from the base is never behind a stored object.
// Directly behind the base (beyond kSlotMaxBearing), joint 1's limit (+-2.897 rad) leaves the
// arm no room to turn the hand.
constexpr double kSlotPitch = 0.15;
const double kArcs[] = {0.74, 0.65, 0.56, 0.47, 0.38};
constexpr double kSlotMaxBearing = 160.0 * M_PI / 180.0;
// franka_ros's "ready" pose: the arm upright, the hand over the base, pointing down.
const double kReady[7] = {0.0, -M_PI / 4, 0.0, -3 * M_PI / 4, 0.0, M_PI / 2, M_PI / 4};

// The safe space's slots in the base frame (x forward, y left), in the order stores fill them:
// outer arc first, and on each arc from its ends beside the robot inwards, left and right in
// turn. Every slot lies `margin` inside the safe space's table.
std::vector<Eigen::Vector2d> safeSpaceSlots(double margin) {
  std::vector<Eigen::Vector2d> slots;
  const double x_max = kSafeSpaceNear - margin, x_min = kSafeSpaceFar + margin;
  const double y_max = kSafeSpaceHalfWidth - margin;
  for (const double r : kArcs) {
    if (r <= -x_max) continue;  // the arc never leaves the robot's side of the near edge
    const double step = 2 * std::asin(kSlotPitch / (2 * r));
    for (double bearing = std::acos(x_max / r); bearing <= kSlotMaxBearing; bearing += step)
      for (const double side : {1.0, -1.0}) {
        const Eigen::Vector2d at(r * std::cos(bearing), side * r * std::sin(bearing));
        if (at.x() >= x_min && std::abs(at.y()) <= y_max) slots.push_back(at);
      }
  }
  return slots;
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
  double largest_radius = 0.0;
  for (const SceneObject& o : s.objects) largest_radius = std::max(largest_radius, o.radius);
  for (std::size_t k = 0; k < s.robots.size(); ++k) {
    const Eigen::Vector2d base(s.robots[k].base.x, s.robots[k].base.y);
    const Eigen::Vector2d forward(std::cos(yaws[k]), std::sin(yaws[k]));
    const Eigen::Vector2d left(-forward.y(), forward.x());
    const std::string& name = s.robots[k].name;
    // The retrieval table on its right.
    const Eigen::Vector2d retrieval_size(kSideTableDepth, kSideTableWidth);  // box x: forward
    g.scene.fixed.push_back(box(name + "_retrieval",
                                base - sideways * left + kForwardOffset * forward, yaws[k],
                                retrieval_size));
    // Objects are placed clear of the edges: one that tips over stays on the table.
    g.retrieval.push_back(region(g.scene.fixed.back().name, g.scene.fixed.back(),
                                 retrieval_size - Eigen::Vector2d::Constant(2 * kPlaceMargin)));
    g.scene.regions.push_back(g.retrieval.back());
    // The safe space behind it, and its slots.
    const Eigen::Vector2d safe_size(kSafeSpaceNear - kSafeSpaceFar, 2 * kSafeSpaceHalfWidth);
    g.scene.fixed.push_back(box(name + "_safe_space",
                                base + (kSafeSpaceNear + kSafeSpaceFar) / 2 * forward, yaws[k],
                                safe_size));
    g.safe_space.push_back(region(g.scene.fixed.back().name, g.scene.fixed.back(),
                                  safe_size - Eigen::Vector2d::Constant(2 * kPlaceMargin)));
    g.scene.regions.push_back(g.safe_space.back());
    std::vector<Eigen::Vector2d> slots;
    // A slot's footprint stays on the safe space's region (the table less kPlaceMargin).
    for (const Eigen::Vector2d& at : safeSpaceSlots(kPlaceMargin + largest_radius))
      slots.push_back(base + at.x() * forward + at.y() * left);
    g.safe_slots.push_back(std::move(slots));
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

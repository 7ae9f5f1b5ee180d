#include "tamp/domains/hanoi/hanoi_scene.h"

#include <cmath>
#include <utility>

#include "tamp/common/data_dir.h"
#include "tamp/geometry/robot/robot_library.h"

namespace tamp::domains::hanoi {

std::string diskName(int disk) {
  return "disk" + std::to_string(disk + 1);
}

const char* armAgent(Arm arm) {
  return arm == Arm::kLeft ? "left_arm" : "right_arm";
}

const char* shoulderLink(Arm arm) {
  return arm == Arm::kLeft ? "l_shoulder_pan_link" : "r_shoulder_pan_link";
}

Eigen::Isometry3d HanoiScene::graspPose(const Eigen::Vector3d& centre, const Eigen::Vector3d& from,
                                        int size, double pitch, bool flipped) const {
  Eigen::Vector3d u = centre - from;
  u.z() = 0;
  u.normalize();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d rotation;
  rotation.col(0) = std::cos(pitch) * u - std::sin(pitch) * z;
  rotation.col(1) = z.cross(u);
  rotation.col(2) = rotation.col(0).cross(rotation.col(1));
  if (flipped) rotation.rightCols<2>() *= -1.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = centre - u * (diskRadius(size) - grasp_depth);
  return pose;
}

geometry::Scene HanoiScene::sceneWith(const HanoiState& state) const {
  geometry::Scene scene = fixedScene();
  for (int r = 0; r < kRods; ++r)
    for (int level = 0; level < state.height(r); ++level) {
      const int disk = state.rod(r)[static_cast<std::size_t>(level)];
      geometry::Body body;
      body.name = diskName(disk);
      body.kind = "disk";
      body.shape = geometry::Shape::cylinder(diskRadius(disk), disk_thickness);
      body.pose.translation() = diskCentre(r, level);
      scene.movable.push_back(body);
    }
  return scene;
}

geometry::Scene HanoiScene::fixedScene() const {
  geometry::Scene scene;
  geometry::Body table;
  table.name = "table";
  table.kind = "table";
  table.shape = geometry::Shape::box(table_size.x(), table_size.y(), table_height);
  table.pose.translation() = Eigen::Vector3d(table_centre.x(), table_centre.y(), table_height / 2);
  scene.fixed.push_back(table);
  for (int r = 0; r < kRods; ++r) {
    geometry::Body rod;
    rod.name = "rod" + std::to_string(r + 1);
    rod.kind = "rod";
    rod.shape = geometry::Shape::cylinder(rod_radius, rod_height);
    rod.pose.translation() =
        Eigen::Vector3d(rods[static_cast<std::size_t>(r)].x(),
                        rods[static_cast<std::size_t>(r)].y(), table_height + rod_height / 2);
    scene.fixed.push_back(rod);
    geometry::Body pedestal;
    pedestal.name = "pedestal" + std::to_string(r + 1);
    pedestal.kind = "pedestal";
    pedestal.shape = geometry::Shape::cylinder(pedestal_radius, pedestal_height);
    pedestal.pose.translation() = Eigen::Vector3d(
        rod.pose.translation().x(), rod.pose.translation().y(), table_height + pedestal_height / 2);
    scene.fixed.push_back(pedestal);
  }
  return scene;
}

std::shared_ptr<const geometry::RobotModel> HanoiScene::robot() const {
  return geometry::loadRobot("pr2", robots_dir);
}

Eigen::VectorXd HanoiScene::robotState(const geometry::RobotModel& robot) const {
  Eigen::VectorXd state = robot.defaultState();
  if (const auto torso = robot.variableIndex("torso_lift_joint")) state[*torso] = torso_lift;
  // The arm that is not planned waits turned out to its side and raised, clear of the rods (at
  // 0 it points straight ahead at shoulder height, through the rods).
  const std::pair<const char*, double> idle[] = {{"l_shoulder_pan_joint", 1.5},
                                                 {"r_shoulder_pan_joint", -1.5},
                                                 {"l_shoulder_lift_joint", -0.4},
                                                 {"r_shoulder_lift_joint", -0.4}};
  for (const auto& [joint, value] : idle)
    if (const auto v = robot.variableIndex(joint)) state[*v] = value;
  return state;
}

HanoiScene HanoiScene::standard() {
  HanoiScene scene;
  scene.robots_dir = common::domainsDir() + "/robots";
  return scene;
}

HanoiScene HanoiScene::tight() {
  HanoiScene scene = standard();
  scene.rods = {Eigen::Vector2d(0.70, 0.18), Eigen::Vector2d(0.92, 0.0),
                Eigen::Vector2d(0.70, -0.18)};
  // The figures its blocking was measured with (docs/hanoi.md): the torso down, the tool frame
  // on the rim. The scene runs in the symbolic world only.
  scene.torso_lift = 0.0;
  scene.grasp_depth = 0.0;
  return scene;
}

HanoiScene HanoiScene::blocking() {
  HanoiScene scene = standard();
  scene.rods = {Eigen::Vector2d(0.70, 0.13), Eigen::Vector2d(0.90, 0.0),
                Eigen::Vector2d(0.70, -0.13)};
  // Wide disks from the smallest on (0.08 to 0.102 m at 12 disks, within the gripper's chord),
  // so that a stack of a few disks already stands in the approach to the middle rod; thicker,
  // so that it rises above the approach fast.
  scene.smallest_radius = 0.08;
  scene.radius_step = 0.002;
  scene.disk_thickness = 0.035;
  return scene;
}

std::optional<HanoiScene> HanoiScene::named(const std::string& name) {
  if (name == "standard") return standard();
  if (name == "tight") return tight();
  if (name == "blocking") return blocking();
  return std::nullopt;
}

}  // namespace tamp::domains::hanoi

#include "tamp/domains/hanoi/hanoi_scene.h"

#include <utility>

#include "tamp/common/data_dir.h"
#include "tamp/geometry/robot/robot_library.h"

namespace tamp::domains::hanoi {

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
  return scene;
}

std::optional<HanoiScene> HanoiScene::named(const std::string& name) {
  if (name == "standard") return standard();
  if (name == "tight") return tight();
  return std::nullopt;
}

}  // namespace tamp::domains::hanoi

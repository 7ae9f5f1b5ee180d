#pragma once
// The geometric Tower of Hanoi scene of the paper's section 6.1.2: a PR2 with its base fixed in
// front of a table, three rods standing in a triangle on the table, and up to kMaxDisks disks
// threaded on the rods. Plain data, with the figures every derived fact depends on (defaults in
// docs/hanoi.md); the facts themselves are derived once at set-up (hanoi_geometry.h).
//
// Frames: the world frame is the PR2's odom frame (base at the origin, facing +x, z up); the
// left arm is on +y. Disk k (0 the smallest) has radius disk_radius(k); a disk at level l (0 on
// its rod's pedestal) has its mid-plane at levelHeight(l).

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/hanoi/hanoi_state.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::domains::hanoi {

struct HanoiScene {
  std::string robots_dir;      ///< folder of pr2.urdf (common::domainsDir() + "/robots")
  double torso_lift = 0.0;     ///< the PR2's torso joint, m (0 .. 0.33)
  double table_height = 0.55;  ///< table top above the floor, m
  Eigen::Vector3d table_centre{0.75, 0.0, 0.0};  ///< x, y of the top's centre (z unused)
  Eigen::Vector2d table_size{0.7, 1.2};          ///< x, y extents, m
  /// Rod axes (x, y) in the world frame: rod 1 on the left, rod 2 in the middle, rod 3 on the
  /// right, in a triangle.
  std::array<Eigen::Vector2d, kRods> rods{Eigen::Vector2d(0.66, 0.55), Eigen::Vector2d(0.95, 0.0),
                                          Eigen::Vector2d(0.66, -0.55)};
  double rod_radius = 0.008;
  /// Each rod stands on a pedestal (a post under the lowest disk, narrower than the smallest
  /// disk), so that the gripper and forearm clear the table at the lowest level.
  double pedestal_height = 0.08;
  double pedestal_radius = 0.03;
  double rod_height = 0.40;       ///< above the table
  double disk_thickness = 0.03;   ///< thick: a stack rises fast (12 disks: 0.36 m)
  double smallest_radius = 0.05;  ///< disk 0
  double radius_step = 0.005;     ///< disk k: smallest_radius + k * radius_step
  /// How far the tool frame (between the finger tips' bases) sits inside a disk's rim at a grasp:
  /// the side grasp pinches a chord at the rim, approaching horizontally from the arm's shoulder.
  double grasp_depth = 0.0;
  /// Downward pitches of the approach tried at each grasp, in order (rad): horizontal first;
  /// pitched approaches keep the forearm off the table at the lowest levels.
  std::vector<double> approach_pitches{0.0, 0.4, 0.8};
  /// The horizontal approach direction: from the arm's shoulder towards the rod axis (true), or
  /// straight ahead, +x (false).
  bool approach_from_shoulder = true;

  double diskRadius(int size) const { return smallest_radius + radius_step * size; }
  /// Height of the mid-plane of a disk at `level`.
  double levelHeight(int level) const {
    return table_height + pedestal_height + disk_thickness * (level + 0.5);
  }
  /// Height of the top of a stack of `height` disks.
  double stackTop(int height) const {
    return table_height + pedestal_height + disk_thickness * height;
  }

  /// The fixed bodies (table, rods) as a geometry::Scene.
  geometry::Scene fixedScene() const;
  /// The PR2 at its fixed pose (loadRobot("pr2", robots_dir)).
  std::shared_ptr<const geometry::RobotModel> robot() const;
  /// The robot state: the torso at torso_lift, both arms turned out and raised (the idle
  /// posture of the arm not planned), every other joint at 0.
  Eigen::VectorXd robotState(const geometry::RobotModel& robot) const;
  /// The paper's scene with this testbed's figures (robots_dir from common::domainsDir()): rods
  /// wide apart, so that the left arm reaches rods 1-2 and the right arm rods 2-3 (a disk between
  /// rods 1 and 3 goes through a hand-over), and no stack comes near another rod's approach.
  static HanoiScene standard();
  /// The same robot and disks with the rods in a tight triangle ((0.70, +-0.18), (0.92, 0)):
  /// both arms reach every rod, and a stack on rod 1 (3) blocks the left (right) arm's approach
  /// to rod 2 once it is a few disks taller than the approach's level.
  static HanoiScene tight();
  /// A scene by name: "standard" or "tight"; nothing otherwise.
  static std::optional<HanoiScene> named(const std::string& name);
};

}  // namespace tamp::domains::hanoi

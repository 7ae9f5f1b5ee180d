#pragma once
// The geometric Tower of Hanoi scene of the paper's section 6.1.2: a PR2 with its base fixed in
// front of a table, three rods standing in a triangle on the table, and up to kMaxDisks disks
// threaded on the rods. Plain data, with the figures every derived fact depends on (defaults in
// docs/hanoi.md); the facts themselves are derived once at set-up (hanoi_geometry.h).
//
// Frames: the world frame is the PR2's odom frame (base at the origin, facing +x, z up); the
// left arm is on +y. Disk k (0 the smallest) has radius disk_radius(k); a disk at level l (0 on
// its rod's pedestal) has its mid-plane at levelHeight(l).

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/hanoi/hanoi_state.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::domains::hanoi {

/// The name of disk `disk` (0 the smallest) in scenes and traces: disk1 .. diskN.
std::string diskName(int disk);
/// The PR2 agent of `arm` (left_arm, right_arm) and the link its approaches come from.
const char* armAgent(Arm arm);
const char* shoulderLink(Arm arm);

struct HanoiScene {
  std::string robots_dir;  ///< folder of pr2.urdf (common::domainsDir() + "/robots")
  /// The PR2's torso joint, m (0 .. 0.33): raised 0.1, so that an arm can lift a disk at the
  /// lowest level of the middle rod straight over the rod's top at its stretched length.
  double torso_lift = 0.1;
  double table_height = 0.55;                    ///< table top above the floor, m
  Eigen::Vector3d table_centre{0.75, 0.0, 0.0};  ///< x, y of the top's centre (z unused)
  Eigen::Vector2d table_size{0.7, 1.2};          ///< x, y extents, m
  /// Rod axes (x, y) in the world frame: rod 1 on the left, rod 2 in the middle, rod 3 on the
  /// right, in a triangle.
  std::array<Eigen::Vector2d, kRods> rods{Eigen::Vector2d(0.66, 0.55), Eigen::Vector2d(0.95, 0.0),
                                          Eigen::Vector2d(0.66, -0.55)};
  double rod_radius = 0.008;
  /// The disks' hole around their rod (the geometric world simulates a disk as a ring; planning
  /// and the derived facts take it as a solid cylinder, which the rod is inside).
  double disk_hole_radius = 0.014;
  /// Each rod stands on a pedestal (a post under the lowest disk, narrower than the smallest
  /// disk), so that the gripper and forearm clear the table at the lowest level.
  double pedestal_height = 0.08;
  double pedestal_radius = 0.03;
  double rod_height = 0.40;       ///< above the table
  double disk_thickness = 0.03;   ///< thick: a stack rises fast (12 disks: 0.36 m)
  double smallest_radius = 0.05;  ///< disk 0
  double radius_step = 0.005;     ///< disk k: smallest_radius + k * radius_step
  /// How far the tool frame sits inside a disk's rim at a grasp (negative: outside): the side
  /// grasp pinches a chord at the rim, approaching horizontally from the arm's shoulder. The
  /// PR2's finger tips reach fingertip_reach past the tool frame, so they close on the chord
  /// fingertip_reach + grasp_depth (1 cm) inside the rim, which the open gripper spans up to a
  /// radius of 0.105 m (12 disks).
  double grasp_depth = -0.015;
  double fingertip_reach = 0.025;  ///< pr2.urdf: finger boxes end 2.5 cm past the tool frame
  /// The chord of disk `size` between the finger tips at a grasp.
  double graspChord(int size) const {
    const double r = diskRadius(size), inside = fingertip_reach + grasp_depth;
    return 2.0 * std::sqrt(std::max(0.0, r * r - (r - inside) * (r - inside)));
  }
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

  /// The centre of a disk at `level` of `rod`.
  Eigen::Vector3d diskCentre(int rod, int level) const {
    const Eigen::Vector2d& axis = rods[static_cast<std::size_t>(rod)];
    return {axis.x(), axis.y(), levelHeight(level)};
  }
  /// The side grasp of disk `size` centred at `centre`, approached horizontally from `from` (an
  /// arm's shoulder) and pitched `pitch` rad down: tool x (the approach) towards the disk's axis,
  /// tool y horizontal (the fingers close horizontally), the tool frame grasp_depth inside the
  /// rim. A place of the disk there is the same pose. `flipped`: the same grasp turned by pi
  /// about the approach (tool z down, the fingers swapped), whose IK solutions have the arm's
  /// rolls turned by about pi.
  Eigen::Isometry3d graspPose(const Eigen::Vector3d& centre, const Eigen::Vector3d& from, int size,
                              double pitch, bool flipped = false) const;
  /// Where an arm's approach to a disk at `centre` comes from: the shoulder, or straight from
  /// the robot's side (approach_from_shoulder).
  Eigen::Vector3d approachFrom(const Eigen::Vector3d& shoulder,
                               const Eigen::Vector3d& centre) const {
    return approach_from_shoulder ? shoulder : Eigen::Vector3d(centre - Eigen::Vector3d::UnitX());
  }
  /// How high a disk at `level` must rise for its bottom to clear its rod's top by `clearance`.
  double liftOverRod(int level, double clearance = 0.03) const {
    return table_height + rod_height + clearance - stackTop(level);
  }

  /// The fixed bodies (table, rods) as a geometry::Scene.
  geometry::Scene fixedScene() const;
  /// The fixed bodies and the disks of `state` that are on rods, as movable bodies (kind
  /// "disk", named diskName) at their levels; held disks are left out.
  geometry::Scene sceneWith(const HanoiState& state) const;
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
  /// to rod 2 once it is a few disks taller than the approach's level. The torso at 0 and the
  /// tool frame on the rim (grasp_depth 0): the symbolic world only (its fingers would reach
  /// into the disks in the geometric one).
  static HanoiScene tight();
  /// The standard robot, torso and grasp (so the geometric world runs it) with the rods in a
  /// tight triangle ((0.70, +-0.13), (0.90, 0)) and wide, thick disks (radius 0.08 + 0.002 k,
  /// 0.035 m thick): both arms reach every rod, and a stack on rod 1 (3) a level or two taller
  /// than a grasp's level on rod 2 is in the left (right) arm's way to it, in the geometric world
  /// as in the derived facts (docs/hanoi.md).
  static HanoiScene blocking();
  /// A scene by name: "standard", "tight" or "blocking"; nothing otherwise.
  static std::optional<HanoiScene> named(const std::string& name);
};

}  // namespace tamp::domains::hanoi

#pragma once
// PlanningContext: what every geometric query and skill needs to know about the robot's
// situation, passed as one object (as OMPL planners see only a SpaceInformation): the robot and
// its base pose, a snapshot of the scene and of the robot state, which agent holds which object,
// contacts allowed beyond the robot's default self-contacts, and the collision backend that
// builds checkers. collisionWorld() is the one place a query's CollisionWorld is assembled.
//
// Plain data: copy it to ask about a hypothetical scene or state.

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/collision/collision_world.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

class Simulator;
class ScenePerception;

/// An object in an agent's gripper.
struct HeldObject {
  std::string agent;
  std::string object;
};

/// What a query's collision world leaves out or allows on top of the context's own pairs.
struct WorldOptions {
  std::string without;                  ///< an object left out (the one about to be grasped)
  bool attach_held = true;              ///< held objects ride with their gripper
  bool held_may_touch_fixed = false;    ///< a held object just lifted may still touch its support
  bool self_contacts_at_state = false;  ///< allow the robot's self contacts of `state`
};

struct PlanningContext {
  std::shared_ptr<const RobotModel> robot;
  Eigen::Isometry3d robot_base = Eigen::Isometry3d::Identity();
  Scene scene;
  Eigen::VectorXd state;  ///< all robot variables
  std::vector<HeldObject> held;
  AllowedCollisions allowed;  ///< pairs allowed in every world built from this context
  CollisionBackend backend = CollisionBackend::Fcl;

  /// The robot at `base` in `state` among `scene`, nothing held.
  static PlanningContext of(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& base,
                            Scene scene, Eigen::VectorXd state);
  /// The simulator's robot, state and held objects now, and its scene as `perception` sees it
  /// (the simulator's own scene when null).
  static PlanningContext observe(const Simulator& simulator,
                                 CollisionBackend backend = CollisionBackend::Fcl,
                                 ScenePerception* perception = nullptr);

  const Agent& agent(const std::string& name) const { return robot->agent(name); }
  /// The object `agent` holds, if any.
  std::optional<std::string> heldBy(const std::string& agent) const;
  /// The scene's bodies as obstacles, held objects attached, allowances as `options` says.
  CollisionWorld collisionWorld(const WorldOptions& options = {}) const;
  std::unique_ptr<CollisionChecker> checker(const CollisionWorld& world) const;
  std::unique_ptr<CollisionChecker> checker(const WorldOptions& options = {}) const {
    return checker(collisionWorld(options));
  }
  /// World pose of the agent's chain base at `state`.
  Eigen::Isometry3d chainBase(const Agent& agent) const;
  /// World pose of the agent's tool frame (the gripper's tool link, else the tip) at `q`.
  Eigen::Isometry3d toolPose(const Agent& agent, const Eigen::VectorXd& q) const;
  int toolLink(const Agent& agent) const;
};

/// The agent's joint values (base to tip) in the full robot state `state`.
Eigen::VectorXd jointsOf(const Agent& agent, const Eigen::VectorXd& state);
/// Writes the agent's joint values into the full robot state `state`.
void setJoints(const Agent& agent, const Eigen::VectorXd& joints, Eigen::VectorXd& state);
/// `state` with the agent's joints replaced by `joints`.
Eigen::VectorXd withJoints(const Agent& agent, Eigen::VectorXd state,
                           const Eigen::VectorXd& joints);

/// Seeds that lead IK into different solution branches, for callers that need a branch with
/// some property (a straight lift, a straight descent): 0 the agent's joints in `state`, 1 the
/// joints at 0 (within the limits: the arm stretched, its rolls level), from 2 on none (an empty
/// seed: IK's random restarts only).
Eigen::VectorXd ikBranchSeed(const Agent& agent, const Eigen::VectorXd& state, int branch);

/// An IK filter that accepts the agent's joints when `full` with them passes `checker`.
std::function<bool(const Eigen::VectorXd&)> validIn(const Agent& agent, Eigen::VectorXd full,
                                                    CollisionChecker& checker);

/// The agent's joints that put its tool frame at `world_pose`, the chain base taken at the
/// context's state; IK from `seed` (agent joints) then random restarts.
std::optional<Eigen::VectorXd> solveIkAt(const PlanningContext& context, const Agent& agent,
                                         const Eigen::Isometry3d& world_pose,
                                         const Eigen::VectorXd& seed, std::mt19937_64& rng,
                                         const IkOptions& options = {});

}  // namespace tamp::geometry

#pragma once
// Simulator: the ground truth of the workspace, a Bullet dynamics world (float build).
// Fixed bodies are static, movable objects are dynamic rigid bodies (cylinders with rolling
// friction so that a toppled one does not roll off), every robot link is a kinematic body that
// follows the commanded joint path, so a moving arm pushes what it touches. A grasped object
// becomes kinematic and rides with the tool link; on release it is dynamic again and the world
// settles. A static floor under everything keeps a dropped object in the world: nothing is lost,
// objectStates() accounts for every object (on a fixed body, in a gripper, or fallen).
// Not thread safe; one simulator per thread.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

namespace detail {
struct SimWorld;
}

struct SimulatorOptions {
  double time_step = 1.0 / 240.0;
  double joint_speed = 1.0;    ///< rad/s (m/s for prismatic joints) of the kinematic robot
  int max_settle_steps = 960;  ///< 4 s at 240 Hz
  double density = 600.0;      ///< kg/m^3 of movable objects
  double friction = 0.8;
  double rolling_friction = 0.001;  ///< cylinders only (BUILD.md: they roll off otherwise)
  double grasp_tolerance = 0.03;    ///< the tool frame must be this close to the object's axis
  double fallen_margin = 0.03;      ///< below a surface by more than this: not on it
  /// Movable cylinders of these kinds are simulated as rings around a hole of the radius given
  /// (a polygon of boxes): a disk threaded on a rod, held on it by the rod.
  std::map<std::string, double> ring_holes;
  int ring_segments = 16;
  /// Contacts that keep a resting object where it stands: Coulomb friction in both tangent
  /// directions, the constraints solved in a seeded random order, penetration recovered at 0.05
  /// per step, a cylinder's rolling friction about its own axis only, and a contact of fewer
  /// than two points between a movable body and a fixed one completed around the rim at once
  /// (so that a released cylinder landing on one point neither tips nor spins). Off (Bullet's
  /// defaults):
  /// objects nothing touches creep, up to 10 mm in 55 s beside a working arm. Not the default
  /// yet: it changes the outcome of several end-to-end geometric runs (hand-overs, pushes);
  /// the multi_clutter world turns it on.
  bool steady_contacts = false;
};

enum class ObjectLocation { OnFixedBody, InGripper, Fallen };

struct ObjectState {
  std::string name;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  ObjectLocation location = ObjectLocation::OnFixedBody;
  std::string support;  ///< fixed body it stands on, or the agent holding it; empty when fallen
};

class Simulator {
 public:
  Simulator(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& robot_base,
            const Scene& scene, const Eigen::VectorXd& robot_state, SimulatorOptions options = {});
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Moves the robot through `path` (all variables per state) at the joint speed times
  /// `speed_scale`, stepping the dynamics; held objects follow, others are pushed by contact
  /// (slowly, a scale below 1, so that a pushed object slides instead of being knocked over).
  void executePath(const std::vector<Eigen::VectorXd>& path, double speed_scale = 1.0);
  /// Attaches `object` to the agent's tool link if the tool frame is within grasp_tolerance of
  /// `axis_distance` from the object's vertical axis (0: on the axis; a rim grasp: the radius)
  /// and inside its height; false (nothing changes) otherwise.
  bool grasp(const std::string& agent, const std::string& object, double axis_distance = 0.0);
  /// An in-air exchange: `taker` takes what `giver` holds, if its tool frame is within
  /// grasp_tolerance of `axis_distance` from the object's axis (as grasp()); the giver lets go,
  /// the object stays kinematic. False (nothing changes) otherwise.
  bool handOver(const std::string& giver, const std::string& taker, double axis_distance = 0.0);
  /// Lets go of whatever `agent` holds and settles the world; false if it held nothing.
  bool release(const std::string& agent);
  /// Steps until every object rests (or max_settle_steps); returns the steps taken.
  int settle();
  void step(int steps);

  std::vector<ObjectState> objectStates() const;
  /// The scene now: fixed bodies unchanged, movable objects at their simulated poses.
  Scene scene() const;
  const Eigen::VectorXd& robotState() const { return robot_state_; }
  const std::shared_ptr<const RobotModel>& robot() const { return robot_; }
  const Eigen::Isometry3d& robotBase() const { return robot_base_; }
  std::optional<std::string> held(const std::string& agent) const;
  std::uint64_t stepCount() const { return steps_; }
  /// Called each time executePath has brought the robot to one of its states (run traces);
  /// empty: none. Observing changes nothing simulated, so a const simulator accepts it.
  void observeWaypoints(std::function<void(const Simulator&)> observer) const {
    waypoint_observer_ = std::move(observer);
  }

 private:
  void placeRobot(const Eigen::VectorXd& state);
  void stepOnce();

  std::shared_ptr<const RobotModel> robot_;
  Eigen::Isometry3d robot_base_;
  Scene scene_;
  Eigen::VectorXd robot_state_;
  SimulatorOptions options_;
  std::unique_ptr<detail::SimWorld> world_;
  std::uint64_t steps_ = 0;
  mutable std::function<void(const Simulator&)> waypoint_observer_;
};

}  // namespace tamp::geometry

#pragma once
// The retreat skill: after a release, open the gripper and back the tool off straight along its
// approach and up (IK in the arm's current branch; the full back-off, else a shorter one, else
// straight up, the first clear of every object on its way, else the first that ends clear, else
// the first IK reaches), then, given a home configuration, plan back to it among the objects (an
// arm left by its object is in the way of the other arm), out of whatever fixed body or self
// contact the back-off still touches, never through a movable object (allowed, the arm would
// sweep it off the table on its way home).

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/skill_result.h"

namespace tamp::geometry {

struct RetreatOptions {
  MotionOptions motion;
  double back_off = 0.08;  ///< m along the approach axis
  double rise = 0.03;      ///< m up
  /// rad: the largest joint change of the back-off (it is executed as a joint-space line)
  double max_joint_step = 0.3;
  /// Whether the gripper opens as the arm backs off: after a place, so that the fingers leave
  /// the object. Not after a push: its fingers are closed beside the object pushed, and opening
  /// there (at the joint speed) strikes it.
  bool open_gripper = true;
  IkOptions ik = [] {
    IkOptions o;
    o.max_attempts = 10;
    return o;
  }();
};

/// Retreats `agent`; `home` (all robot variables) is where its joints go back to, if given.
ActionResult retreat(Simulator& sim, const std::string& agent, const RetreatOptions& options,
                     std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                     const std::optional<Eigen::VectorXd>& home = std::nullopt);

/// Plans `agent`'s joints back to their values in `home` (all robot variables) among the scene
/// now, out of whatever fixed body or self contact the start still touches (never through a
/// movable object), with what the agent holds: the last step of retreat, and how an arm that
/// lifted an item carries it back to a waiting posture.
ActionResult planHome(Simulator& sim, const std::string& agent, const MotionOptions& motion,
                      const std::function<std::uint64_t()>& next_seed, const Eigen::VectorXd& home);

}  // namespace tamp::geometry

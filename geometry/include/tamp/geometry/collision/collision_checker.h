#pragma once
// CollisionChecker: is a robot state free of collisions in a CollisionWorld? One small interface
// (isValid), optional queries with defaults, two backends side by side (fcl/, bullet/); pick one
// with makeCollisionChecker() (collision_backend.h).
//
// Checkers keep per-query buffers and the backends' mutable structures: they are NOT thread
// safe. Give each thread its own clone().

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tamp::geometry {

class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;

  /// True when the robot at `state` (all variables) touches nothing it is not allowed to.
  virtual bool isValid(const Eigen::VectorXd& state) = 0;
  /// Smallest distance between checked pairs (<= 0 when in collision); nullopt when the backend
  /// does not compute distances.
  virtual std::optional<double> distance(const Eigen::VectorXd& state);
  /// Names of every checked pair in collision at `state` (empty when valid).
  virtual std::vector<std::pair<std::string, std::string>> collidingPairs(
      const Eigen::VectorXd& state) = 0;
  /// An independent checker of the same world, for another thread.
  virtual std::unique_ptr<CollisionChecker> clone() const = 0;
  virtual std::string_view backendName() const = 0;

  /// isValid() calls since construction or the last reset.
  std::uint64_t checkCount() const { return checks_; }
  void resetCheckCount() { checks_ = 0; }

 protected:
  std::uint64_t checks_ = 0;
};

}  // namespace tamp::geometry

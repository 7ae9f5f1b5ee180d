#pragma once
// FclCollisionChecker: the default backend. Obstacles sit in an FCL DynamicAABBTree broadphase
// manager; each movable robot body is queried against it with early exit on the first contact,
// then the self-collision pairs are tested (AABB first). Not thread safe: clone() per thread.

#include <memory>

#include "tamp/geometry/collision/collision_checker.h"
#include "tamp/geometry/collision/collision_world.h"

namespace tamp::geometry {

namespace detail {
struct FclState;
}

class FclCollisionChecker final : public CollisionChecker {
 public:
  explicit FclCollisionChecker(const CollisionWorld& world);
  ~FclCollisionChecker() override;

  bool isValid(const Eigen::VectorXd& state) override;
  std::optional<double> distance(const Eigen::VectorXd& state) override;
  std::vector<std::pair<std::string, std::string>> collidingPairs(
      const Eigen::VectorXd& state) override;
  std::unique_ptr<CollisionChecker> clone() const override;
  std::string_view backendName() const override { return "fcl"; }

 private:
  CollisionWorld world_;
  std::unique_ptr<detail::FclState> state_;
};

}  // namespace tamp::geometry

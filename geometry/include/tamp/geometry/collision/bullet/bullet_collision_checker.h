#pragma once
// BulletCollisionChecker: the second backend (Bullet, float build). Obstacles are static objects
// of a btCollisionWorld (btDbvtBroadphase); each movable robot body runs contactTest() against
// it, whose filter stops after the first contact; self pairs use contactPairTest() after an AABB
// test. Box and cylinder margins are set to 2 mm (Bullet rounds their edges by the margin), so
// answers can differ from FCL within a few millimetres of contact. Not thread safe: clone().

#include <memory>

#include "tamp/geometry/collision/collision_checker.h"
#include "tamp/geometry/collision/collision_world.h"

namespace tamp::geometry {

namespace detail {
struct BulletState;
}

class BulletCollisionChecker final : public CollisionChecker {
 public:
  explicit BulletCollisionChecker(const CollisionWorld& world);
  ~BulletCollisionChecker() override;

  bool isValid(const Eigen::VectorXd& state) override;
  std::vector<std::pair<std::string, std::string>> collidingPairs(
      const Eigen::VectorXd& state) override;
  std::unique_ptr<CollisionChecker> clone() const override;
  std::string_view backendName() const override { return "bullet"; }

 private:
  CollisionWorld world_;
  std::unique_ptr<detail::BulletState> state_;
};

}  // namespace tamp::geometry

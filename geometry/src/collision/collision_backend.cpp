#include "tamp/geometry/collision/collision_backend.h"

#include "tamp/geometry/collision/bullet/bullet_collision_checker.h"
#include "tamp/geometry/collision/fcl/fcl_collision_checker.h"

namespace tamp::geometry {

std::string_view collisionBackendName(CollisionBackend backend) {
  return backend == CollisionBackend::Fcl ? "fcl" : "bullet";
}

std::unique_ptr<CollisionChecker> makeCollisionChecker(const CollisionWorld& world,
                                                       CollisionBackend backend) {
  if (backend == CollisionBackend::Bullet) return std::make_unique<BulletCollisionChecker>(world);
  return std::make_unique<FclCollisionChecker>(world);
}

}  // namespace tamp::geometry

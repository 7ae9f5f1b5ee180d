#pragma once

#include <memory>
#include <string_view>

#include "tamp/geometry/collision/collision_checker.h"
#include "tamp/geometry/collision/collision_world.h"

namespace tamp::geometry {

enum class CollisionBackend { Fcl, Bullet };

std::string_view collisionBackendName(CollisionBackend backend);
/// FCL is the default (exact shapes, distance queries); speeds of both are in geometry/README.md.
std::unique_ptr<CollisionChecker> makeCollisionChecker(
    const CollisionWorld& world, CollisionBackend backend = CollisionBackend::Fcl);

}  // namespace tamp::geometry

#include "tamp/geometry/collision/bullet/bullet_collision_checker.h"

#include <btBulletCollisionCommon.h>

#include "collision/detail/collision_layout.h"

namespace tamp::geometry {
namespace detail {
namespace {

// Bullet rounds box and cylinder edges by the collision margin (default 4 cm); 2 mm keeps the
// shapes close to FCL's exact ones while GJK stays robust.
constexpr btScalar kMargin = 0.002f;

std::unique_ptr<btCollisionShape> makeShape(const Shape& s) {
  std::unique_ptr<btConvexInternalShape> shape;
  switch (s.type) {
    case ShapeType::Box:
      shape = std::make_unique<btBoxShape>(btVector3(static_cast<btScalar>(0.5 * s.box_size.x()),
                                                     static_cast<btScalar>(0.5 * s.box_size.y()),
                                                     static_cast<btScalar>(0.5 * s.box_size.z())));
      shape->setMargin(kMargin);
      break;
    case ShapeType::Cylinder:
      shape = std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(s.radius),
                                                           static_cast<btScalar>(s.radius),
                                                           static_cast<btScalar>(0.5 * s.length)));
      shape->setMargin(kMargin);
      break;
    case ShapeType::Sphere:
      shape = std::make_unique<btSphereShape>(static_cast<btScalar>(s.radius));
      break;
    case ShapeType::Capsule:
      shape = std::make_unique<btCapsuleShapeZ>(static_cast<btScalar>(s.radius),
                                                static_cast<btScalar>(s.length));
      break;
  }
  return shape;
}

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  btMatrix3x3 basis(static_cast<btScalar>(r(0, 0)), static_cast<btScalar>(r(0, 1)),
                    static_cast<btScalar>(r(0, 2)), static_cast<btScalar>(r(1, 0)),
                    static_cast<btScalar>(r(1, 1)), static_cast<btScalar>(r(1, 2)),
                    static_cast<btScalar>(r(2, 0)), static_cast<btScalar>(r(2, 1)),
                    static_cast<btScalar>(r(2, 2)));
  return btTransform(basis, btVector3(static_cast<btScalar>(t.translation().x()),
                                      static_cast<btScalar>(t.translation().y()),
                                      static_cast<btScalar>(t.translation().z())));
}

// Stops at the first contact (needsCollision refuses every further pair) unless collecting.
struct FirstContact : btCollisionWorld::ContactResultCallback {
  const std::vector<char>* allowed = nullptr;  // per obstacle (user index), null for self pairs
  const std::vector<btScalar>* obstacle_radius = nullptr;
  btVector3 body_centre{0, 0, 0};
  btScalar body_radius = 0;
  bool collect_all = false;
  std::vector<int> hits;  // obstacle indices (or -1 for self pairs)

  bool needsCollision(btBroadphaseProxy* proxy) const override {
    if (!collect_all && !hits.empty()) return false;
    if (allowed) {
      const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
      const int o = obj->getUserIndex();
      if (o >= 0 && (*allowed)[o]) return false;
      // Same bounding-sphere filter as the FCL backend (shapes are centred on their frames).
      if (o >= 0 && obstacle_radius) {
        const btScalar r = body_radius + (*obstacle_radius)[o];
        if ((obj->getWorldTransform().getOrigin() - body_centre).length2() > r * r) return false;
      }
    }
    return true;
  }

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                           const btCollisionObjectWrapper* b, int, int) override {
    if (cp.getDistance() > 0) return 0;  // a near miss within the contact threshold
    const int oa = a->getCollisionObject()->getUserIndex();
    const int ob = b->getCollisionObject()->getUserIndex();
    const int o = std::max(oa, ob);
    if (std::find(hits.begin(), hits.end(), o) == hits.end()) hits.push_back(o);
    return 0;
  }
};

// The default pools (4096 manifolds and algorithms) take ~25 ms to allocate per checker; queries
// here need a handful at a time.
btDefaultCollisionConstructionInfo smallPools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 64;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 64;
  return info;
}

}  // namespace

struct BulletState {
  explicit BulletState(const CollisionWorld& world)
      : layout(world),
        configuration(smallPools()),
        dispatcher(&configuration),
        collision_world(&dispatcher, &broadphase, &configuration) {
    for (std::size_t o = 0; o < world.obstacles.size(); ++o) {
      shapes.push_back(makeShape(world.obstacles[o].shape));
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(shapes.back().get());
      obj->setWorldTransform(toBullet(world.obstacles[o].pose));
      obj->setUserIndex(static_cast<int>(o));
      env_radius.push_back(static_cast<btScalar>(world.obstacles[o].shape.boundingRadius()));
      collision_world.addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                                         btBroadphaseProxy::AllFilter);
      env.push_back(std::move(obj));
    }
    collision_world.updateAabbs();
    // Robot bodies stay outside the world: contactTest() queries the broadphase with their AABB.
    for (const RobotBody& b : layout.bodies) {
      shapes.push_back(makeShape(b.shape));
      auto obj = std::make_unique<btCollisionObject>();
      obj->setCollisionShape(shapes.back().get());
      obj->setUserIndex(-1);
      robot.push_back(std::move(obj));
      robot_radius.push_back(static_cast<btScalar>(b.shape.boundingRadius()));
    }
    aabb_min.resize(robot.size());
    aabb_max.resize(robot.size());
  }

  ~BulletState() {
    for (auto& obj : env) collision_world.removeCollisionObject(obj.get());
  }

  void update(const CollisionWorld& world, const Eigen::VectorXd& state) {
    world.robot->forwardKinematics(state, link_poses);
    for (std::size_t b = 0; b < robot.size(); ++b) {
      const btTransform t =
          toBullet(layout.bodyPose(world.robot_base, link_poses, static_cast<int>(b)));
      robot[b]->setWorldTransform(t);
      robot[b]->getCollisionShape()->getAabb(t, aabb_min[b], aabb_max[b]);
    }
  }

  FirstContact envQuery(int b, bool collect_all) const {
    FirstContact cb;
    cb.allowed = &layout.env_allowed[b];
    cb.obstacle_radius = &env_radius;
    cb.body_centre = robot[b]->getWorldTransform().getOrigin();
    cb.body_radius = robot_radius[b];
    cb.collect_all = collect_all;
    return cb;
  }

  bool selfPairCollides(int i, int j) {
    if (!TestAabbAgainstAabb2(aabb_min[i], aabb_max[i], aabb_min[j], aabb_max[j])) return false;
    const btScalar r = robot_radius[i] + robot_radius[j];
    if ((robot[i]->getWorldTransform().getOrigin() - robot[j]->getWorldTransform().getOrigin())
            .length2() > r * r)
      return false;
    FirstContact cb;
    collision_world.contactPairTest(robot[i].get(), robot[j].get(), cb);
    return !cb.hits.empty();
  }

  CollisionLayout layout;
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btCollisionWorld collision_world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> env;
  std::vector<std::unique_ptr<btCollisionObject>> robot;
  std::vector<btVector3> aabb_min, aabb_max;
  std::vector<btScalar> env_radius, robot_radius;
  std::vector<Eigen::Isometry3d> link_poses;
};

}  // namespace detail

BulletCollisionChecker::BulletCollisionChecker(const CollisionWorld& world)
    : world_(world), state_(std::make_unique<detail::BulletState>(world_)) {}

BulletCollisionChecker::~BulletCollisionChecker() = default;

std::unique_ptr<CollisionChecker> BulletCollisionChecker::clone() const {
  return std::make_unique<BulletCollisionChecker>(world_);
}

bool BulletCollisionChecker::isValid(const Eigen::VectorXd& state) {
  ++checks_;
  detail::BulletState& s = *state_;
  s.update(world_, state);
  if (!s.env.empty()) {
    for (int b : s.layout.moving) {
      detail::FirstContact cb = s.envQuery(b, false);
      s.collision_world.contactTest(s.robot[b].get(), cb);
      if (!cb.hits.empty()) return false;
    }
  }
  for (const auto& [i, j] : s.layout.self_pairs)
    if (s.selfPairCollides(i, j)) return false;
  return true;
}

std::vector<std::pair<std::string, std::string>> BulletCollisionChecker::collidingPairs(
    const Eigen::VectorXd& state) {
  detail::BulletState& s = *state_;
  s.update(world_, state);
  std::vector<std::pair<std::string, std::string>> out;
  for (int b : s.layout.moving) {
    if (s.env.empty()) break;
    detail::FirstContact cb = s.envQuery(b, true);
    s.collision_world.contactTest(s.robot[b].get(), cb);
    for (int o : cb.hits) out.emplace_back(s.layout.bodies[b].name, world_.obstacles[o].name);
  }
  for (const auto& [i, j] : s.layout.self_pairs)
    if (s.selfPairCollides(i, j))
      out.emplace_back(s.layout.bodies[i].name, s.layout.bodies[j].name);
  return out;
}

}  // namespace tamp::geometry

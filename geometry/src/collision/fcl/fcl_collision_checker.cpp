#include "tamp/geometry/collision/fcl/fcl_collision_checker.h"

#include <fcl/fcl.h>

#include <cstdint>
#include <limits>

#include "collision/detail/collision_layout.h"

namespace tamp::geometry {
namespace detail {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(s.box_size.x(), s.box_size.y(), s.box_size.z());
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(s.radius);
    case ShapeType::Capsule:
      return std::make_shared<fcl::Capsuled>(s.radius, s.length);
  }
  return nullptr;
}

// Obstacles carry their index + 1 as user data; robot bodies carry nullptr.
int obstacleIndex(const fcl::CollisionObjectd* o) {
  return static_cast<int>(reinterpret_cast<std::intptr_t>(o->getUserData())) - 1;
}

struct EnvQuery {
  const std::vector<char>* allowed = nullptr;
  const std::vector<double>* obstacle_radius = nullptr;
  double body_radius = 0.0;
  bool collect_all = false;
  int hits = 0;
  std::vector<int> hit_obstacles;
  fcl::CollisionRequestd request;  // one contact, no penetration depth: the cheapest query
  fcl::CollisionResultd result;    // reused: a fresh one costs a malloc per narrowphase call
};

// Shapes are centred on their frames, so two bounding spheres that do not meet rule a pair out
// before the (much dearer) GJK; AABBs of long capsules overlap far more often than the shapes.
bool spheresApart(const fcl::CollisionObjectd* a, double ra, const fcl::CollisionObjectd* b,
                  double rb) {
  return (a->getTranslation() - b->getTranslation()).squaredNorm() > (ra + rb) * (ra + rb);
}

bool envCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* q = static_cast<EnvQuery*>(data);
  const int obstacle = std::max(obstacleIndex(a), obstacleIndex(b));
  if ((*q->allowed)[obstacle]) return false;
  if (spheresApart(a, q->body_radius, b, (*q->obstacle_radius)[obstacle])) return false;
  q->result.clear();
  if (fcl::collide(a, b, q->request, q->result) == 0) return false;
  ++q->hits;
  q->hit_obstacles.push_back(obstacle);
  return !q->collect_all;  // true stops the broadphase: early exit
}

}  // namespace

struct FclState {
  explicit FclState(const CollisionWorld& world) : layout(world) {
    for (std::size_t o = 0; o < world.obstacles.size(); ++o) {
      const CollisionObject& ob = world.obstacles[o];
      auto obj = std::make_unique<fcl::CollisionObjectd>(makeGeometry(ob.shape), ob.pose);
      obj->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(o + 1)));
      obj->computeAABB();
      env_radius.push_back(ob.shape.boundingRadius());
      env_raw.push_back(obj.get());
      env.push_back(std::move(obj));
    }
    manager.registerObjects(env_raw);
    manager.setup();
    for (const RobotBody& b : layout.bodies) {
      robot.push_back(std::make_unique<fcl::CollisionObjectd>(makeGeometry(b.shape)));
      robot.back()->setUserData(nullptr);  // FCL leaves it uninitialised
      robot_radius.push_back(b.shape.boundingRadius());
    }
  }

  void update(const CollisionWorld& world, const Eigen::VectorXd& state) {
    world.robot->forwardKinematics(state, link_poses);
    for (int b : layout.moving) {
      robot[b]->setTransform(layout.bodyPose(world.robot_base, link_poses, b));
      robot[b]->computeAABB();
    }
    // Static bodies only meet moving ones in self pairs; place them once per query too.
    for (std::size_t b = 0; b < layout.bodies.size(); ++b) {
      if (!layout.bodies[b].is_static) continue;
      robot[b]->setTransform(layout.bodyPose(world.robot_base, link_poses, static_cast<int>(b)));
      robot[b]->computeAABB();
    }
  }

  bool selfPairCollides(int i, int j, fcl::CollisionResultd& result) const {
    if (!robot[i]->getAABB().overlap(robot[j]->getAABB())) return false;
    if (spheresApart(robot[i].get(), robot_radius[i], robot[j].get(), robot_radius[j]))
      return false;
    result.clear();
    return fcl::collide(robot[i].get(), robot[j].get(), fcl::CollisionRequestd(), result) > 0;
  }

  EnvQuery envQuery(int b, bool collect_all) const {
    EnvQuery q;
    q.allowed = &layout.env_allowed[b];
    q.obstacle_radius = &env_radius;
    q.body_radius = robot_radius[b];
    q.collect_all = collect_all;
    return q;
  }

  CollisionLayout layout;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> env;
  std::vector<fcl::CollisionObjectd*> env_raw;
  std::vector<double> env_radius;
  std::vector<double> robot_radius;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> robot;
  std::vector<Eigen::Isometry3d> link_poses;
};

}  // namespace detail

FclCollisionChecker::FclCollisionChecker(const CollisionWorld& world)
    : world_(world), state_(std::make_unique<detail::FclState>(world_)) {}

FclCollisionChecker::~FclCollisionChecker() = default;

std::unique_ptr<CollisionChecker> FclCollisionChecker::clone() const {
  return std::make_unique<FclCollisionChecker>(world_);
}

bool FclCollisionChecker::isValid(const Eigen::VectorXd& state) {
  ++checks_;
  detail::FclState& s = *state_;
  s.update(world_, state);
  if (!s.env.empty()) {
    detail::EnvQuery q = s.envQuery(0, false);
    for (int b : s.layout.moving) {
      q.allowed = &s.layout.env_allowed[b];
      q.body_radius = s.robot_radius[b];
      s.manager.collide(s.robot[b].get(), &q, detail::envCallback);
      if (q.hits > 0) return false;
    }
  }
  fcl::CollisionResultd result;
  for (const auto& [i, j] : s.layout.self_pairs)
    if (s.selfPairCollides(i, j, result)) return false;
  return true;
}

std::vector<std::pair<std::string, std::string>> FclCollisionChecker::collidingPairs(
    const Eigen::VectorXd& state) {
  detail::FclState& s = *state_;
  s.update(world_, state);
  std::vector<std::pair<std::string, std::string>> out;
  for (int b : s.layout.moving) {
    if (s.env.empty()) break;
    detail::EnvQuery q = s.envQuery(b, true);
    s.manager.collide(s.robot[b].get(), &q, detail::envCallback);
    for (int o : q.hit_obstacles)
      out.emplace_back(s.layout.bodies[b].name, world_.obstacles[o].name);
  }
  fcl::CollisionResultd result;
  for (const auto& [i, j] : s.layout.self_pairs)
    if (s.selfPairCollides(i, j, result))
      out.emplace_back(s.layout.bodies[i].name, s.layout.bodies[j].name);
  return out;
}

std::optional<double> FclCollisionChecker::distance(const Eigen::VectorXd& state) {
  detail::FclState& s = *state_;
  s.update(world_, state);
  double best = std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  auto measure = [&](fcl::CollisionObjectd* a, fcl::CollisionObjectd* b) {
    result.clear();
    fcl::distance(a, b, request, result);
    best = std::min(best, result.min_distance);
  };
  for (int b : s.layout.moving)
    for (std::size_t o = 0; o < s.env.size(); ++o)
      if (!s.layout.env_allowed[b][o]) measure(s.robot[b].get(), s.env[o].get());
  for (const auto& [i, j] : s.layout.self_pairs) measure(s.robot[i].get(), s.robot[j].get());
  return best < 0.0 ? 0.0 : best;  // FCL reports -1 or a penetration for colliding pairs
}

}  // namespace tamp::geometry

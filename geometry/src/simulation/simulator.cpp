#include "tamp/geometry/simulation/simulator.h"

#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {
namespace detail {
namespace {

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return btTransform(btQuaternion(static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()),
                                  static_cast<btScalar>(q.z()), static_cast<btScalar>(q.w())),
                     btVector3(static_cast<btScalar>(t.translation().x()),
                               static_cast<btScalar>(t.translation().y()),
                               static_cast<btScalar>(t.translation().z())));
}

Eigen::Isometry3d toEigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z());
  return out;
}

std::unique_ptr<btCollisionShape> makeShape(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return std::make_unique<btBoxShape>(btVector3(static_cast<btScalar>(0.5 * s.box_size.x()),
                                                    static_cast<btScalar>(0.5 * s.box_size.y()),
                                                    static_cast<btScalar>(0.5 * s.box_size.z())));
    case ShapeType::Cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(static_cast<btScalar>(s.radius),
                                                          static_cast<btScalar>(s.radius),
                                                          static_cast<btScalar>(0.5 * s.length)));
    case ShapeType::Sphere:
      return std::make_unique<btSphereShape>(static_cast<btScalar>(s.radius));
    case ShapeType::Capsule:
      return std::make_unique<btCapsuleShapeZ>(static_cast<btScalar>(s.radius),
                                               static_cast<btScalar>(s.length));
  }
  return nullptr;
}

double volume(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return s.box_size.prod();
    case ShapeType::Cylinder:
      return M_PI * s.radius * s.radius * s.length;
    case ShapeType::Sphere:
      return 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
    case ShapeType::Capsule:
      return M_PI * s.radius * s.radius * s.length + 4.0 / 3.0 * M_PI * std::pow(s.radius, 3);
  }
  return 0.0;
}

double ringVolume(const Shape& s, double hole) {
  return M_PI * (s.radius * s.radius - hole * hole) * s.length;
}

// How far the shape reaches below its centre at this orientation.
double lowestOffset(const Shape& s, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  const double az = std::abs(r(2, 2));  // |z component of the local z axis|
  switch (s.type) {
    case ShapeType::Box:
      return 0.5 * (std::abs(r(2, 0)) * s.box_size.x() + std::abs(r(2, 1)) * s.box_size.y() +
                    std::abs(r(2, 2)) * s.box_size.z());
    case ShapeType::Cylinder:
      return 0.5 * az * s.length + s.radius * std::sqrt(std::max(0.0, 1.0 - az * az));
    case ShapeType::Sphere:
      return s.radius;
    case ShapeType::Capsule:
      return 0.5 * az * s.length + s.radius;
  }
  return 0.0;
}

}  // namespace

struct SimBody {
  std::vector<std::unique_ptr<btCollisionShape>> parts;  // of a compound shape (a ring)
  std::unique_ptr<btCollisionShape> shape;
  std::unique_ptr<btDefaultMotionState> motion;
  std::unique_ptr<btRigidBody> body;
};

struct Held {
  std::string object;
  int link = -1;
  Eigen::Isometry3d link_to_object = Eigen::Isometry3d::Identity();
};

// Bullet's perturbed multi-point contacts for the pairs of a movable body and a fixed one (what
// it stands on) alone. A perturbation turns a shape by up to 22.5 degrees about its centre and
// keeps the depth it finds there: between a body and one passing within the contact threshold
// (2 cm) it reports a penetration where they are millimetres apart (a held cylinder passing
// 3 mm from a stored one's rim knocked it over; an arm backing off 5 mm from two cylinders
// tipped them).
struct RestingContacts : btConvexConvexAlgorithm::CreateFunc {
  explicit RestingContacts(btConvexPenetrationDepthSolver* pd) : CreateFunc(pd) {}
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                 const btCollisionObjectWrapper* a,
                                                 const btCollisionObjectWrapper* b) override {
    const auto fixed = [](const btCollisionObjectWrapper* w) {
      const btCollisionObject* o = w->getCollisionObject();
      return o->isStaticObject() && !o->isKinematicObject();
    };
    const bool resting = fixed(a) || fixed(b);
    void* mem = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(btConvexConvexAlgorithm));
    return new (mem) btConvexConvexAlgorithm(ci.m_manifold, ci, a, b, m_pdSolver, resting ? 3 : 0,
                                             resting ? 2 : 3);
  }
};

struct SimWorld {
  SimWorld()
      : dispatcher(&configuration), world(&dispatcher, &broadphase, &solver, &configuration) {
    world.setGravity(btVector3(0, 0, -9.81f));
  }
  ~SimWorld() {
    for (auto* list : {&fixed, &movable, &links})
      for (SimBody& b : *list) world.removeRigidBody(b.body.get());
  }

  SimBody make(const Shape& shape, const Eigen::Isometry3d& pose, double mass) {
    SimBody b;
    b.shape = makeShape(shape);
    b.motion = std::make_unique<btDefaultMotionState>(toBullet(pose));
    btVector3 inertia(0, 0, 0);
    if (mass > 0) b.shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass), b.motion.get(),
                                                  b.shape.get(), inertia);
    b.body = std::make_unique<btRigidBody>(info);
    return b;
  }

  // A ring of `segments` boxes around a hole of radius `hole`, as tall as the cylinder `shape`.
  SimBody makeRing(const Shape& shape, double hole, int segments, const Eigen::Isometry3d& pose,
                   double mass) {
    SimBody b;
    auto compound = std::make_unique<btCompoundShape>();
    const double width = shape.radius - hole, middle = 0.5 * (shape.radius + hole);
    const double length = 2.0 * shape.radius * std::tan(M_PI / segments);
    for (int i = 0; i < segments; ++i) {
      b.parts.push_back(std::make_unique<btBoxShape>(
          btVector3(static_cast<btScalar>(0.5 * width), static_cast<btScalar>(0.5 * length),
                    static_cast<btScalar>(0.5 * shape.length))));
      const double angle = 2.0 * M_PI * i / segments;
      btTransform local(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(angle)),
                        btVector3(static_cast<btScalar>(middle * std::cos(angle)),
                                  static_cast<btScalar>(middle * std::sin(angle)), 0));
      compound->addChildShape(local, b.parts.back().get());
    }
    b.shape = std::move(compound);
    b.motion = std::make_unique<btDefaultMotionState>(toBullet(pose));
    btVector3 inertia(0, 0, 0);
    b.shape->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass), b.motion.get(),
                                                  b.shape.get(), inertia);
    b.body = std::make_unique<btRigidBody>(info);
    return b;
  }

  void makeKinematic(btRigidBody& body) {
    world.removeRigidBody(&body);
    body.setMassProps(0, btVector3(0, 0, 0));
    body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body.setActivationState(DISABLE_DEACTIVATION);
    body.setLinearVelocity(btVector3(0, 0, 0));
    body.setAngularVelocity(btVector3(0, 0, 0));
    world.addRigidBody(&body);
  }

  void makeDynamic(btRigidBody& body, double mass) {
    world.removeRigidBody(&body);
    btVector3 inertia(0, 0, 0);
    body.getCollisionShape()->calculateLocalInertia(static_cast<btScalar>(mass), inertia);
    body.setMassProps(static_cast<btScalar>(mass), inertia);
    body.setCollisionFlags(body.getCollisionFlags() & ~btCollisionObject::CF_KINEMATIC_OBJECT);
    body.forceActivationState(ACTIVE_TAG);
    body.setDeactivationTime(0);
    body.setLinearVelocity(btVector3(0, 0, 0));
    body.setAngularVelocity(btVector3(0, 0, 0));
    body.updateInertiaTensor();
    world.addRigidBody(&body);
  }

  btDefaultCollisionConfiguration configuration;
  std::unique_ptr<RestingContacts> resting_contacts;  // steady contacts only
  btCollisionDispatcher dispatcher;
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world;
  std::vector<SimBody> fixed;    // scene fixed bodies, then the floor
  std::vector<SimBody> movable;  // scene order
  std::vector<double> masses;
  std::vector<SimBody> links;  // one kinematic body per robot link collision shape
  std::vector<std::pair<int, Eigen::Isometry3d>> link_shapes;  // (link, origin) per links entry
  std::map<std::string, Held> held;                            // by agent
  std::vector<Eigen::Isometry3d> link_poses;
  double floor_z = 0.0;
};

}  // namespace detail

Simulator::Simulator(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& robot_base,
                     const Scene& scene, const Eigen::VectorXd& robot_state,
                     SimulatorOptions options)
    : robot_(std::move(robot)),
      robot_base_(robot_base),
      scene_(scene),
      robot_state_(robot_state),
      options_(options),
      world_(std::make_unique<detail::SimWorld>()) {
  detail::SimWorld& w = *world_;
  if (options_.steady_contacts) {
    // Bullet's defaults let objects that nothing touches creep: at rest (slip under 0.35 mm/s)
    // it solves friction along one tangent only, the other left frictionless; its fixed
    // constraint order leaves a residual that pushes a resting body the same way every step.
    // Coulomb friction acts in the whole contact plane; a random order (the solver's own seeded
    // generator: deterministic) removes the bias; a gentler penetration recovery (Bullet: 0.2)
    // adds less momentum to a body rocking on the few contact points it starts with.
    btContactSolverInfo& solver = w.world.getSolverInfo();
    solver.m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_RANDMIZE_ORDER;
    solver.m_erp2 = 0.05f;
    // A cylinder landing on a box touches it at one GJK point on its rim: the impulse there,
    // with friction in both directions, tips and spins it (a target released 3 mm above its
    // table spun 0.4 rad and leant on the open fingers, which knocked it off on their way
    // home). A manifold of fewer than two points between a movable body and a fixed one is
    // completed by perturbed contacts (RestingContacts), for every pair of convex shapes that
    // Bullet's general convex algorithm handles.
    btCollisionAlgorithmCreateFunc* convex = w.configuration.getCollisionAlgorithmCreateFunc(
        CONVEX_HULL_SHAPE_PROXYTYPE, CONVEX_HULL_SHAPE_PROXYTYPE);
    w.resting_contacts = std::make_unique<detail::RestingContacts>(
        static_cast<btConvexConvexAlgorithm::CreateFunc*>(convex)->m_pdSolver);
    for (int i = 0; i < CONCAVE_SHAPES_START_HERE; ++i)
      for (int j = 0; j < CONCAVE_SHAPES_START_HERE; ++j)
        if (w.configuration.getCollisionAlgorithmCreateFunc(i, j) == convex)
          w.dispatcher.registerCollisionCreateFunc(i, j, w.resting_contacts.get());
  }
  double lowest = 0.0;
  for (const Body& b : scene_.fixed) {
    w.fixed.push_back(w.make(b.shape, b.pose, 0.0));
    w.fixed.back().body->setFriction(static_cast<btScalar>(options_.friction));
    w.world.addRigidBody(w.fixed.back().body.get());
    lowest = std::min(lowest, b.pose.translation().z() - b.shape.halfHeight());
  }
  for (const Body& b : scene_.movable)
    lowest = std::min(lowest, b.pose.translation().z() - b.shape.halfHeight());
  // The floor: 1 m thick box whose top is just under everything (a fallen object lands on it).
  w.floor_z = lowest - 0.01;
  Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
  floor.translation() = Eigen::Vector3d(0, 0, w.floor_z - 0.5);
  w.fixed.push_back(w.make(Shape::box(100, 100, 1.0), floor, 0.0));
  w.fixed.back().body->setFriction(static_cast<btScalar>(options_.friction));
  w.world.addRigidBody(w.fixed.back().body.get());
  for (const Body& b : scene_.movable) {
    const auto hole = options_.ring_holes.find(b.kind);
    const bool ring = hole != options_.ring_holes.end() && b.shape.type == ShapeType::Cylinder;
    const double mass = options_.density * (ring ? detail::ringVolume(b.shape, hole->second)
                                                 : detail::volume(b.shape));
    w.masses.push_back(mass);
    w.movable.push_back(
        ring ? w.makeRing(b.shape, hole->second, options_.ring_segments, b.pose, mass)
             : w.make(b.shape, b.pose, mass));
    btRigidBody& body = *w.movable.back().body;
    body.setFriction(static_cast<btScalar>(options_.friction));
    if (b.shape.type == ShapeType::Cylinder) {
      body.setRollingFriction(static_cast<btScalar>(options_.rolling_friction));
      body.setSpinningFriction(static_cast<btScalar>(options_.rolling_friction));
      // A cylinder rolls about its own axis only (local z, rings too): isotropic rolling
      // friction also acts on an upright one's tipping axes and, solved after the friction,
      // drives a steady slip. A toppled one still stops rolling.
      if (options_.steady_contacts)
        body.setAnisotropicFriction(btVector3(0, 0, 1),
                                    btCollisionObject::CF_ANISOTROPIC_ROLLING_FRICTION);
    }
    w.world.addRigidBody(&body);
  }
  robot_->forwardKinematics(robot_state_, w.link_poses);
  for (std::size_t l = 0; l < robot_->links().size(); ++l) {
    for (const LinkCollision& c : robot_->links()[l].collisions) {
      w.links.push_back(w.make(c.shape, robot_base_ * w.link_poses[l] * c.origin, 0.0));
      w.link_shapes.emplace_back(static_cast<int>(l), c.origin);
      btRigidBody& body = *w.links.back().body;
      body.setFriction(static_cast<btScalar>(options_.friction));
      body.setCollisionFlags(body.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
      body.setActivationState(DISABLE_DEACTIVATION);
      w.world.addRigidBody(&body);
    }
  }
}

Simulator::~Simulator() = default;

void Simulator::placeRobot(const Eigen::VectorXd& state) {
  detail::SimWorld& w = *world_;
  robot_state_ = state;
  robot_->forwardKinematics(state, w.link_poses);
  for (std::size_t i = 0; i < w.links.size(); ++i) {
    const auto& [link, origin] = w.link_shapes[i];
    w.links[i].motion->setWorldTransform(
        detail::toBullet(robot_base_ * w.link_poses[link] * origin));
  }
  for (const auto& [agent, h] : w.held) {
    for (std::size_t m = 0; m < scene_.movable.size(); ++m) {
      if (scene_.movable[m].name != h.object) continue;
      w.movable[m].motion->setWorldTransform(
          detail::toBullet(robot_base_ * w.link_poses[h.link] * h.link_to_object));
    }
  }
}

void Simulator::stepOnce() {
  // maxSubSteps = 0: exactly one step of time_step (no interpolation, no accumulated time).
  world_->world.stepSimulation(static_cast<btScalar>(options_.time_step), 0);
  ++steps_;
}

void Simulator::step(int steps) {
  for (int i = 0; i < steps; ++i) stepOnce();
}

void Simulator::executePath(const std::vector<Eigen::VectorXd>& path, double speed_scale) {
  if (!(speed_scale > 0.0))
    throw GeometryError("Simulator::executePath: speed_scale must be positive, got " +
                        std::to_string(speed_scale));
  for (const Eigen::VectorXd& q : path)
    if (q.size() != robot_->variableCount())
      throw GeometryError("Simulator::executePath: a state has " + std::to_string(q.size()) +
                          " values, expected " + std::to_string(robot_->variableCount()));
  const double per_step = options_.joint_speed * speed_scale * options_.time_step;
  Eigen::VectorXd from = robot_state_;
  for (const Eigen::VectorXd& to : path) {
    const double delta = (to - from).cwiseAbs().maxCoeff();
    const int n = std::max(1, static_cast<int>(std::ceil(delta / per_step)));
    for (int i = 1; i <= n; ++i) {
      placeRobot(from + (to - from) * (static_cast<double>(i) / n));
      stepOnce();
    }
    from = to;
    if (waypoint_observer_) waypoint_observer_(*this);
  }
}

namespace {

// Whether the agent's tool frame is within `tolerance` of `axis_distance` from movable object m's
// axis and inside its height; then the grasp that holds it there.
std::optional<detail::Held> graspIfInReach(const detail::SimWorld& w, const RobotModel& robot,
                                           const Eigen::Isometry3d& robot_base, const Agent& agent,
                                           const Body& object, std::size_t m, double tolerance,
                                           double axis_distance) {
  const int tool =
      agent.spec.gripper ? *robot.linkIndex(agent.spec.gripper->tool_link) : agent.tip_link;
  const Eigen::Isometry3d tool_pose = robot_base * w.link_poses[tool];
  btTransform t;
  w.movable[m].motion->getWorldTransform(t);
  const Eigen::Isometry3d pose = detail::toEigen(t);
  const Eigen::Vector3d local = pose.inverse() * tool_pose.translation();
  if (std::abs(std::hypot(local.x(), local.y()) - axis_distance) > tolerance ||
      std::abs(local.z()) > object.shape.halfHeight())
    return std::nullopt;
  return detail::Held{object.name, tool, tool_pose.inverse() * pose};
}

}  // namespace

bool Simulator::grasp(const std::string& agent_name, const std::string& object,
                      double axis_distance) {
  const Agent& agent = robot_->agent(agent_name);
  detail::SimWorld& w = *world_;
  if (w.held.count(agent_name)) return false;
  for (std::size_t m = 0; m < scene_.movable.size(); ++m) {
    if (scene_.movable[m].name != object) continue;
    for (const auto& [a, h] : w.held)
      if (h.object == object) return false;  // the other arm has it
    auto held = graspIfInReach(w, *robot_, robot_base_, agent, scene_.movable[m], m,
                               options_.grasp_tolerance, axis_distance);
    if (!held) return false;
    w.makeKinematic(*w.movable[m].body);
    w.held[agent_name] = std::move(*held);
    return true;
  }
  throw GeometryError("Simulator::grasp: no movable object named '" + object + "'");
}

bool Simulator::handOver(const std::string& giver, const std::string& taker, double axis_distance) {
  detail::SimWorld& w = *world_;
  auto it = w.held.find(giver);
  if (it == w.held.end() || w.held.count(taker) || giver == taker) return false;
  const Agent& agent = robot_->agent(taker);
  for (std::size_t m = 0; m < scene_.movable.size(); ++m) {
    if (scene_.movable[m].name != it->second.object) continue;
    auto held = graspIfInReach(w, *robot_, robot_base_, agent, scene_.movable[m], m,
                               options_.grasp_tolerance, axis_distance);
    if (!held) return false;
    w.held[taker] = std::move(*held);
    w.held.erase(it);
    return true;
  }
  return false;
}

bool Simulator::release(const std::string& agent_name) {
  detail::SimWorld& w = *world_;
  auto it = w.held.find(agent_name);
  if (it == w.held.end()) return false;
  for (std::size_t m = 0; m < scene_.movable.size(); ++m)
    if (scene_.movable[m].name == it->second.object) w.makeDynamic(*w.movable[m].body, w.masses[m]);
  w.held.erase(it);
  settle();
  return true;
}

int Simulator::settle() {
  detail::SimWorld& w = *world_;
  for (int i = 0; i < options_.max_settle_steps; ++i) {
    bool resting = true;
    for (std::size_t m = 0; m < w.movable.size() && resting; ++m) {
      const btRigidBody& b = *w.movable[m].body;
      if (b.isStaticOrKinematicObject()) continue;
      resting = b.getLinearVelocity().length() < 1e-3f && b.getAngularVelocity().length() < 1e-2f;
    }
    if (resting && i > 0) return i;
    stepOnce();
  }
  return options_.max_settle_steps;
}

std::optional<std::string> Simulator::held(const std::string& agent) const {
  auto it = world_->held.find(agent);
  if (it == world_->held.end()) return std::nullopt;
  return it->second.object;
}

std::vector<ObjectState> Simulator::objectStates() const {
  const detail::SimWorld& w = *world_;
  std::vector<ObjectState> out;
  for (std::size_t m = 0; m < scene_.movable.size(); ++m) {
    ObjectState s;
    s.name = scene_.movable[m].name;
    btTransform t;
    w.movable[m].motion->getWorldTransform(t);
    s.pose = detail::toEigen(t);
    s.location = ObjectLocation::Fallen;
    for (const auto& [agent, h] : w.held)
      if (h.object == s.name) {
        s.location = ObjectLocation::InGripper;
        s.support = agent;
      }
    if (s.location != ObjectLocation::InGripper) {
      // On a fixed body: its lowest point within fallen_margin of the body's top, above it.
      const double bottom =
          s.pose.translation().z() - detail::lowestOffset(scene_.movable[m].shape, s.pose);
      for (const Body& f : scene_.fixed) {
        const Eigen::Vector3d local = f.pose.inverse() * s.pose.translation();
        const Eigen::Vector3d half =
            0.5 * (f.shape.type == ShapeType::Box
                       ? f.shape.box_size
                       : Eigen::Vector3d(2 * f.shape.radius, 2 * f.shape.radius,
                                         2 * f.shape.halfHeight()));
        const double top = f.pose.translation().z() + half.z();
        const bool above = std::abs(local.x()) <= half.x() && std::abs(local.y()) <= half.y();
        if (above && bottom >= top - options_.fallen_margin) {
          s.location = ObjectLocation::OnFixedBody;
          s.support = f.name;
        }
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

Scene Simulator::scene() const {
  Scene s = scene_;
  const std::vector<ObjectState> states = objectStates();
  for (std::size_t m = 0; m < s.movable.size(); ++m) s.movable[m].pose = states[m].pose;
  return s;
}

}  // namespace tamp::geometry

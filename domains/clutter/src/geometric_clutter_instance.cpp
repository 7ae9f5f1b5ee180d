#include "tamp/domains/clutter/geometric_clutter_instance.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <unordered_map>

#include "tamp/common/data_dir.h"
#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/arm_obstruction.h"
#include "tamp/geometry/planning/obstacle_identification.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/scene/scene_json.h"
#include "tamp/geometry/scene/table_scene_generator.h"
#include "tamp/geometry/skills/store.h"

namespace tamp::domains::clutter {

namespace tg = tamp::geometry;

std::string defaultRobotsDir() {
  return common::domainsDir() + "/robots";
}

tg::PlanningContext startContext(const GeometricClutterScene& scene) {
  return tg::PlanningContext::of(scene.robot, scene.robot_base, scene.scene, scene.robot_state);
}

tg::SeedStream clutterSeeds(std::uint64_t base) {
  // base * multiplier + offset + n: n counts the stream owner's OMPL queries (next), or is the
  // caller's key (at). The *-query streams and grasp-ik are the motion planner's, the rest the
  // world's.
  return tg::SeedStream(base, {{"retreat", {1000003u, 99991u}},
                               {"place", {1000003u, 55711u}},
                               {"push", {1000003u, 33331u}},
                               {"hand-over", {1000003u, 44449u}},
                               {"hand-over-ik", {17u, 0u}},         // the taker's grasps and IK
                               {"lift-clear", {1000003u, 22229u}},  // a rise's IK, when needed
                               {"retreat-ik", {1u, 0u}},            // the back-off's IK
                               {"place-spots", {31u, 0u}},          // per execution
                               {"push-candidates", {7933u, 0u}},    // per caller's salt
                               {"blocking", {131u, 0u}},            // per object
                               {"grasp-query", {1000003u, 7777u}},
                               {"store-query", {1000003u, 6661u}},
                               {"store-ik", {7927u, 0u}},  // a store query's release IK
                               {"push-query", {1000003u, 8888u}},
                               {"grasp-ik", {7919u, 0u}}});  // grasps and IK of a query
}

tg::GraspOptions executionGrasp(tg::GraspOptions grasp) {
  grasp.angle_count = 2 * grasp.angle_count - 1;
  return grasp;
}

namespace {

// The arm base (mount) in the table plane, world frame.
Eigen::Vector2d armBaseXy(const tg::PlanningContext& context, Arm arm) {
  return context.chainBase(context.agent(toString(arm))).translation().head<2>();
}

// Too large to grasp: no side grasp in the angle range fits the gripper's opening, whatever
// the arm's reach (IK is not asked: a large object is one no arm could close on).
bool tooLarge(const tg::PlanningContext& context, const tg::Body& body, tg::GraspOptions grasp) {
  grasp.require_ik = false;
  std::mt19937_64 rng(1);
  return tg::sideGrasps(context, body, context.agent("left_arm"), rng, grasp).empty();
}

// Whether `arm` has a side grasp of `body` whose grasp and pre-grasp IK solutions are clear in
// `context` (the gripper open), `checker` being `context`'s.
bool graspableThere(const tg::PlanningContext& context, const tg::Body& body, Arm arm,
                    const tg::GraspOptions& grasp, tg::CollisionChecker& checker,
                    std::mt19937_64& rng) {
  const tg::Agent& agent = context.agent(toString(arm));
  tg::PlanningContext open = context;
  open.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open.state);
  for (const tg::Grasp& gr : tg::sideGrasps(open, body, agent, rng, grasp, &checker)) {
    const auto pre = tg::solveIkAt(open, agent, gr.pre_grasp, gr.joints, rng);
    if (pre && checker.isValid(tg::withJoints(agent, open.state, *pre))) return true;
  }
  return false;
}

// The storage area's slots (store.h's arcSlots about the right arm's mount, 10 cm apart, 3.5 cm
// inside the area: room for the largest graspable footprint), those where the right arm has a
// clear side grasp of a cylinder about as wide as the gripper takes (1.8 cm radius) standing
// alone there: a slot the arm cannot put an object into is no slot.
std::vector<Eigen::Vector2d> storageSlots(const GeometricClutterScene& g) {
  constexpr double kPitch = 0.10, kMargin = 0.035, kProbeRadius = 0.018, kProbeHeight = 0.22;
  tg::PlanningContext fixed_only = startContext(g);
  fixed_only.scene.movable.clear();
  const Eigen::Vector2d mount = armBaseXy(fixed_only, Arm::kRight);
  std::vector<double> radii;
  for (double r = 1.05; r > 0.3; r -= 0.09) radii.push_back(r);
  auto checker = fixed_only.checker();
  const tg::GraspOptions grasp = executionGrasp(g.grasp);
  std::vector<Eigen::Vector2d> slots;
  std::mt19937_64 rng(17);  // the IK's: a scene's slots are a function of the scene
  for (const Eigen::Vector2d& at : tg::arcSlots(mount, radii, kPitch, g.storage, kMargin)) {
    tg::Body probe;
    probe.name = "storage_probe";
    probe.shape = tg::Shape::cylinder(kProbeRadius, kProbeHeight);
    probe.pose = Eigen::Isometry3d::Identity();
    probe.pose.translation() =
        Eigen::Vector3d(at.x(), at.y(), g.storage.pose.translation().z() + 0.5 * kProbeHeight);
    if (graspableThere(fixed_only, probe, Arm::kRight, grasp, *checker, rng)) slots.push_back(at);
  }
  return slots;
}

}  // namespace

std::vector<std::string> geometricBlockers(const tg::PlanningContext& context,
                                           const std::string& object, Arm arm,
                                           const tg::GraspOptions& grasp, std::mt19937_64& rng,
                                           bool nearer_only) {
  const tg::Scene& scene = context.scene;
  const tg::Body* body = scene.findBody(object);
  if (!body) throw std::invalid_argument("clutter: no object named '" + object + "'");
  const tg::Agent& agent = context.agent(toString(arm));
  const Eigen::Vector2d base = armBaseXy(context, arm);
  const double distance = (body->pose.translation().head<2>() - base).norm();
  const tg::ObstacleIdentification planar =
      tg::identifyObstacles(context, agent, object, rng, grasp);
  const tg::ArmObstruction arm_way = tg::identifyArmObstruction(context, agent, object, rng, grasp);
  std::vector<std::string> out;
  for (const tg::Body& b : scene.movable) {  // scene order, each once
    if (b.name == object) continue;
    const bool listed = std::count(planar.obstacles.begin(), planar.obstacles.end(), b.name) > 0 ||
                        std::count(arm_way.obstacles.begin(), arm_way.obstacles.end(), b.name) > 0;
    if (listed && (!nearer_only || (b.pose.translation().head<2>() - base).norm() < distance))
      out.push_back(b.name);
  }
  return out;
}

ClutterInstance clutterInstanceFromScene(const tg::PlanningContext& context,
                                         const std::string& target, const tg::GraspOptions& grasp,
                                         std::uint64_t seed) {
  const tg::Scene& scene = context.scene;
  ClutterInstance inst;
  inst.seed = seed;
  const Eigen::Vector2d arm_xy[2] = {armBaseXy(context, Arm::kLeft),
                                     armBaseXy(context, Arm::kRight)};
  bool found_target = false;
  std::unordered_map<std::string, ObjectId> index;
  for (const tg::Body& b : scene.movable) {
    ClutterObject o;
    o.name = b.name;
    const Eigen::Vector2d p = b.pose.translation().head<2>();
    // The instance's table frame: x to the robot's right, y away from it (world: x forward, y
    // left).
    o.x = -p.y();
    o.y = p.x();
    o.radius = tg::footprintRadius(b);
    o.box = b.shape.type == tg::ShapeType::Box;
    o.large = tooLarge(context, b, grasp);
    const double dl = (p - arm_xy[0]).norm(), dr = (p - arm_xy[1]).norm();
    o.closest_arm = dl <= dr ? Arm::kLeft : Arm::kRight;
    o.distance_to_arm = std::min(dl, dr);
    if (b.name == target) {
      inst.target = static_cast<ObjectId>(inst.objects.size());
      found_target = true;
    }
    index[b.name] = static_cast<ObjectId>(inst.objects.size());
    inst.objects.push_back(o);
  }
  if (!found_target)
    throw std::invalid_argument("clutter: target '" + target + "' is not a movable object");

  // Blocking relation: the blocking test per object for its closest arm (acyclic; header).
  inst.blockers.resize(inst.objects.size());
  std::mt19937_64 rng(seed);
  for (ObjectId o = 0; o < inst.objects.size(); ++o) {
    const ClutterObject& obj = inst.objects[o];
    for (const std::string& name :
         geometricBlockers(context, obj.name, obj.closest_arm, grasp, rng))
      inst.blockers[o].push_back(index.at(name));
    std::sort(inst.blockers[o].begin(), inst.blockers[o].end(), [&](ObjectId a, ObjectId b) {
      auto d = [&](ObjectId k) {
        return std::hypot(inst.objects[k].x - obj.x, inst.objects[k].y - obj.y);
      };
      return d(a) < d(b);
    });
  }
  // The instance's table: the bounding box of the table top (for reports only).
  if (const tg::Region* top = scene.findRegion("table_top")) {
    inst.table_width = top->size.y();
    inst.table_depth = top->size.x();
  }
  return inst;
}

namespace {

// The grasps 5.2.1 discretises, from the options.
tg::GraspOptions graspOf(const GeometricClutterOptions& options) {
  tg::GraspOptions grasp;
  grasp.angle_count = options.grasp_angles;
  grasp.min_angle = -options.max_grasp_angle;
  grasp.max_angle = options.max_grasp_angle;
  grasp.clearance = 0.02;
  grasp.square_to_box_faces = true;
  return grasp;
}

}  // namespace

GeometricClutterScene loadGeometricClutterScene(const std::string& path, std::uint64_t seed,
                                                const std::string& robots_dir) {
  tg::SceneFile file = tg::loadSceneFile(path);
  auto fail = [&](const std::string& field, const std::string& what) {
    throw tg::GeometryError(path + ": " + field + ": " + what);
  };
  if (!file.robot)
    fail("robot", "missing (required field: {\"model\": \"baxter\", \"pose\": ...})");
  if (file.robot->model != "baxter")
    fail("robot.model",
         "expected baxter (the clutter domain's dual-arm robot), got '" + file.robot->model + "'");
  GeometricClutterScene g;
  g.robot = tg::loadRobot("baxter", robots_dir.empty() ? defaultRobotsDir() : robots_dir);
  g.robot_base = file.robot->base;
  g.robot_state = g.robot->defaultState();
  g.grasp = graspOf(GeometricClutterOptions{});
  g.scene = std::move(file.scene);
  const auto table = std::find_if(g.scene.fixed.begin(), g.scene.fixed.end(),
                                  [](const tg::Body& b) { return b.name == "table"; });
  if (table == g.scene.fixed.end()) fail("fixed", "expected a body named \"table\"");
  // The table first: the regions' surface and the world's support are looked up there.
  std::rotate(g.scene.fixed.begin(), table, table + 1);
  for (const char* name : {"table_top", "storage", "handover"})
    if (!g.scene.findRegion(name))
      fail("regions", std::string("expected a region named \"") + name + "\"");
  g.storage = *g.scene.findRegion("storage");
  g.handover = *g.scene.findRegion("handover");
  std::string target;
  for (std::size_t i = 0; i < g.scene.movable.size(); ++i)
    if (g.scene.movable[i].target) {
      if (!target.empty())
        fail("movable[" + std::to_string(i) + "].target",
             "a second target (expected exactly one, '" + target + "' is the first)");
      target = g.scene.movable[i].name;
    }
  if (target.empty()) fail("movable", "expected one object with \"target\": true");
  const tg::PlanningContext context = startContext(g);
  if (tooLarge(context, *g.scene.findBody(target), g.grasp))
    fail("movable", "the target '" + target + "' is too large for a side grasp of the gripper");
  g.instance = clutterInstanceFromScene(context, target, g.grasp, seed);
  g.storage_slots = storageSlots(g);
  if (g.storage_slots.empty())
    fail("regions",
         "the region \"storage\" has no slot where the right arm has a side grasp "
         "(expected room for a 3.5 cm footprint within the right arm's reach)");
  return g;
}

GeometricClutterScene generateGeometricClutterScene(const GeometricClutterOptions& options) {
  GeometricClutterScene g;
  g.robot =
      tg::loadRobot("baxter", options.robots_dir.empty() ? defaultRobotsDir() : options.robots_dir);
  g.robot_state = g.robot->defaultState();
  g.grasp = graspOf(options);

  // The table top at the height of Baxter's base frame. (baxter.urdf's header gives -0.155 as
  // the usual table, but the model's pedestal box reaches z = -0.062 and x = 0.42: side grasps at
  // mid-height of objects on a lower table fold the arm into it. A simplification, stated.)
  const double top = options.table_top;
  tg::TableSceneOptions t;
  t.object_count = static_cast<int>(options.objects);
  t.seed = options.seed;
  // The table is 0.36 m deep (x 0.72-1.08 m: what both shoulders reach) and 0.9 m wide. The
  // objects stand in a centred clutter area as deep as the table and `objects` x
  // area_per_object wide (GeometricClutterOptions), so every size is as dense as the next and
  // the table beside the clutter is free to push objects into; a wider area widens the table.
  t.table_size = Eigen::Vector3d(0.36, 0.9, 0.04);
  if (options.area_per_object > 0) {
    const double width = std::max(kMinClutterWidth, static_cast<double>(options.objects) *
                                                        options.area_per_object / t.table_size.x());
    t.area_size = Eigen::Vector2d(t.table_size.x(), width);
    t.table_size.y() = std::max(t.table_size.y(), width + 2 * t.border);
  }
  t.table_centre = Eigen::Vector3d(0.9, 0.0, top - 0.02);
  t.box_fraction = 0.3;
  // Cylinders and boxes of 2.4-4.2 cm: those wider than the 5.8 cm gripper opening minus 2 cm
  // of grasp clearance (radius above ~1.9 cm; GeometricClutterOptions) cannot be grasped, only
  // pushed. With less clearance the open fingers graze the object on the approach and knock it.
  t.min_radius = 0.012;
  t.max_radius = 0.021;
  t.clearance = 0.015;
  // Tall enough that a horizontal side grasp at mid-height keeps Baxter's 6 cm-radius forearm
  // above the table.
  t.min_height = 0.18;
  t.max_height = 0.26;
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const tg::Agent& agent = g.robot->agent(toString(arm));
    t.reach.push_back(
        {(g.robot_base * g.robot->linkPose(g.robot_state, agent.base_link)).translation(), 0.95});
  }
  // A dense area does not take every count (random placement jams): as the symbolic world
  // does, the table and its clutter area grow 5% (wider, the reach spheres still bound
  // where objects stand) until they fit, so the paper's 64 objects have a scene.
  for (int growth = 0;; ++growth) {
    try {
      g.scene = tg::generateTableScene(t);
      break;
    } catch (const tg::GeometryError&) {
      if (growth == 20) throw;
      if (options.area_per_object > 0) {
        t.area_size.y() *= 1.05;
        t.table_size.y() = std::max(t.table_size.y(), t.area_size.y() + 2 * t.border);
      } else {
        t.table_size.y() *= 1.05;
      }
    }
  }

  // Hand-over spot: a strip of table nearer the robot than any generated object, on the
  // midline, which both arms reach. The objects were generated on the far part; the table body
  // and its region are extended towards the robot to hold the spot. (A stand in front of the
  // table was in the way of every side grasp.)
  tg::Body& table = g.scene.fixed.front();
  const double far_edge = t.table_centre.x() + 0.5 * t.table_size.x();
  const double near_edge = t.table_centre.x() - 0.5 * t.table_size.x() - 0.14;
  const double left_edge = 0.5 * t.table_size.y(), right_edge = -0.5 * t.table_size.y();
  table.shape = tg::Shape::box(far_edge - near_edge, left_edge - right_edge, t.table_size.z());
  table.pose.translation().x() = 0.5 * (far_edge + near_edge);
  table.pose.translation().y() = 0.5 * (left_edge + right_edge);
  for (tg::Region& r : g.scene.regions)
    if (r.name == "table_top") {
      r.pose.translation().head<2>() = table.pose.translation().head<2>();
      r.size = Eigen::Vector2d(far_edge - near_edge, left_edge - right_edge);
    }
  // Storage (6.1.1: close to the right arm): a stand of the table's height against its right
  // edge, from beside the robot to the table's far edge, out of the arms' way to the clutter and
  // deep enough for every store of a run (storageSlots lays it out, the stores fill it in order).
  tg::Body stand = table;
  stand.name = "storage_stand";
  constexpr double kStandNear = 0.30, kStandWidth = 0.40;
  stand.shape = tg::Shape::box(far_edge - kStandNear, kStandWidth, t.table_size.z());
  stand.pose.translation().x() = 0.5 * (far_edge + kStandNear);
  stand.pose.translation().y() = right_edge - 0.5 * kStandWidth;
  g.scene.fixed.push_back(stand);
  g.storage.name = "storage";
  g.storage.pose.translation() =
      Eigen::Vector3d(stand.pose.translation().x(), stand.pose.translation().y(), top);
  g.storage.size = Eigen::Vector2d(far_edge - kStandNear, kStandWidth);
  g.scene.regions.push_back(g.storage);
  g.handover.name = "handover";
  g.handover.pose.translation() = Eigen::Vector3d(near_edge + 0.07, 0.0, top);
  // Wide enough for a second object beside one a failed exchange left there, with the room the
  // taker's hand needs (GeometricClutterWorld::kHandOverRoom).
  g.handover.size = Eigen::Vector2d(0.08, 0.20);
  g.scene.regions.push_back(g.handover);

  // Target: a graspable object, seeded, among the farther half from the robot (as in the
  // symbolic world), so that something usually stands in the way.
  std::vector<std::size_t> order(g.scene.movable.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return g.scene.movable[a].pose.translation().x() > g.scene.movable[b].pose.translation().x();
  });
  // ... and one its closest arm can grasp once the clutter is gone: a side grasp whose IK
  // solution is clear of the table and stands (only movable objects are ignored).
  // Judged at the grid's angles alone: the grasps square to a box's faces make more boxes
  // graspable, and would draw another target (a different problem) on some seeds.
  tg::PlanningContext fixed_only = startContext(g);
  fixed_only.scene.movable.clear();
  auto fixed_checker = fixed_only.checker();
  tg::GraspOptions grid = g.grasp;
  grid.square_to_box_faces = false;
  const tg::GraspOptions exec_grasp = executionGrasp(grid);
  std::vector<std::size_t> candidates;
  for (std::size_t i : order) {
    const tg::Body& b = g.scene.movable[i];
    if (tooLarge(fixed_only, b, grid)) continue;
    const Eigen::Vector2d p = b.pose.translation().head<2>();
    const Arm arm = (p - armBaseXy(fixed_only, Arm::kLeft)).norm() <=
                            (p - armBaseXy(fixed_only, Arm::kRight)).norm()
                        ? Arm::kLeft
                        : Arm::kRight;
    std::mt19937_64 ik_rng(options.seed + i);
    const bool reachable = graspableThere(fixed_only, b, arm, exec_grasp, *fixed_checker, ik_rng);
    if (reachable) candidates.push_back(i);
  }
  if (candidates.empty())
    throw std::invalid_argument("clutter: no graspable object in the geometric scene (seed " +
                                std::to_string(options.seed) + ")");
  candidates.resize(std::max<std::size_t>(1, (candidates.size() + 1) / 2));
  std::mt19937_64 rng(options.seed ^ 0x5EEDULL);
  const std::size_t target =
      candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
  g.scene.movable[target].target = true;
  g.instance = clutterInstanceFromScene(startContext(g), g.scene.movable[target].name, g.grasp,
                                        options.seed);
  g.storage_slots = storageSlots(g);
  return g;
}

}  // namespace tamp::domains::clutter

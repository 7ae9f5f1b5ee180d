#include "tamp/domains/multi_clutter/multi_clutter_trace.h"

#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/geometry_trace.h"
#include "tamp/domains/multi_clutter/geometric_multi_clutter_world.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tamp::domains::multi_clutter {
namespace {

using clutter::kSymbolicObjectHeight;

TracePose poseAt(double x, double y, double z) {
  return {{x, y, z}, {1.0, 0.0, 0.0, 0.0}};
}

// The trace frame's x of a scene point (the table centred on x = 0).
double traceX(const MultiClutterScene& scene, double x) {
  return x - scene.table_side / 2;
}

// Robots on the near edge (y = 0) face +y; the others face -y.
double facing(const MultiClutterScene& scene, RobotId r) {
  return scene.robots[r].base.y < scene.table_side / 2 ? 1.0 : -1.0;
}

TracePose displayPose(const MultiClutterScene& scene, ObjectId o, Location l) {
  const SceneObject& obj = scene.objects[o];
  const double z = kSymbolicObjectHeight / 2;
  if (l.kind == Location::Kind::kTable) return poseAt(traceX(scene, obj.center.x), obj.center.y, z);
  const SceneRobot& robot = scene.robots[l.robot];
  const double dir = facing(scene, l.robot);
  const double slot = static_cast<double>(o % 8) * 0.1;
  const double row = static_cast<double>(o / 8) * 0.1;
  const double half = scene.table_side / 2;
  switch (l.kind) {
    case Location::Kind::kHand:
      return poseAt(traceX(scene, robot.base.x), robot.base.y + 0.1 * dir, 0.3);
    case Location::Kind::kSafeSpace:  // robot1's on the left of the table, robot2's on the right
      return poseAt(-dir * (half + 0.15 + row), robot.base.y + dir * (0.2 + slot), z);
    case Location::Kind::kRetrieved:
      return poseAt(traceX(scene, robot.base.x) + dir * (slot - 0.35), robot.base.y - dir * 0.15,
                    z);
    case Location::Kind::kTable:
      break;
  }
  return poseAt(traceX(scene, obj.center.x), obj.center.y, z);
}

std::string locationName(const MultiClutterScene& scene, Location l) {
  if (l.kind == Location::Kind::kTable) return toString(l.kind);
  return std::string(toString(l.kind)) + "_" + scene.robots[l.robot].name;
}

// Objects by role: target, blocking (in a target's blocking closure for the robot whose
// closure of it is smallest) or other.
std::vector<std::string> roles(const MultiClutterInstance& instance) {
  const MultiClutterScene& scene = instance.scene();
  std::vector<std::string> role(scene.objects.size(), "other");
  // On a copy: the instance caches the obstacles it computes, and observing a run must not
  // change what the run's own identification costs.
  const MultiClutterInstance copy = instance;
  for (ObjectId t : scene.targets) {
    std::optional<std::vector<ObjectId>> least;
    for (RobotId r = 0; r < copy.numRobots(); ++r)
      if (auto closure = copy.blockingClosure(r, t);
          closure && (!least || closure->size() < least->size()))
        least = std::move(closure);
    if (least)
      for (ObjectId o : *least) role[o] = "blocking";
  }
  for (ObjectId t : scene.targets) role[t] = "target";
  return role;
}

}  // namespace

TraceScene traceSceneOf(const MultiClutterInstance& instance) {
  const MultiClutterScene& scene = instance.scene();
  TraceScene out;
  out.world = "symbolic";
  TraceBody table;
  table.name = "table";
  table.shape.size = {scene.table_side, scene.table_side, 0.02};
  table.pose = poseAt(0.0, scene.table_side / 2, -0.01);
  table.role = "fixed";
  out.fixed.push_back(table);
  const std::vector<std::string> role = roles(instance);
  for (ObjectId o = 0; o < scene.objects.size(); ++o) {
    TraceBody body;
    body.name = scene.objects[o].name;
    body.shape.type = "cylinder";
    body.shape.radius = scene.objects[o].radius;
    body.shape.length = kSymbolicObjectHeight;
    body.pose = displayPose(scene, o, Location{});
    body.role = role[o];
    out.objects.push_back(std::move(body));
  }
  for (const SceneRobot& r : scene.robots)
    out.arm_bases.push_back({r.name, {traceX(scene, r.base.x), r.base.y}});
  return out;
}

TraceScene traceSceneOf(const MultiClutterInstance& instance,
                        const GeometricMultiClutterScene& geometric) {
  TraceScene out = domains::traceSceneOf(geometric.scene);
  out.world = "geometric";
  const std::vector<std::string> role = roles(instance);
  for (std::size_t i = 0; i < out.objects.size() && i < role.size(); ++i)
    out.objects[i].role = role[i];
  for (const SceneRobot& r : instance.scene().robots)
    out.arm_bases.push_back({r.name, {r.base.x, r.base.y}});
  return out;
}

TraceStep traceStepOf(const MultiClutterWorld& world, const Primitive& p, bool succeeded) {
  const MultiClutterState& state = world.state();
  const MultiClutterScene& scene = state.instance().scene();
  TraceStep step;
  step.kind = toString(p.kind);
  step.agent = scene.robots[p.robot].name;
  step.object = scene.objects[p.object].name;
  step.succeeded = succeeded;
  for (ObjectId o = 0; o < scene.objects.size(); ++o)
    step.after.push_back({scene.objects[o].name, locationName(scene, state.location(o)),
                          displayPose(scene, o, state.location(o))});
  if (const auto* geometric = dynamic_cast<const GeometricMultiClutterWorld*>(&world))
    useSimulatedPoses(geometric->simulator(), step.after);
  return step;
}

}  // namespace tamp::domains::multi_clutter

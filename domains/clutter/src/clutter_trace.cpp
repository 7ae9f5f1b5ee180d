#include "tamp/domains/clutter/clutter_trace.h"

#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/domains/geometry_trace.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tamp::domains::clutter {
namespace {

TracePose poseAt(double x, double y, double z) {
  return {{x, y, z}, {1.0, 0.0, 0.0, 0.0}};
}

std::vector<std::string> roles(const ClutterInstance& instance) {
  std::vector<std::string> role(instance.objects.size(), "other");
  for (ObjectId o = 0; o < instance.objects.size(); ++o)
    if (instance.objects[o].large) role[o] = "large";
  for (ObjectId o : blockingSet(instance, instance.target)) role[o] = "blocking";
  role[instance.target] = "target";
  return role;
}

TracePose symbolicPose(const ClutterObject& o) {
  return poseAt(o.x, o.y, kSymbolicObjectHeight / 2);
}

}  // namespace

TraceScene traceSceneOf(const ClutterProblem& problem) {
  TraceScene scene;
  scene.world = std::string(toString(problem.world));
  const ClutterInstance& instance = problem.instance;
  const std::vector<std::string> role = roles(instance);
  if (problem.scene) {
    const GeometricClutterScene& g = *problem.scene;
    TraceRobot robot;
    robot.name = g.robot->name();
    robot.base = tracePose(g.robot_base);
    for (int v = 0; v < g.robot->variableCount(); ++v)
      robot.variables.push_back(g.robot->variableName(v));
    robot.start.assign(g.robot_state.data(), g.robot_state.data() + g.robot_state.size());
    for (const geometry::Agent& a : g.robot->agents()) robot.agents.push_back(a.spec.name);
    scene.robots.push_back(std::move(robot));
    TraceScene bodies = domains::traceSceneOf(g.scene);
    scene.fixed = std::move(bodies.fixed);
    scene.objects = std::move(bodies.objects);
    scene.regions = std::move(bodies.regions);
    for (std::size_t i = 0; i < scene.objects.size() && i < role.size(); ++i)
      scene.objects[i].role = role[i];
    return scene;
  }
  // The symbolic table: x to the robot's right, y away from it, the top at z = 0.
  TraceBody table;
  table.name = "table";
  table.shape.size = {instance.table_width, instance.table_depth, 0.02};
  table.pose = poseAt(0.0, instance.table_depth / 2, -0.01);
  table.role = "fixed";
  scene.fixed.push_back(table);
  for (ObjectId o = 0; o < instance.objects.size(); ++o) {
    const ClutterObject& obj = instance.objects[o];
    TraceBody body;
    body.name = obj.name;
    if (obj.box) {
      body.shape.size = {2 * obj.radius, 2 * obj.radius, kSymbolicObjectHeight};
    } else {
      body.shape.type = "cylinder";
      body.shape.radius = obj.radius;
      body.shape.length = kSymbolicObjectHeight;
    }
    body.pose = symbolicPose(obj);
    body.role = role[o];
    scene.objects.push_back(std::move(body));
  }
  // The arms at the near edge, a quarter of the width from the middle (clutter_instance.cpp).
  scene.arm_bases = {{"left_arm", {-0.25 * instance.table_width, 0.0}},
                     {"right_arm", {0.25 * instance.table_width, 0.0}}};
  return scene;
}

namespace {

// Where the symbolic world's objects off the table are drawn: rows of 0.1 m slots beside the
// table (stored on the right, pushed aside on the left), held ones above their arm's base.
TracePose symbolicDisplayPose(const ClutterInstance& instance, ObjectId o, Location location) {
  const ClutterObject& obj = instance.objects[o];
  const double half_width = instance.table_width / 2;
  const double slot = static_cast<double>(o % 8) * 0.1;
  const double row = static_cast<double>(o / 8) * 0.1;
  const double z = kSymbolicObjectHeight / 2;
  switch (location) {
    case Location::kTable:
      return symbolicPose(obj);
    case Location::kStorage:
      return poseAt(half_width + 0.15 + row, 0.05 + slot, z);
    case Location::kPushedAside:
      return poseAt(-half_width - 0.15 - row, 0.05 + slot, z);
    case Location::kLeftHand:
      return poseAt(-0.25 * instance.table_width, 0.1, 0.3);
    case Location::kRightHand:
      return poseAt(0.25 * instance.table_width, 0.1, 0.3);
  }
  return symbolicPose(obj);
}

}  // namespace

TraceStep traceStepOf(const ClutterWorld& world, const Primitive& p, bool succeeded) {
  const ClutterInstance& instance = world.state().instance();
  TraceStep step;
  step.kind = toString(p.kind);
  step.agent = toString(p.arm);
  step.object = instance.objects[p.object].name;
  step.succeeded = succeeded;
  for (ObjectId o = 0; o < instance.objects.size(); ++o) {
    const Location location = world.state().location(o);
    step.after.push_back(
        {instance.objects[o].name, toString(location), symbolicDisplayPose(instance, o, location)});
  }
  if (const auto* geometric = dynamic_cast<const GeometricClutterWorld*>(&world))
    useSimulatedPoses(geometric->simulator(), step.after);
  return step;
}

}  // namespace tamp::domains::clutter

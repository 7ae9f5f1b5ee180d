#include "tamp/domains/hanoi/hanoi_trace.h"

#include <stdexcept>

#include "tamp/domains/geometry_trace.h"
#include "tamp/geometry/robot/robot_model.h"

namespace tamp::domains::hanoi {
namespace {

TracePose poseAt(double x, double y, double z) {
  return {{x, y, z}, {1.0, 0.0, 0.0, 0.0}};
}

// Every disk's location and pose in `state`.
std::vector<TraceObjectState> disksIn(const HanoiScene& scene, const HanoiState& state) {
  std::vector<TraceObjectState> out(static_cast<std::size_t>(state.disks()));
  for (int r = 0; r < kRods; ++r) {
    const Eigen::Vector2d& axis = scene.rods[static_cast<std::size_t>(r)];
    for (int level = 0; level < state.height(r); ++level) {
      const int disk = state.rod(r)[static_cast<std::size_t>(level)];
      out[static_cast<std::size_t>(disk)] = {diskName(disk), "rod" + std::to_string(r + 1),
                                             poseAt(axis.x(), axis.y(), scene.levelHeight(level))};
    }
  }
  for (const Arm arm : {Arm::kLeft, Arm::kRight})
    if (const auto disk = state.held(arm)) {
      const double side = arm == Arm::kLeft ? 1.0 : -1.0;
      out[static_cast<std::size_t>(*disk)] = {
          diskName(*disk), std::string(toString(arm)) + "_hand",
          poseAt(0.5, 0.2 * side, scene.stackTop(state.disks()) + 0.1)};
    }
  return out;
}

}  // namespace

TraceScene traceSceneOf(const HanoiScene& scene, const HanoiState& start) {
  TraceScene out = domains::traceSceneOf(scene.fixedScene());
  const auto robot = scene.robot();
  TraceRobot r;
  r.name = robot->name();
  const Eigen::VectorXd q = scene.robotState(*robot);
  for (int v = 0; v < robot->variableCount(); ++v) r.variables.push_back(robot->variableName(v));
  r.start.assign(q.data(), q.data() + q.size());
  r.agents = {"left_arm", "right_arm"};
  out.robots.push_back(std::move(r));
  const std::vector<TraceObjectState> disks = disksIn(scene, start);
  for (std::size_t k = 0; k < disks.size(); ++k) {
    TraceBody disk;
    disk.name = disks[k].name;
    disk.shape.type = "cylinder";
    disk.shape.radius = scene.diskRadius(static_cast<int>(k));
    disk.shape.length = scene.disk_thickness;
    disk.pose = disks[k].pose;
    out.objects.push_back(std::move(disk));
  }
  return out;
}

TraceScene traceSceneOf(const HanoiRunConfig& config) {
  const std::optional<HanoiScene> scene = HanoiScene::named(config.scene);
  if (!scene) throw std::invalid_argument("hanoi: no scene named '" + config.scene + "'");
  return traceSceneOf(*scene, HanoiState(config.disks, config.start_rod));
}

TraceStep traceStepOf(const HanoiScene& scene, const HanoiState& after, const Primitive& p,
                      bool succeeded) {
  TraceStep step;
  step.kind = toString(p.kind);
  step.agent = std::string(toString(p.arm)) + "_arm";
  // The disk it moved: in the arm after a pick, in the other arm after a hand-over, on top of
  // the rod after a place (a failed primitive changes nothing: the same places before it).
  std::optional<int> disk;
  if (p.kind == PrimitiveKind::kPick) disk = after.held(p.arm);
  if (p.kind == PrimitiveKind::kHandOver) disk = after.held(otherArm(p.arm));
  if (p.kind == PrimitiveKind::kPlace) disk = after.top(p.rod);
  if (!succeeded && p.kind != PrimitiveKind::kPick) disk = after.held(p.arm);
  if (!succeeded && p.kind == PrimitiveKind::kPick) disk = after.top(p.rod);
  step.object = disk ? diskName(*disk) : "";
  step.succeeded = succeeded;
  step.after = disksIn(scene, after);
  return step;
}

}  // namespace tamp::domains::hanoi

#include "replay_frames.h"

#include <Eigen/Geometry>
#include <map>

#include "tamp/domains/geometry_trace.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/robot/robot_model.h"

namespace tamp::apps::render {
namespace {

using domains::RunTrace;
using domains::TraceObjectState;

Eigen::Isometry3d isometry(const domains::TracePose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p.xyz[0], p.xyz[1], p.xyz[2]);
  out.linear() = Eigen::Quaterniond(p.quat[0], p.quat[1], p.quat[2], p.quat[3])
                     .normalized()
                     .toRotationMatrix();
  return out;
}

Pose7 pose7Of(const Eigen::Isometry3d& pose) {
  return render::pose7(domains::tracePose(pose));
}

}  // namespace

Pose7 pose7(const domains::TracePose& p) {
  return {p.xyz[0], p.xyz[1], p.xyz[2], p.quat[0], p.quat[1], p.quat[2], p.quat[3]};
}

ReplayFrames replayFrames(const RunTrace& trace, const std::string& robots_dir) {
  ReplayFrames out;
  std::map<std::string, std::size_t> object_index;
  for (std::size_t i = 0; i < trace.scene.objects.size(); ++i) {
    object_index[trace.scene.objects[i].name] = i;
    out.initial.push_back(pose7(trace.scene.objects[i].pose));
  }
  for (const domains::TraceStep& step : trace.steps) {
    std::vector<Pose7> poses = out.after.empty() ? out.initial : out.after.back();
    for (const TraceObjectState& s : step.after) {
      const auto it = object_index.find(s.name);
      if (it == object_index.end()) continue;
      poses[it->second] = render::pose7(s.pose);
    }
    out.after.push_back(std::move(poses));
  }

  // The robot (one per trace so far): its links with shapes, posed by forward kinematics.
  std::shared_ptr<const geometry::RobotModel> robot;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  std::vector<int> drawn;
  Eigen::VectorXd q;
  if (!trace.scene.robots.empty()) {
    const domains::TraceRobot& r = trace.scene.robots.front();
    robot = geometry::loadRobot(r.name, robots_dir);
    base = isometry(r.base);
    for (std::size_t l = 0; l < robot->links().size(); ++l) {
      const geometry::Link& link = robot->links()[l];
      if (link.collisions.empty()) continue;
      LinkShapes shapes{link.name, {}};
      for (const geometry::LinkCollision& c : link.collisions)
        shapes.shapes.push_back({domains::traceShape(c.shape), domains::tracePose(c.origin)});
      out.links.push_back(std::move(shapes));
      drawn.push_back(static_cast<int>(l));
    }
    q = Eigen::Map<const Eigen::VectorXd>(r.start.data(),
                                          static_cast<Eigen::Index>(r.start.size()));
  }
  std::vector<Eigen::Isometry3d> link_poses;
  const auto linkPoses = [&](const std::vector<double>& state) {
    std::vector<Pose7> poses;
    if (!robot) return poses;
    if (static_cast<int>(state.size()) != robot->variableCount())
      throw domains::TraceError("a path state has " + std::to_string(state.size()) +
                                " values, robot '" + robot->name() + "' has " +
                                std::to_string(robot->variableCount()) + " variables");
    q = Eigen::Map<const Eigen::VectorXd>(state.data(), static_cast<Eigen::Index>(state.size()));
    robot->forwardKinematics(q, link_poses);
    for (int l : drawn) poses.push_back(pose7Of(base * link_poses[static_cast<std::size_t>(l)]));
    return poses;
  };
  std::vector<double> current =
      trace.scene.robots.empty() ? std::vector<double>{} : trace.scene.robots.front().start;
  out.frames.push_back({-1, true, linkPoses(current), {}});
  for (std::size_t s = 0; s < trace.steps.size(); ++s) {
    const domains::TraceStep& step = trace.steps[s];
    for (const domains::TraceWaypoint& w : step.path) {
      ReplayFrame f{static_cast<int>(s), false, linkPoses(w.q), {}};
      for (const domains::TraceHeld& h : w.held)
        if (const auto it = object_index.find(h.name); it != object_index.end())
          f.moving.emplace_back(it->second, pose7(h.pose));
      for (const domains::TraceMoved& m : w.moved)
        if (const auto it = object_index.find(m.name); it != object_index.end())
          f.moving.emplace_back(it->second, pose7(m.pose));
      current = w.q;
      out.frames.push_back(std::move(f));
    }
    if (step.path.empty())
      out.frames.push_back({static_cast<int>(s), false, linkPoses(current), {}});
    out.frames.back().end = true;
    // At the step's last frame every object is at its pose after the step (what is held, in the
    // hand): the recorded state of that frame, unless the world settled after it.
    out.frames.back().moving.clear();
  }
  return out;
}

}  // namespace tamp::apps::render

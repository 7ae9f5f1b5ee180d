#include "tamp/domains/geometry_trace.h"

#include "tamp/geometry/simulation/simulator.h"

namespace tamp::domains {

TracePose tracePose(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Quaterniond q(pose.rotation());
  return {{t.x(), t.y(), t.z()}, {q.w(), q.x(), q.y(), q.z()}};
}

TraceShape traceShape(const geometry::Shape& s) {
  TraceShape out;
  out.type = std::string(geometry::shapeTypeName(s.type));
  out.size = {s.box_size.x(), s.box_size.y(), s.box_size.z()};
  out.radius = s.radius;
  out.length = s.length;
  return out;
}

TraceScene traceSceneOf(const geometry::Scene& scene) {
  TraceScene out;
  out.world = "geometric";
  for (const geometry::Body& b : scene.fixed)
    out.fixed.push_back({b.name, traceShape(b.shape), tracePose(b.pose), "fixed"});
  for (const geometry::Body& b : scene.movable)
    out.objects.push_back(
        {b.name, traceShape(b.shape), tracePose(b.pose), b.target ? "target" : "other"});
  for (const geometry::Region& r : scene.regions)
    out.regions.push_back({r.name, tracePose(r.pose), {r.size.x(), r.size.y()}});
  return out;
}

TraceWaypoint traceWaypointOf(const geometry::Simulator& sim) {
  TraceWaypoint w;
  w.q.assign(sim.robotState().data(), sim.robotState().data() + sim.robotState().size());
  for (const geometry::ObjectState& s : sim.objectStates()) {
    if (s.location == geometry::ObjectLocation::InGripper)
      w.held.push_back({s.name, s.support, tracePose(s.pose)});
    else
      w.moved.push_back({s.name, tracePose(s.pose)});
  }
  return w;
}

void useSimulatedPoses(const geometry::Simulator& sim, std::vector<TraceObjectState>& objects) {
  const std::vector<geometry::ObjectState> simulated = sim.objectStates();
  for (std::size_t o = 0; o < objects.size() && o < simulated.size(); ++o)
    if (simulated[o].name == objects[o].name) objects[o].pose = tracePose(simulated[o].pose);
}

}  // namespace tamp::domains

#include "tamp/geometry/simulation/scene_perception.h"

#include <cmath>

namespace tamp::geometry {

double ScenePerception::gaussian() {
  // Box-Muller on our own uniform mapping: the same seed gives the same noise everywhere.
  auto uniform = [&] {
    return (static_cast<double>(rng_() >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  };
  const double u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

Scene ScenePerception::observe(const Simulator& simulator) {
  Scene scene = simulator.scene();
  const std::vector<ObjectState> states = simulator.objectStates();
  for (std::size_t i = 0; i < scene.movable.size(); ++i) {
    if (states[i].location == ObjectLocation::InGripper) continue;
    Body& b = scene.movable[i];
    if (options_.position_noise > 0) {
      b.pose.translation().x() += options_.position_noise * gaussian();
      b.pose.translation().y() += options_.position_noise * gaussian();
    }
    if (options_.yaw_noise > 0) {
      const Eigen::Vector3d p = b.pose.translation();
      b.pose.linear() =
          Eigen::AngleAxisd(options_.yaw_noise * gaussian(), Eigen::Vector3d::UnitZ()) *
          b.pose.linear();
      b.pose.translation() = p;
    }
  }
  return scene;
}

}  // namespace tamp::geometry

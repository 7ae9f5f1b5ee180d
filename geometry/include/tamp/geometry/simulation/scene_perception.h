#pragma once
// ScenePerception: what the robot sees of the simulated world. It reads every movable object's
// pose from the Simulator and, when asked to, adds seeded Gaussian noise to x, y and yaw (objects
// in a gripper are reported without noise: the robot knows what it holds).

#include <cstdint>
#include <random>

#include "tamp/geometry/scene/scene.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tamp::geometry {

struct PerceptionOptions {
  double position_noise = 0.0;  ///< standard deviation in x and y, m
  double yaw_noise = 0.0;       ///< standard deviation about z, rad
  std::uint64_t seed = 1;
};

class ScenePerception {
 public:
  explicit ScenePerception(PerceptionOptions options = {})
      : options_(options), rng_(options.seed) {}
  Scene observe(const Simulator& simulator);

 private:
  double gaussian();
  PerceptionOptions options_;
  std::mt19937_64 rng_;
};

}  // namespace tamp::geometry

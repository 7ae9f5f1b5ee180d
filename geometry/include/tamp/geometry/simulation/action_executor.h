#pragma once
// ActionExecutor: pick and place for one agent in the Simulator through the skills (pick.h,
// place.h, retreat.h) with one seeded generator, one seed stream and the seeded ActionFailures,
// for callers that want the whole pipeline behind two calls. A failed action leaves the
// simulated world consistent (a pick that fails does not close the gripper; a place that fails
// drops the object where the arm is), and the caller reads the outcome back through perception.

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/simulation/action_failures.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/retreat.h"

namespace tamp::geometry {

struct ExecutorOptions {
  CollisionBackend backend = CollisionBackend::Fcl;
  int attempts = 3;         ///< motion planning attempts per grasp / place pose
  double time_limit = 1.0;  ///< per attempt (the paper's 1 s)
  double lift = 0.10;       ///< m, straight up after a grasp
  int place_poses = 5;
  GraspOptions grasp;
  std::uint64_t seed = 1;
};

class ActionExecutor {
 public:
  ActionExecutor(Simulator& simulator, ActionFailures& failures, ExecutorOptions options = {});

  ActionResult pick(const std::string& agent, const std::string& object);
  /// Places and backs the tool off (no plan home).
  ActionResult place(const std::string& agent, const Region& region);

 private:
  MotionOptions motion() const;
  std::uint64_t nextSeed() { return seeds_.next("plan"); }

  Simulator& sim_;
  ActionFailures& failures_;
  ExecutorOptions options_;
  std::mt19937_64 rng_;
  SeedStream seeds_;
};

}  // namespace tamp::geometry

#pragma once
// The "nothing lost" property of a clutter run, checked after every execution the world carries
// out (ExecutionObserver): every object is in exactly one place (on the table, in storage,
// pushed aside, or in one gripper), each gripper holds at most the one object the state says,
// nothing leaves storage or the pushed-aside area once there, a successful primitive put its
// object where its effect says, and a failed one in the symbolic world changed nothing.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_backend.h"
#include "tamp/domains/clutter/clutter_state.h"

namespace tamp::domains::clutter {

class NothingLostCheck {
 public:
  /// `symbolic`: a failed execution must change nothing (the geometric hand-over that neither
  /// arm completes may put its object back on the table).
  explicit NothingLostCheck(bool symbolic) : symbolic_(symbolic) {}

  /// What the world's execution observer calls; records the first violation.
  void operator()(const ClutterWorld& world, const Primitive& p, bool succeeded);

  /// The checks of the geometric world against its simulator (fallen objects, held objects).
  void checkGeometric(const ClutterWorld& world);

  std::size_t executions() const { return executions_; }
  const std::string& violation() const { return violation_; }

 private:
  void fail(const std::string& what);

  bool symbolic_;
  std::vector<Location> before_;
  std::size_t executions_ = 0;
  std::string violation_;
  std::string last_;  // the execution being checked, for the message
};

}  // namespace tamp::domains::clutter

// Nothing lost, symbolic world: over many seeds with the failure model on, after every execution
// of a TMP-IDAN or PDDL run every object is in exactly one place (nothing_lost.h).
#include <gtest/gtest.h>

#include "clutter_test_config.h"
#include "nothing_lost.h"
#include "tamp/domains/clutter/clutter_runs.h"

namespace tamp::domains::clutter {
namespace {

TEST(NothingLost, SymbolicWorldOverManySeedsWithFailures) {
  std::size_t executions = 0, failed = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed)
    for (bool idan : {true, false}) {
      const std::size_t objects = 6 + seed % 5 * 6;  // 6 to 30
      ClutterRunConfig config = testConfig(objects, seed, true);
      NothingLostCheck check(true);
      config.after_execution = [&check](const ClutterWorld& w, const Primitive& p, bool ok) {
        check(w, p, ok);
      };
      PddlPlannerConfig lama = *parsePddlPlannerName("lama");
      const RunRecord r =
          idan ? runClutterIdan(config)
               : runClutterPddl(ClutterProblem(generateClutterInstance(config.instance)), config,
                                lama);
      ASSERT_EQ(check.violation(), "") << (idan ? "idan" : "lama") << " seed " << seed;
      EXPECT_EQ(check.executions(), r.executions) << "the observer saw every execution";
      executions += r.executions;
      failed += r.execution_failures;
    }
  // The property was exercised: many executions, failed ones among them.
  EXPECT_GT(executions, 1000u);
  EXPECT_GT(failed, 100u);
}

TEST(NothingLost, TheCheckSeesALostObject) {
  // A world that "forgets" what the right gripper holds: the check must say so.
  ClutterInstance instance = generateClutterInstance({.objects = 4, .seed = 1});
  ClutterState state(instance);
  const ObjectId o = instance.target;
  state.apply({PrimitiveKind::kGrasp, o, instance.objects[o].closest_arm});
  class FixedWorld final : public ClutterWorld {
   public:
    explicit FixedWorld(const ClutterState& s) : s_(s) {}
    bool execute(const Primitive&) override { return true; }
    const ClutterState& state() const override { return s_; }
    std::size_t executions() const override { return 0; }
    std::size_t failures() const override { return 0; }

   private:
    const ClutterState& s_;
  } world(state);
  NothingLostCheck check(true);
  // The grasp itself is fine...
  check(world, {PrimitiveKind::kGrasp, o, instance.objects[o].closest_arm}, true);
  EXPECT_EQ(check.violation(), "");
  // ...but "storing" it and finding it still in the gripper is not.
  check(world, {PrimitiveKind::kPlaceInStorage, o, Arm::kRight}, true);
  EXPECT_NE(check.violation().find("succeeded but it is"), std::string::npos) << check.violation();
  // And a failed primitive that changed the state, in the symbolic world.
  NothingLostCheck fresh(true);
  fresh(world, {PrimitiveKind::kPush, o, Arm::kLeft}, false);
  EXPECT_NE(fresh.violation().find("changed the state"), std::string::npos) << fresh.violation();
}

}  // namespace
}  // namespace tamp::domains::clutter

#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/state_packer.h"
#include "tamp/pddl/writers/problem_writer.h"

namespace tamp::pddl {
namespace {

// Round trip on every reachable state: if a group were not really "at most one", two of its
// atoms would be true somewhere and unpack(pack(s)) would differ from s.
void expectRoundTrip(const GroundTask& task) {
  const StatePacker packer(task);
  const auto space = testing::enumerateStateSpace(task);
  std::vector<PackedWord> packed(packer.packedWords()), back(packer.unpackedWords());
  for (const auto& s : space.states) {
    packer.pack(s.data(), packed.data());
    packer.unpack(packed.data(), back.data());
    ASSERT_EQ(back, s);
  }
}

TEST(StatePacker, FindsTheDiscPositionsOfHanoi) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(4));
  const StatePacker packer(*t.task);
  // on(d, *) for each disc, over its supports: d1..d4 have 6, 5, 4 and 3 (pegs, larger discs).
  EXPECT_EQ(packer.atomsInGroups(), 6 + 5 + 4 + 3);
  expectRoundTrip(*t.task);
}

TEST(StatePacker, RoundTripsOnEveryReachableStateOfTheTestTasks) {
  for (const auto& [d, p] : std::vector<std::pair<std::string, std::string>>{
           {"gripper-domain.pddl", "gripper-4.pddl"},
           {"blocksworld-domain.pddl", "blocksworld-4-reverse.pddl"},
           {"logistics-domain.pddl", "logistics-2.pddl"},
           {"briefcase-domain.pddl", "briefcase-2.pddl"}}) {
    const auto t = testing::loadTask(d, p);
    expectRoundTrip(*t.task);
  }
}

TEST(StatePacker, MergesBlockerCountsUnderConditionalEffects) {
  for (const std::string& encoding : writers::encodingNames("clutter")) {
    const std::string file = std::string(TAMP_DOMAINS_DIR) + "/" + writers::domainFile("clutter", encoding);
    const auto t = testing::loadTaskFromText(readTextFile(file), writers::writeProblem("clutter", encoding, 8, 2));
    const StatePacker packer(*t.task);
    EXPECT_GT(packer.atomsInGroups(), 0) << encoding;
    EXPECT_LT(packer.packedWords(), packer.unpackedWords() + 1) << encoding;
    expectRoundTrip(*t.task);
  }
}

}  // namespace
}  // namespace tamp::pddl

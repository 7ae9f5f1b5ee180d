// runPddlTamp on a toy domain that needs no geometry: a robot walks along a line of cells to the
// last one. The world, motion planner and knowledge base are scripted, so every branch of the
// loop (execution failures on every candidate, a primitive without motion, learning, the replan
// limit) is reached on purpose.
#include "tamp/pddl/pddl_tamp_loop.h"

#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tamp/pddl/parser.h"

namespace tamp::pddl {
namespace {

constexpr const char* kLineDomain = R"(
(define (domain line)
  (:requirements :strips)
  (:predicates (at ?c) (next ?a ?b) (counted))
  (:action move :parameters (?from ?to)
    :precondition (and (at ?from) (next ?from ?to))
    :effect (and (at ?to) (not (at ?from))))
  ; A bookkeeping action of the encoding, which the goal needs: the binding gives it no primitive.
  (:action count :parameters (?c) :precondition (at ?c) :effect (counted)))
)";

struct Move {
  int to = 0;
};

struct LineState {
  int position = 0;
  bool possible(const Move& m) const { return m.to == position + 1; }
};

struct LineWorld {
  LineState state_;
  std::set<int> fail_at;  ///< cells whose first executions fail
  int fails_per_cell = 1;
  std::vector<std::string> log;
  bool execute(const Move& m) {
    if (fail_at.count(m.to) && fails_per_cell-- > 0) {
      log.push_back("F " + std::to_string(m.to));
      return false;
    }
    state_.position = m.to;
    log.push_back(std::to_string(m.to));
    return true;
  }
  const LineState& state() const { return state_; }
};

struct LineKb {
  LineState state_;
  bool learns = false;  ///< whether an obstruction teaches it something
  int learned = 0;
  const LineState& state() const { return state_; }
  void perceive(const LineState& s) { state_ = s; }
  bool learn(int /*blocked cell*/) {
    ++learned;
    return learns;
  }
};

struct LineMotionPlanner {
  int candidates = 2;
  std::optional<int> blocked;  ///< no motion into this cell until the KB learned about it
  const LineKb* kb = nullptr;
  int simulated = 0;
  int simulate(const std::vector<Move>& plan, const LineState&) {
    ++simulated;
    if (blocked && plan.front().to == *blocked && kb->learned == 0) return 0;
    return candidates;
  }
  std::optional<int> lastObstruction() const { return blocked; }
};

class LineWriter final : public TampProblemWriter {
 public:
  LineWriter(const LineKb& kb, int cells, int goal)
      : kb_(kb), cells_(cells), goal_(goal), domain_(parseDomain(kLineDomain)) {}
  const Domain& domain() const override { return domain_; }
  std::string writeProblem() override {
    ++written;
    std::string objects, init = "(at c" + std::to_string(kb_.state().position) + ")";
    for (int c = 0; c < cells_; ++c) {
      objects += " c" + std::to_string(c);
      if (c + 1 < cells_)
        init += " (next c" + std::to_string(c) + " c" + std::to_string(c + 1) + ")";
    }
    return "(define (problem walk) (:domain line) (:objects" + objects + ") (:init " + init +
           ") (:goal (and (counted) (at c" + std::to_string(goal_) + "))))";
  }
  bool goalReached() const override { return kb_.state().position == goal_; }
  int written = 0;

 private:
  const LineKb& kb_;
  int cells_;
  int goal_;
  Domain domain_;
};

class LineBinding final : public ActionBinding<Move> {
 public:
  void prepare(const GroundTask& task) override {
    ++prepared;
    move_ = -1;
    for (int s = 0; s < task.numSchemas(); ++s)
      if (task.schemaName(s) == "move") move_ = s;
    cell_.assign(static_cast<std::size_t>(task.numObjects()), -1);
    for (int o = 0; o < task.numObjects(); ++o) cell_[o] = std::stoi(task.objectName(o).substr(1));
  }
  std::optional<Move> bind(int schema, const std::vector<int>& args) const override {
    if (schema != move_) return std::nullopt;
    return Move{cell_.at(static_cast<std::size_t>(args.at(1)))};
  }
  int prepared = 0;

 private:
  int move_ = -1;
  std::vector<int> cell_;
};

struct Line {
  explicit Line(int cells) : writer(kb, cells, cells - 1) { planner.kb = &kb; }
  PddlTampResult run(const PddlTampConfig& config = {}) {
    return runPddlTamp(world, planner, kb, writer, binding, config);
  }
  LineWorld world;
  LineKb kb;
  LineMotionPlanner planner;
  LineWriter writer;
  LineBinding binding;
};

TEST(PddlTampLoop, ExecutesTheWholePlanWithOneSolve) {
  Line line(5);
  const PddlTampResult r = line.run();
  EXPECT_EQ(r.status, PddlTampStatus::kSolved);
  EXPECT_EQ(r.plans, 1u);
  EXPECT_EQ(line.world.log, (std::vector<std::string>{"1", "2", "3", "4"}));
  EXPECT_EQ(line.binding.prepared, 1);
  EXPECT_GT(r.states_expanded, 0u);
}

TEST(PddlTampLoop, TriesTheNextCandidateBeforeReplanning) {
  Line line(4);
  line.world.fail_at = {2};  // one failure, two candidates: the second one succeeds
  const PddlTampResult r = line.run();
  EXPECT_EQ(r.status, PddlTampStatus::kSolved);
  EXPECT_EQ(r.plans, 1u);
  EXPECT_EQ(line.world.log, (std::vector<std::string>{"1", "F 2", "2", "3"}));
}

TEST(PddlTampLoop, ReplansFromWhatItPerceivesWhenEveryCandidateFailed) {
  Line line(4);
  line.planner.candidates = 1;
  line.world.fail_at = {2};
  const PddlTampResult r = line.run();
  EXPECT_EQ(r.status, PddlTampStatus::kSolved);
  EXPECT_EQ(r.plans, 2u);
  EXPECT_EQ(line.writer.written, 2);
  EXPECT_EQ(line.world.log, (std::vector<std::string>{"1", "F 2", "2", "3"}));
}

TEST(PddlTampLoop, ReplansAfterLearningWhyAMotionWasMissing) {
  Line line(4);
  line.planner.blocked = 2;
  line.kb.learns = true;
  const PddlTampResult r = line.run();
  EXPECT_EQ(r.status, PddlTampStatus::kSolved);
  EXPECT_EQ(r.plans, 2u);
  EXPECT_EQ(line.kb.learned, 1);
  EXPECT_EQ(line.world.log, (std::vector<std::string>{"1", "2", "3"}));
}

TEST(PddlTampLoop, NoMotionAndNothingLearnedEndsTheRun) {
  Line line(4);
  line.planner.blocked = 2;
  const PddlTampResult r = line.run();
  EXPECT_EQ(r.status, PddlTampStatus::kNoFeasibleTransition);
  EXPECT_EQ(r.plans, 1u);
  EXPECT_EQ(line.world.log, (std::vector<std::string>{"1"}));
}

TEST(PddlTampLoop, AsksTheMotionLevelBeforeEachProblemAndReplansWhenItLearnedSomething) {
  Line line(5);
  std::vector<int> asked_at;
  PddlTampConfig config;
  config.ask_motion_level = [&] {
    asked_at.push_back(line.kb.state().position);
    return line.kb.state().position == 2;  // at cell 2 the problem changes: written again
  };
  const PddlTampResult r = line.run(config);
  EXPECT_EQ(r.status, PddlTampStatus::kSolved);
  EXPECT_EQ(r.plans, 2u);
  EXPECT_EQ(line.writer.written, 2);
  // Before the first problem, after each execution but the last (the goal holds), and before
  // the second problem.
  EXPECT_EQ(asked_at, (std::vector<int>{0, 1, 2, 2, 3}));
  EXPECT_EQ(line.world.log, (std::vector<std::string>{"1", "2", "3", "4"}));
}

TEST(PddlTampLoop, TheReplanLimitEndsTheRun) {
  Line line(4);
  line.planner.candidates = 1;
  line.world.fail_at = {2};
  PddlTampConfig config;
  config.max_replans = 0;
  EXPECT_EQ(line.run(config).status, PddlTampStatus::kReplanLimit);
}

TEST(PddlTampLoop, AGoalThatHoldsNeedsNoPlan) {
  Line line(1);
  const PddlTampResult r = line.run();
  EXPECT_EQ(r.status, PddlTampStatus::kSolved);
  EXPECT_EQ(r.plans, 0u);
  EXPECT_EQ(line.writer.written, 0);
}

TEST(PddlTampLoop, AnUnsolvableProblemEndsTheRun) {
  Line line(3);
  line.kb.state_.position = 2;  // the goal cell is behind it: no move goes back
  line.world.state_.position = 2;
  LineWriter backwards(line.kb, 3, 0);
  const PddlTampResult r =
      runPddlTamp(line.world, line.planner, line.kb, backwards, line.binding, {});
  EXPECT_EQ(r.status, PddlTampStatus::kUnsolvable);
}

}  // namespace
}  // namespace tamp::pddl

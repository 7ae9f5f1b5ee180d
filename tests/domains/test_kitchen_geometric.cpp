// The geometric kitchen (docs/kitchen.md): the paper's scene keeps the layout's reach, and both
// planners (TMP-IDAN with either graph) set the table for two on the PR2 in Bullet, with the
// meal's order rules checked after
// every execution, nothing fallen or off its place in the simulator, and every radish back
// within a tolerance of its initial pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "kitchen_loops.h"
#include "kitchen_meal_checker.h"
#include "tamp/domains/execution_failures.h"
#include "tamp/domains/kitchen/geometric_kitchen_scene.h"
#include "tamp/domains/kitchen/geometric_kitchen_world.h"
#include "tamp/domains/kitchen/kitchen_idan_interface.h"
#include "tamp/domains/kitchen/kitchen_knowledge_base.h"
#include "tamp/domains/kitchen/kitchen_problem_writer.h"
#include "tamp/domains/kitchen/kitchen_runs.h"
#include "tamp/domains/kitchen/learning_kitchen_world.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"

namespace tamp::domains::kitchen {
namespace {

namespace tg = tamp::geometry;

// A radish put back lands within the place region (1.5 cm) and settles: 2 cm.
constexpr double kRadishTolerance = 0.02;

TEST(GeometricKitchenScene, EveryPlaceIsWithinReachOfTheArmsTheLayoutAllows) {
  const KitchenLayout layout = KitchenLayout::paper();
  const GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  const KitchenState start = layout.initialState();
  for (int k = 0; k < kPlaceKinds; ++k) {
    const auto kind = static_cast<PlaceKind>(k);
    for (int i = 0; i < start.places(kind); ++i) {
      const Place place{kind, i};
      // The robot at the place's area, a block standing on the place, nothing else movable.
      Eigen::VectorXd state = g.robot_state;
      const Eigen::Vector3d base = g.base_poses[static_cast<std::size_t>(areaOf(kind))];
      tg::setJoints(g.robot->agent("base"), base, state);
      tg::Scene scene = g.scene;
      scene.movable.clear();
      tg::Body block = g.scene.movable.front();
      block.name = "probe";
      block.pose.translation() = g.placePoint(place) + Eigen::Vector3d(0, 0, g.block_height / 2);
      scene.movable.push_back(block);
      EXPECT_TRUE(g.floor.isFree(base.head<2>(), 0.38)) << toString(place);
      for (Arm arm : {Arm::kLeft, Arm::kRight}) {
        if (!layout.reaches(arm, place)) continue;
        const tg::PlanningContext ctx =
            tg::PlanningContext::of(g.robot, Eigen::Isometry3d::Identity(), scene, state);
        const tg::Agent& agent = ctx.agent(agentName(arm));
        auto checker = ctx.checker({.without = "probe"});
        std::mt19937_64 rng(3);
        EXPECT_FALSE(tg::sideGrasps(ctx, block, agent, rng, g.grasp, checker.get()).empty())
            << agentName(arm) << " cannot grasp an item on " << toString(place);
      }
    }
  }
  // Only the paper's problem has a scene.
  EXPECT_THROW(GeometricKitchenScene::paper(KitchenLayout::generate(3, 3, 1)),
               std::invalid_argument);
}

// Which radish obstructs which cabbage comes from the geometry (the arm's approach to the
// cabbage's best grasp touches the radish) and from the layout's offsets alike: on the paper's
// scene radish i obstructs cabbage i; a radish moved away from its cabbage obstructs it no more.
TEST(GeometricKitchenScene, ObstructionFromTheGeometryMatchesTheLayouts) {
  const KitchenLayout paper = KitchenLayout::paper();
  const std::vector<std::optional<int>> expected = {0, 1};
  EXPECT_EQ(obstructionFromGeometry(GeometricKitchenScene::paper(paper), paper), expected);
  for (int c = 0; c < 2; ++c) EXPECT_EQ(paper.radishInFront(c), expected[c]);
  // Radish 1 15 cm right of its cabbage (by its aside pose): cabbage 2 still behind radish 2.
  const KitchenLayout first_away = paper.withRadishAt(0, -0.40);
  const std::vector<std::optional<int>> second_only = {std::nullopt, 1};
  EXPECT_EQ(obstructionFromGeometry(GeometricKitchenScene::paper(first_away), first_away),
            second_only);
  EXPECT_EQ(first_away.radishInFront(0), std::nullopt);
  EXPECT_EQ(first_away.radishInFront(1), 1);
  EXPECT_TRUE(first_away.obstructs(0).empty());
  // Radish 2 35 cm left of its cabbage: cabbage 2 free in both. (The geometry frees cabbage 1 as
  // well: with radish 2 gone its hand comes in from the left; the layout's pairwise test keeps
  // radish 1 in front of it.)
  const KitchenLayout second_away = paper.withRadishAt(1, 0.30);
  EXPECT_EQ(obstructionFromGeometry(GeometricKitchenScene::paper(second_away), second_away)[1],
            std::nullopt);
  EXPECT_EQ(second_away.radishInFront(1), std::nullopt);
  EXPECT_TRUE(second_away.obstructs(1).empty());
}

// Which places stand in the approach to which comes from the geometry in the geometric world
// (what some arm's approaches to a place sweep). It holds the obstruction (radish i's initial pose
// in cabbage i's approach); the layout's offset rule, the symbolic world's, has four pairs more,
// where the layout has a place at another offset than the scene (aside 1 at its radish's offset,
// the staging pose and the microwave in the middle), and lacks the row neighbours an approach
// from the side sweeps.
TEST(GeometricKitchenScene, ApproachFromTheGeometryHoldsTheObstruction) {
  const KitchenLayout paper = KitchenLayout::paper();
  const GeometricKitchenScene g = GeometricKitchenScene::paper(paper);
  const std::vector<KitchenLayout::Approach> approach = approachFromGeometry(g, paper);
  const KitchenLayout geometric = paper.withApproach(approach);
  EXPECT_TRUE(paper.approachByOffsets());
  EXPECT_FALSE(geometric.approachByOffsets());
  for (const auto& [q, p] : approach) {
    EXPECT_NE(q, p);
    EXPECT_EQ(areaOf(q.kind), areaOf(p.kind)) << toString(q) << " -> " << toString(p);
  }
  for (int c = 0; c < 2; ++c) {
    const auto r = paper.radishInFront(c);
    ASSERT_TRUE(r.has_value());
    EXPECT_TRUE(geometric.inApproachTo({PlaceKind::kRadishHome, *r}, {PlaceKind::kCabbageHome, c}))
        << "cabbage " << c + 1;
  }
  const KitchenState start = paper.initialState();
  std::vector<Place> places;
  for (int k = 0; k < kPlaceKinds; ++k)
    for (int i = 0; i < start.places(static_cast<PlaceKind>(k)); ++i)
      places.push_back({static_cast<PlaceKind>(k), i});
  std::vector<std::string> rule_only;
  std::size_t both = 0;
  for (const Place& p : places)
    for (const Place& q : places) {
      if (!paper.inApproachTo(q, p)) continue;
      if (geometric.inApproachTo(q, p))
        ++both;
      else
        rule_only.push_back(toString(q) + " -> " + toString(p));
    }
  EXPECT_EQ(both, 4u);
  const std::vector<std::string> offsets_differ = {
      "aside1 -> cabbage_home1", "staging -> cabbage_home2", "radish_home2 -> microwave",
      "staging -> microwave"};
  EXPECT_EQ(rule_only, offsets_differ);
  EXPECT_EQ(approach.size(), 37u) << "the seeded IK draws' angles on this scene";
  // The answers are the relation's: a row neighbour is in the way, the rule's extra pair not.
  EXPECT_TRUE(geometric.inApproachTo({PlaceKind::kRadishHome, 1}, {PlaceKind::kRadishHome, 0}));
  EXPECT_FALSE(paper.inApproachTo({PlaceKind::kRadishHome, 1}, {PlaceKind::kRadishHome, 0}));
  EXPECT_FALSE(geometric.inApproachTo({PlaceKind::kStaging, 0}, {PlaceKind::kMicrowave, 0}));
}

// Where the symbolic world's instance is the geometric scene's (the paper's problem), its layout
// has the scene's relations: every pair of places in the approach to one another, and the
// obstruction, as the geometry shows them (the offset rule above differs on 4 pairs of its 8).
TEST(GeometricKitchenScene, TheSymbolicWorldOnThePapersProblemHasTheScenesRelations) {
  const KitchenLayout paper = KitchenLayout::paper();
  const KitchenLayout geometric =
      paper.withApproach(approachFromGeometry(GeometricKitchenScene::paper(paper), paper));
  KitchenRunConfig c;
  c.world = WorldKind::kSymbolic;
  c.diners = 2;
  const KitchenLayout symbolic = makeKitchenLayout(c);
  EXPECT_FALSE(symbolic.approachByOffsets());
  const KitchenState start = paper.initialState();
  std::vector<Place> places;
  for (int k = 0; k < kPlaceKinds; ++k)
    for (int i = 0; i < start.places(static_cast<PlaceKind>(k)); ++i)
      places.push_back({static_cast<PlaceKind>(k), i});
  std::size_t pairs = 0;
  for (const Place& p : places)
    for (const Place& q : places) {
      EXPECT_EQ(symbolic.inApproachTo(q, p), geometric.inApproachTo(q, p))
          << toString(q) << " -> " << toString(p);
      pairs += symbolic.inApproachTo(q, p);
    }
  EXPECT_EQ(pairs, 37u);
  for (int c2 = 0; c2 < 2; ++c2) EXPECT_EQ(symbolic.radishInFront(c2), paper.radishInFront(c2));
  // A larger instance has no scene: the offset rule.
  c.diners = 3;
  EXPECT_TRUE(makeKitchenLayout(c).approachByOffsets());
}

Primitive primitive(PrimitiveKind kind, Arm arm = Arm::kRight, Item item = {}, Place place = {},
                    Area area = Area::kStart) {
  Primitive p;
  p.kind = kind;
  p.arm = arm;
  p.item = item;
  p.place = place;
  p.area = area;
  return p;
}

const Item kCabbage2{ItemKind::kCabbage, 1}, kRadish2{ItemKind::kRadish, 1};
const Place kStaging{PlaceKind::kStaging, 0}, kAside2{PlaceKind::kAside, 1};

// What is learned is scoped by the scene's approach relation in the geometric world, in the
// knowledge base and in the PDDL problem alike: the left arm's pick of radish 2 at its initial
// pose, learned infeasible, holds with nothing moved and is tried again once radish 1 (on a place
// the left arm's approaches there sweep) has gone aside. The offset rule has nothing in that
// place's approach (the row nearest the robot): learned there, it holds in every configuration.
TEST(GeometricKitchenScene, TheScenesApproachScopesWhatIsLearnedForBothLoops) {
  const KitchenLayout paper = KitchenLayout::paper();
  const KitchenLayout layout = geometricLayout(GeometricKitchenScene::paper(paper), paper);
  const Item radish1{ItemKind::kRadish, 0};
  const Place home1{PlaceKind::kRadishHome, 0}, home2{PlaceKind::kRadishHome, 1};
  ASSERT_TRUE(layout.inApproachTo(home1, home2));
  ASSERT_FALSE(paper.inApproachTo(home1, home2));
  KitchenState s = layout.initialState();
  s.apply(primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kWorkingTable));
  const Primitive pick = primitive(PrimitiveKind::kPick, Arm::kLeft, kRadish2);
  KitchenState moved = s;  // radish 1 aside
  moved.apply(primitive(PrimitiveKind::kPick, Arm::kRight, radish1));
  moved.apply(primitive(PrimitiveKind::kPlace, Arm::kRight, radish1, {PlaceKind::kAside, 0}));
  for (const KitchenLayout* l : {&layout, &paper}) {
    KitchenKnowledgeBase kb(*l, s);
    for (int i = 0; i < ExecutionFailures::kTries; ++i) kb.executionFailed(s, pick);
    ASSERT_TRUE(kb.knownInfeasible(s, pick));
    EXPECT_EQ(kb.knownInfeasible(moved, pick), l == &paper);
    const std::string text = KitchenProblemWriter(kb).writeProblem();
    EXPECT_NE(text.find("(no-motion left radish-home-2)"), std::string::npos);
    EXPECT_EQ(text.find("(approach radish-home-1 radish-home-2)") != std::string::npos,
              l == &layout);
  }
}

TEST(GeometricKitchenWorld, ARadishPutBackLeavesTheStagedCabbageWhereItStands) {
  const KitchenLayout layout = KitchenLayout::paper();
  const GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  // The working table part of the second serving, the right arm throughout (the knowledge base's
  // best arm for every item here), on a few seeds: the radish goes back to its initial pose
  // beside the staged cabbage.
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    KitchenMotionFigures figures{};
    GeometricKitchenWorld world(g, layout.initialState(), seed, figures);
    const Primitive steps[] = {
        primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kWorkingTable),
        primitive(PrimitiveKind::kPick, Arm::kRight, kRadish2),
        primitive(PrimitiveKind::kPlace, Arm::kRight, kRadish2, kAside2),
        primitive(PrimitiveKind::kPick, Arm::kRight, kCabbage2),
        primitive(PrimitiveKind::kPlace, Arm::kRight, kCabbage2, kStaging),
        primitive(PrimitiveKind::kPick, Arm::kRight, kRadish2),
        primitive(PrimitiveKind::kPlace, Arm::kRight, kRadish2, {PlaceKind::kRadishHome, 1})};
    const auto cabbagePose = [&] {
      for (const tg::ObjectState& o : world.simulator().objectStates())
        if (o.name == GeometricKitchenScene::bodyName(kCabbage2)) return o.pose;
      return Eigen::Isometry3d::Identity();
    };
    Eigen::Isometry3d staged = Eigen::Isometry3d::Identity();
    for (const Primitive& p : steps) {
      ASSERT_TRUE(world.execute(p)) << "seed " << seed << ": " << toString(p);
      // Back home after every pick and place: what the arm carries clears every top.
      const Eigen::VectorXd now = world.simulator().robotState();
      const Eigen::VectorXd home = g.homeArms(now);
      const tg::Agent& arm = g.robot->agent(agentName(p.arm));
      EXPECT_LT((tg::jointsOf(arm, now) - tg::jointsOf(arm, home)).cwiseAbs().maxCoeff(), 1e-3)
          << "seed " << seed << ", after " << toString(p) << ": the arm is not home";
      EXPECT_TRUE(world.misplaced().empty())
          << "seed " << seed << ", after " << toString(p) << ": " << world.misplaced().front();
      if (p.item == kCabbage2 && p.kind == PrimitiveKind::kPlace) staged = cabbagePose();
    }
    EXPECT_EQ(world.state().placeOf(kCabbage2), kStaging);
    // Not pushed (5 mm), not tilted.
    const Eigen::Isometry3d now = cabbagePose();
    EXPECT_LE((now.translation() - staged.translation()).norm(), 0.005) << "seed " << seed;
    EXPECT_GT(now.linear()(2, 2), 0.99) << "seed " << seed;
    EXPECT_LE(world.distanceFrom(kRadish2, {PlaceKind::kRadishHome, 1}), kRadishTolerance);
  }
}

// The right hand's tool pose at home at `area`'s base pose.
Eigen::Isometry3d rightToolAtHome(const GeometricKitchenScene& g, Area area) {
  Eigen::VectorXd state = g.robot_state;
  tg::setJoints(g.robot->agent("base"), g.base_poses[static_cast<std::size_t>(area)], state);
  const tg::PlanningContext ctx =
      tg::PlanningContext::of(g.robot, Eigen::Isometry3d::Identity(), g.scene, state);
  return ctx.toolPose(ctx.agent("right_arm"), state);
}

// A fixed box of the given sides centred at `centre`.
tg::Body fixedBox(const std::string& name, const Eigen::Vector3d& sides,
                  const Eigen::Vector3d& centre) {
  tg::Body box;
  box.name = name;
  box.kind = "table";
  box.colour = "brown";
  box.shape = tg::Shape::box(sides.x(), sides.y(), sides.z());
  box.pose = Eigen::Isometry3d::Identity();
  box.pose.translation() = centre;
  return box;
}

// A block on a post 4 cm under the right hand at home at the working table: the empty hand clears
// it, a 12 cm block held 1.5 cm above its middle does not. (A movable one: the way home may graze
// fixed bodies with what the hand holds, never a movable one.)
void blockTheRightHandsWayHome(GeometricKitchenScene& g) {
  const Eigen::Vector3d hand = rightToolAtHome(g, Area::kWorkingTable).translation();
  const double post_height = hand.z() - 0.08;
  g.scene.fixed.push_back(
      fixedBox("post", {0.04, 0.04, post_height}, {hand.x(), hand.y(), post_height / 2}));
  tg::Body block = g.scene.movable.front();
  block.name = "in_the_way";
  block.shape = tg::Shape::box(0.05, 0.05, 0.04);
  block.pose = Eigen::Isometry3d::Identity();
  block.pose.translation() = Eigen::Vector3d(hand.x(), hand.y(), post_height + 0.02);
  g.scene.movable.push_back(block);
}

// A fixed 1 cm plate under `place`'s spot, wider than the region a place puts an item into: an
// item stands on it (on its place, 1 cm up), and no place can set one down there again.
void plateUnder(GeometricKitchenScene& g, const Place& place) {
  const Eigen::Vector3d at = g.placePoint(place);
  g.scene.fixed.push_back(fixedBox("plate_under_" + toString(place), {0.12, 0.12, 0.01},
                                   at + Eigen::Vector3d(0, 0, 0.005)));
  for (tg::Body& b : g.scene.movable)
    if ((b.pose.translation().head<2>() - at.head<2>()).norm() < 1e-6)
      b.pose.translation().z() += 0.01;
}

// The paper's kitchen with the right hand's way home blocked and a plate under each of
// `plates`, the base driven to the working table, after the right arm's pick of radish 1 failed
// (once: the execution counted failed).
struct AfterAFailedPickOfRadish1 {
  explicit AfterAFailedPickOfRadish1(const std::vector<Place>& plates)
      : g([&] {
          GeometricKitchenScene scene = GeometricKitchenScene::paper(layout);
          blockTheRightHandsWayHome(scene);
          for (const Place& p : plates) plateUnder(scene, p);
          return scene;
        }()),
        world(g, layout.initialState(), 1, figures) {
    EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
    EXPECT_TRUE(world.execute(
        primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kWorkingTable)));
    EXPECT_FALSE(world.execute(primitive(PrimitiveKind::kPick, Arm::kRight, radish1)));
    EXPECT_EQ(world.failures(), 1u);
  }
  const KitchenLayout layout = KitchenLayout::paper();
  const Item radish1{ItemKind::kRadish, 0};
  GeometricKitchenScene g;
  KitchenMotionFigures figures{};
  GeometricKitchenWorld world;
};

// A pick whose arm cannot carry the item home fails (the arm would stay out over the table), and
// the item goes back down where it was picked: the state still says where it is.
TEST(GeometricKitchenWorld, APickThatCannotCarryTheItemHomeFailsAndPutsItBack) {
  AfterAFailedPickOfRadish1 after({});
  const GeometricKitchenWorld& world = after.world;
  const Item& radish1 = after.radish1;
  const Place home1{PlaceKind::kRadishHome, 0};
  EXPECT_EQ(world.state().placeOf(radish1), home1);
  EXPECT_EQ(world.state().holder(radish1), std::nullopt);
  EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
  EXPECT_LE(world.distanceFrom(radish1, home1), kRadishTolerance);
  EXPECT_FALSE(world.simulator().held("right_arm").has_value());
}

// When the item cannot go back down where it was picked, it goes down on a free aside, staging or
// dishwasher pose of the area that takes it (radish 1 on the first aside pose); the state has it
// where it stands.
TEST(GeometricKitchenWorld, APickThatCannotPutTheItemBackSetsItDownOnAnotherFreePlace) {
  const Place home1{PlaceKind::kRadishHome, 0}, aside1{PlaceKind::kAside, 0};
  AfterAFailedPickOfRadish1 after({home1});
  const GeometricKitchenWorld& world = after.world;
  const Item& radish1 = after.radish1;
  EXPECT_EQ(world.state().placeOf(radish1), aside1);
  EXPECT_EQ(world.state().holder(radish1), std::nullopt);
  EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
  EXPECT_TRUE(world.state().consistent());
  EXPECT_FALSE(world.simulator().held("right_arm").has_value());
}

// When no place lets the item go, it stays in the hand and the state says so (the pick's effect,
// what the simulator shows; the execution a failed one); the arm is out, and the next primitive
// starts by bringing it home: a drive fails with the base where it was.
TEST(GeometricKitchenWorld, APickThatCannotSetTheItemDownAnywhereLeavesItInTheHand) {
  AfterAFailedPickOfRadish1 after(
      {Place{PlaceKind::kRadishHome, 0}, Place{PlaceKind::kAside, 0}, kAside2});
  GeometricKitchenWorld& world = after.world;
  const Item& radish1 = after.radish1;
  EXPECT_EQ(world.state().holder(radish1), Arm::kRight);
  EXPECT_EQ(world.simulator().held("right_arm"), GeometricKitchenScene::bodyName(radish1));
  EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
  EXPECT_TRUE(world.state().consistent());
  const tg::Agent& base = after.g.robot->agent("base");
  const Eigen::VectorXd before = world.simulator().robotState();
  EXPECT_FALSE(
      world.execute(primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kMealTable)));
  EXPECT_EQ(world.state().base(), Area::kWorkingTable);
  EXPECT_LT((tg::jointsOf(base, world.simulator().robotState()) - tg::jointsOf(base, before))
                .cwiseAbs()
                .maxCoeff(),
            1e-6);
}

// A place whose arm cannot get back home has let go of the item on its spot: the place fails
// (the arm stays out over the furniture), the state has the item where it stands, and no
// primitive starts while an arm is out (the drive is planned on the floor plan alone): the next
// one brings the arm home first and fails, nothing moved, when it cannot.
TEST(GeometricKitchenWorld, APlaceWhoseArmCannotGetHomeFailsWithTheItemOnItsSpot) {
  const KitchenLayout layout = KitchenLayout::paper();
  GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  // A 4 mm cube beside the right hand's fingertips at home at the dishwasher, inside a finger of
  // the fully opened hand (9 cm; the retreat opens it) and 2 mm clear of the fingers as they
  // hold a glass (7.5 cm): the arm carries the glass there, and cannot go back home empty.
  const tg::Agent& right = g.robot->agent("right_arm");
  const Eigen::Isometry3d tool = rightToolAtHome(g, Area::kDishwasher);
  g.scene.fixed.push_back(
      fixedBox("beside_the_fingers", {0.004, 0.004, 0.004},
               tool.translation() + 0.0565 * (tool.linear() * right.spec.gripper->closing_axis)));
  int glass = 0;
  while (!layout.reaches(Arm::kRight, {PlaceKind::kGlassHome, glass})) ++glass;
  const Item item{ItemKind::kGlass, glass};
  const Place top{PlaceKind::kDishwasher, 0};
  KitchenMotionFigures figures{};
  GeometricKitchenWorld world(g, layout.initialState(), 1, figures);
  const auto drive = [](Area area) {
    return primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, area);
  };
  ASSERT_TRUE(world.execute(drive(Area::kMealTable)));
  ASSERT_TRUE(world.execute(primitive(PrimitiveKind::kPick, Arm::kRight, item)));
  ASSERT_TRUE(world.execute(drive(Area::kDishwasher)));
  {  // The test's premise: the hand as it holds the glass at home clears the cube, opened it does
     // not.
    const tg::PlanningContext now = tg::PlanningContext::observe(world.simulator());
    EXPECT_TRUE(now.checker()->isValid(now.state));
    Eigen::VectorXd open = now.state;
    g.robot->setGripperOpening(right, right.spec.gripper->max_opening, open);
    EXPECT_FALSE(now.checker()->isValid(open));
  }
  EXPECT_FALSE(world.execute(primitive(PrimitiveKind::kPlace, Arm::kRight, item, top)));
  EXPECT_EQ(world.failures(), 1u);
  EXPECT_EQ(world.state().placeOf(item), top);
  EXPECT_EQ(world.state().holder(item), std::nullopt);
  EXPECT_FALSE(world.simulator().held("right_arm").has_value());
  EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
  EXPECT_TRUE(world.state().consistent());
  const Eigen::VectorXd out = world.simulator().robotState();
  EXPECT_GT((tg::jointsOf(right, out) - tg::jointsOf(right, g.homeArms(out))).cwiseAbs().maxCoeff(),
            1e-3);
  // The drive does not start with the arm out.
  EXPECT_FALSE(world.execute(drive(Area::kWorkingTable)));
  EXPECT_EQ(world.failures(), 2u);
  EXPECT_EQ(world.state().base(), Area::kDishwasher);
  const tg::Agent& base = g.robot->agent("base");
  EXPECT_LT((tg::jointsOf(base, world.simulator().robotState()) - tg::jointsOf(base, out))
                .cwiseAbs()
                .maxCoeff(),
            1e-6);
  EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
}

TEST(GeometricKitchenWorld, PicksAtTheRadishesPosesLeaveEveryBlockStanding) {
  const KitchenLayout layout = KitchenLayout::paper();
  const GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  // Each radish aside and back twice, by the knowledge base's best arm for it, on a few seeds:
  // picks at the initial poses, a cabbage close behind, and at the aside poses, where the arm
  // reaches far to its side. An approach in one joint-space segment strayed up to 2 cm off its
  // line there, and a finger, 1.5 cm beside the block, toppled it (seed 3: radish 2, by the left
  // arm).
  const Item radish1{ItemKind::kRadish, 0};
  const Place aside1{PlaceKind::kAside, 0};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    KitchenMotionFigures figures{};
    GeometricKitchenWorld world(g, layout.initialState(), seed, figures);
    std::vector<Primitive> steps{
        primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kWorkingTable)};
    const auto asideAndBack = [&](Arm arm, Item radish, Place aside, Place home) {
      for (int round = 0; round < 2; ++round)
        for (const Place& to : {aside, home}) {
          steps.push_back(primitive(PrimitiveKind::kPick, arm, radish));
          steps.push_back(primitive(PrimitiveKind::kPlace, arm, radish, to));
        }
    };
    asideAndBack(Arm::kRight, radish1, aside1, {PlaceKind::kRadishHome, 0});
    asideAndBack(Arm::kLeft, kRadish2, kAside2, {PlaceKind::kRadishHome, 1});
    for (const Primitive& p : steps) {
      const bool done = world.execute(p);
      ASSERT_TRUE(world.misplaced().empty())
          << "seed " << seed << ", after " << toString(p) << ": " << world.misplaced().front();
      ASSERT_TRUE(done) << "seed " << seed << ": " << toString(p);
    }
    for (const tg::ObjectState& o : world.simulator().objectStates())
      EXPECT_GE(o.pose.linear()(2, 2), std::cos(0.05))
          << "seed " << seed << ": " << o.name << " leans more than 0.05 rad";
    EXPECT_LE(world.distanceFrom(radish1, {PlaceKind::kRadishHome, 0}), kRadishTolerance);
    EXPECT_LE(world.distanceFrom(kRadish2, {PlaceKind::kRadishHome, 1}), kRadishTolerance);
  }
}

TEST(GeometricKitchenWorld, AnItemStandingOnAnotherPlaceIsPerceivedThere) {
  const KitchenLayout layout = KitchenLayout::paper();
  GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  // Radish 2 stands on its aside pose where the state has it at its initial pose, as if knocked
  // there.
  for (tg::Body& b : g.scene.movable)
    if (b.name == GeometricKitchenScene::bodyName(kRadish2))
      b.pose.translation() = g.placePoint(kAside2) + Eigen::Vector3d(0, 0, g.block_height / 2);
  KitchenMotionFigures figures{};
  GeometricKitchenWorld world(g, layout.initialState(), 1, figures);
  EXPECT_EQ(world.state().placeOf(kRadish2), kAside2);
  EXPECT_TRUE(world.state().consistent());
  EXPECT_TRUE(world.misplaced().empty());
  // What the knowledge base perceives: cabbage 2 is free, cabbage 1 still behind its radish.
  KitchenKnowledgeBase kb(layout, world.state());
  EXPECT_FALSE(kb.obstructingRadish(1).has_value());
  EXPECT_EQ(kb.obstructingRadish(0), 0);
  // It stays perceived there after an execution.
  ASSERT_TRUE(
      world.execute(primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kWorkingTable)));
  EXPECT_EQ(world.state().placeOf(kRadish2), kAside2);
}

// `item` lies on its side on `place`, as a put back that knocked it over leaves it.
void topple(GeometricKitchenScene& g, const Item& item, const Place& place) {
  for (tg::Body& b : g.scene.movable)
    if (b.name == GeometricKitchenScene::bodyName(item)) {
      b.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
      b.pose.translation() = g.placePoint(place) + Eigen::Vector3d(0, 0, g.block_size / 2);
    }
}

TEST(GeometricKitchenWorld, ARadishToppledOnItsInitialPoseIsLostAndNoGoal) {
  const KitchenLayout layout = KitchenLayout::paper();
  GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  // Radish 2 lies on its side on its initial pose.
  const Place home{PlaceKind::kRadishHome, 1};
  topple(g, kRadish2, home);
  KitchenMotionFigures figures{};
  GeometricKitchenWorld world(g, layout.initialState(), 1, figures);
  EXPECT_EQ(world.state().placeOf(kRadish2), home) << "it keeps the place the state had";
  EXPECT_TRUE(world.state().lost(kRadish2));
  ASSERT_EQ(world.misplaced().size(), 1u);
  EXPECT_EQ(world.misplaced().front().rfind("radish2: toppled", 0), 0u) << world.misplaced()[0];
  const auto unmet = world.goalUnmet();
  EXPECT_NE(std::find(unmet.begin(), unmet.end(), "radish2 lost"), unmet.end());
  // No PDDL plan reaches a goal with radish 2 at its initial pose: nothing picks it.
  KitchenKnowledgeBase kb(layout, world.state());
  GeometricKitchenMotionPlanner motion(layout, world, figures, 1);
  const pddl::PddlTampResult r = runGbfsFfLoop(world, motion, kb);
  EXPECT_EQ(r.status, pddl::PddlTampStatus::kUnsolvable);
  EXPECT_EQ(world.executions(), 0u);
}

// A radish toppled before the robot reaches its table: TMP-IDAN, serving the first diner without a
// plan for the whole meal, drives there, and the world rights the radish as it arrives (what the
// PDDL loop, planning the whole meal from where it stands, never comes to: above); the run then
// reaches the goal with nothing lost.
TEST(GeometricKitchenWorld, TmpIdanReachesTheGoalWithARadishToppledBeforeItsTableIsReached) {
  const KitchenLayout layout = KitchenLayout::paper();
  GeometricKitchenScene g = GeometricKitchenScene::paper(layout);
  const Place home{PlaceKind::kRadishHome, 1};
  topple(g, kRadish2, home);
  KitchenMotionFigures figures{};
  GeometricKitchenWorld world(g, layout.initialState(), 4, figures);
  ASSERT_TRUE(world.state().lost(kRadish2));
  EXPECT_EQ(world.rightingsTried(), 0u) << "the robot is not at the working table";
  KitchenKnowledgeBase kb(layout, world.state());
  LearningKitchenWorld learning(world, kb);
  GeometricKitchenMotionPlanner motion(layout, world, figures, 4);
  KitchenIdanInterface tmp(learning, kb, motion);
  idan::TaskPlanner planner(idan::loadGraphSpec(defaultKitchenGraphSpec()), {100});
  const idan::TmpIdanResult r = idan::runTmpIdan(planner, tmp, 60.0);
  EXPECT_EQ(r.status, idan::NetworkStatus::kSolved);
  EXPECT_EQ(world.rightings(), 1u);
  EXPECT_TRUE(world.state().tableSet());
  EXPECT_FALSE(world.state().lost(kRadish2));
  EXPECT_TRUE(world.goalUnmet().empty()) << world.goalUnmet().front();
  EXPECT_LE(world.distanceFrom(kRadish2, home), kRadishTolerance);
}

// The robot at the working table, radish 2 lying on its side on its initial pose (as a
// neighbour's pick knocks one over): the world rights it before the planner reads the state
// (picked from above, stood on its end there), and each loop then sets the table for two with
// nothing lost, radish 2 back upright within the tolerance of its initial pose.
TEST(GeometricKitchenWorld, AToppledRadishIsRightedAndBothLoopsReachTheGoal) {
  const KitchenLayout paper = KitchenLayout::paper();
  GeometricKitchenScene g = GeometricKitchenScene::paper(paper);
  const KitchenLayout layout = geometricLayout(g, paper);
  const Place home{PlaceKind::kRadishHome, 1};
  topple(g, kRadish2, home);
  tg::setJoints(g.robot->agent("base"), g.base_poses[static_cast<std::size_t>(Area::kWorkingTable)],
                g.robot_state);
  KitchenState start = layout.initialState();
  start.apply(primitive(PrimitiveKind::kNavigate, Arm::kRight, {}, {}, Area::kWorkingTable));
  for (const bool idan : {true, false}) {
    SCOPED_TRACE(idan ? "TMP-IDAN" : "gbfs-ff");
    KitchenMotionFigures figures{};
    GeometricKitchenWorld world(g, start, 4, figures);
    EXPECT_EQ(world.rightingsTried(), 1u);
    ASSERT_EQ(world.rightings(), 1u) << "radish 2 righted when the world starts";
    EXPECT_FALSE(world.state().lost(kRadish2));
    EXPECT_EQ(world.state().placeOf(kRadish2), home);
    EXPECT_LE(world.distanceFrom(kRadish2, home), kRadishTolerance);
    EXPECT_TRUE(world.misplaced().empty()) << world.misplaced().front();
    KitchenKnowledgeBase kb(layout, world.state());
    LearningKitchenWorld learning(world, kb);
    GeometricKitchenMotionPlanner motion(layout, world, figures, 4);
    if (idan) {
      KitchenIdanInterface tmp(learning, kb, motion);
      idan::TaskPlanner planner(idan::loadGraphSpec(defaultKitchenGraphSpec()), {100});
      EXPECT_EQ(idan::runTmpIdan(planner, tmp, 60.0).status, idan::NetworkStatus::kSolved);
    } else {
      EXPECT_EQ(runGbfsFfLoop(learning, motion, kb).status, pddl::PddlTampStatus::kSolved);
    }
    EXPECT_TRUE(world.state().tableSet());
    EXPECT_TRUE(world.goalUnmet().empty()) << world.goalUnmet().front();
    for (int j = 0; j < 2; ++j)
      EXPECT_LE(world.distanceFrom({ItemKind::kRadish, j}, {PlaceKind::kRadishHome, j}),
                kRadishTolerance)
          << "radish " << j + 1;
  }
}

// Checks after every execution that the simulator has every item where the state has it, and
// keeps how far each radish at its initial pose stands from it.
struct SimulatorChecker {
  int executions = 0;
  void attach(KitchenRunConfig& config) {
    KitchenExecutionObserver meal = config.after_execution;
    config.after_execution = [this, meal](const KitchenWorld& world, const Primitive& p) {
      if (meal) meal(world, p);
      check(world, p);
    };
  }
  void check(const KitchenWorld& world, const Primitive& p) {
    ++executions;
    const auto* g = dynamic_cast<const GeometricKitchenWorld*>(&world);
    ASSERT_NE(g, nullptr) << "not the geometric world";
    const auto misplaced = g->misplaced();
    EXPECT_TRUE(misplaced.empty())
        << "after " << toString(p) << ": " << misplaced.front() << " is not where the state has it";
    for (int j = 0; j < world.state().radishes(); ++j) {
      const Place home{PlaceKind::kRadishHome, j};
      if (world.state().placeOf({ItemKind::kRadish, j}) == home)
        last_radish_offset[j] = g->distanceFrom({ItemKind::kRadish, j}, home);
    }
  }
  double last_radish_offset[2] = {0.0, 0.0};
};

KitchenRunConfig geometricConfig() {
  KitchenRunConfig c;
  c.world = WorldKind::kGeometric;
  c.diners = 2;
  // A seed whose runs meet no knocked item (docs/kitchen.md: some seeds topple a cabbage).
  c.seed = 4;
  c.time_limit_s = 60.0;
  return c;
}

void expectTableSetInTheSimulator(const KitchenRun& run, const SimulatorChecker& sim) {
  EXPECT_EQ(run.record.world, WorldKind::kGeometric);
  EXPECT_EQ(run.plates_set, 2);
  EXPECT_EQ(run.executions_with_misplaced_items, 0u);
  EXPECT_EQ(static_cast<std::size_t>(sim.executions), run.record.executions);
  for (int j = 0; j < 2; ++j)
    EXPECT_LE(sim.last_radish_offset[j], kRadishTolerance) << "radish " << j + 1;
  // The base planned its drives.
  EXPECT_GT(run.agents[static_cast<std::size_t>(Agent::kBase)].attempts, 0u);
}

TEST(GeometricKitchen, TmpIdanSetsThePapersTableForTwo) {
  KitchenRunConfig c = geometricConfig();
  MealChecker meal(c);
  SimulatorChecker sim;
  sim.attach(c);
  KitchenState final_state(1, 0);
  const KitchenRun run = runKitchenIdan(c, &final_state);
  ASSERT_EQ(run.record.status, RunStatus::kSolved) << run.record.execution_failures;
  meal.finish(final_state);
  expectTableSetInTheSimulator(run, sim);
  EXPECT_GT(run.agents[static_cast<std::size_t>(Agent::kRightArm)].attempts, 0u);
  EXPECT_GT(run.record.mp_time_s, 0.0);
}

TEST(GeometricKitchen, TmpIdanWithTheFoldedGraphSetsThePapersTableForTwo) {
  KitchenRunConfig c = geometricConfig();
  c.graph_spec = foldedKitchenGraphSpec();
  MealChecker meal(c);
  SimulatorChecker sim;
  sim.attach(c);
  KitchenState final_state(1, 0);
  const KitchenRun run = runKitchenIdan(c, &final_state);
  ASSERT_EQ(run.record.status, RunStatus::kSolved) << run.record.execution_failures;
  meal.finish(final_state);
  expectTableSetInTheSimulator(run, sim);
  EXPECT_EQ(run.record.planner_options.at("graph"), "kitchen_folded");
  EXPECT_GE(run.record.depth, 6u) << "three graphs per serving whose cabbage is behind a radish";
}

TEST(GeometricKitchen, ThePddlLoopSetsThePapersTableForTwo) {
  KitchenRunConfig c = geometricConfig();
  MealChecker meal(c);
  SimulatorChecker sim;
  sim.attach(c);
  PddlPlannerConfig planner = *parsePddlPlannerName("gbfs-ff");
  planner.time_limit_s = 60.0;
  KitchenState final_state(1, 0);
  const KitchenRun run = runKitchenPddl(c, planner, &final_state);
  ASSERT_EQ(run.record.status, RunStatus::kSolved) << run.record.execution_failures;
  meal.finish(final_state);
  expectTableSetInTheSimulator(run, sim);
}

}  // namespace
}  // namespace tamp::domains::kitchen

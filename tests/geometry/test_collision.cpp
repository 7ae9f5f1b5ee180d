// Collision checking: one suite written once and run against FCL and Bullet (typed tests), and
// an agreement test between the two backends over 10,000 random Panda states.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "tamp/geometry/collision/bullet/bullet_collision_checker.h"
#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/collision/fcl/fcl_collision_checker.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tg = tamp::geometry;

namespace {

const std::string kRobots = std::string(TAMP_DOMAINS_DIR) + "/robots";

// A toy arm whose answers are easy to compute by hand: a 0.2 m base cube at the origin, a joint
// about y at height 0.3 carrying a small sphere (link1) and, 0.3 m further along x, a sphere of
// radius 0.05 (link2, fixed to link1). At angle t link2's centre is at
// (0.3 cos t, 0, 0.3 - 0.3 sin t): inside the base cube at t = pi/2, free at t = 0.
const char* kToyUrdf = R"(<robot name="toy">
  <link name="base"><collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
  <link name="link1"><collision><geometry><sphere radius="0.03"/></geometry></collision></link>
  <link name="link2"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="fixed"><parent link="link1"/><child link="link2"/><origin xyz="0.3 0 0"/></joint>
  <joint name="jt" type="fixed"><parent link="link2"/><child link="tool"/></joint>
</robot>)";

std::shared_ptr<const tg::RobotModel> toyRobot() {
  return tg::RobotModel::loadString(kToyUrdf, "toy.urdf", {{"arm", "base", "tool", {}}});
}

Eigen::VectorXd angle(double t) {
  return Eigen::VectorXd::Constant(1, t);
}

tg::CollisionObject sphereAt(const std::string& name, const Eigen::Vector3d& p, double r) {
  tg::CollisionObject o{name, tg::Shape::sphere(r), Eigen::Isometry3d::Identity()};
  o.pose.translation() = p;
  return o;
}

template <typename Checker>
class CollisionSuite : public ::testing::Test {
 protected:
  static std::unique_ptr<tg::CollisionChecker> make(const tg::CollisionWorld& w) {
    return std::make_unique<Checker>(w);
  }
  tg::CollisionWorld toyWorld() const {
    tg::CollisionWorld w;
    w.robot = toyRobot();
    return w;
  }
};

using Backends = ::testing::Types<tg::FclCollisionChecker, tg::BulletCollisionChecker>;
TYPED_TEST_SUITE(CollisionSuite, Backends);

}  // namespace

TYPED_TEST(CollisionSuite, SelfCollisionOfNonAdjacentLinks) {
  auto c = this->make(this->toyWorld());
  EXPECT_TRUE(c->isValid(angle(0.0)));
  EXPECT_FALSE(c->isValid(angle(M_PI / 2)));  // link2 inside the base cube
  // t = 1.2: centre (0.109, 0, 0.020), 9 mm outside the cube's x face: touching (radius 0.05).
  // t = 0.6: centre (0.248, 0, 0.131), 0.15 from the cube's nearest edge: free.
  EXPECT_FALSE(c->isValid(angle(1.2)));
  EXPECT_TRUE(c->isValid(angle(0.6)));
  const auto pairs = c->collidingPairs(angle(M_PI / 2));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], std::make_pair(std::string("base"), std::string("link2")));
  EXPECT_EQ(c->checkCount(), 4u);
}

TYPED_TEST(CollisionSuite, ObstaclesAndEarlyAnswers) {
  tg::CollisionWorld w = this->toyWorld();
  w.obstacles.push_back(
      sphereAt("ball", Eigen::Vector3d(0.3, 0.0, 0.3), 0.02));  // on link2 at t = 0
  w.obstacles.push_back(sphereAt("far", Eigen::Vector3d(3.0, 3.0, 3.0), 0.5));
  auto c = this->make(w);
  EXPECT_FALSE(c->isValid(angle(0.0)));
  EXPECT_TRUE(c->isValid(angle(-0.5)));
  const auto pairs = c->collidingPairs(angle(0.0));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].second, "ball");
  // Gap of 1 cm between the ball and link2: free; 1 cm padding closes it.
  w.obstacles[0] = sphereAt("ball", Eigen::Vector3d(0.3 + 0.05 + 0.02 + 0.01, 0.0, 0.3), 0.02);
  EXPECT_TRUE(this->make(w)->isValid(angle(0.0)));
  w.padding = 0.015;
  EXPECT_FALSE(this->make(w)->isValid(angle(0.0)));
}

TYPED_TEST(CollisionSuite, AllowedPairsAreSkipped) {
  tg::CollisionWorld w = this->toyWorld();
  w.obstacles.push_back(sphereAt("ball", Eigen::Vector3d(0.3, 0.0, 0.3), 0.02));
  w.allowed.allow("ball", "link2");
  w.allowed.allow("base", "link2");
  auto c = this->make(w);
  EXPECT_TRUE(c->isValid(angle(0.0)));
  EXPECT_TRUE(c->isValid(angle(M_PI / 2)));
}

TYPED_TEST(CollisionSuite, StaticLinksIgnoreObstacles) {
  tg::CollisionWorld w = this->toyWorld();
  w.obstacles.push_back(sphereAt("under_base", Eigen::Vector3d(0, 0, -0.1), 0.05));
  EXPECT_TRUE(this->make(w)->isValid(angle(0.0)));
}

TYPED_TEST(CollisionSuite, HeldObjectMovesWithTheLink) {
  tg::CollisionWorld w = this->toyWorld();
  // A box around link2 at t = 0 (so it touches link2: allowed, the gripper holds it).
  tg::CollisionObject held{"cup", tg::Shape::box(0.12, 0.12, 0.12), Eigen::Isometry3d::Identity()};
  held.pose.translation() = Eigen::Vector3d(0.3, 0, 0.3);
  w.obstacles.push_back(held);
  w.obstacles.push_back(sphereAt("post", Eigen::Vector3d(0.0, 0.0, 0.7), 0.05));
  auto before = this->make(w);
  EXPECT_FALSE(before->isValid(angle(0.0)));  // as an obstacle it collides with link2
  w.attach("cup", w.robot->agent("arm"), angle(0.0));
  ASSERT_EQ(w.attached.size(), 1u);
  auto c = this->make(w);
  EXPECT_TRUE(c->isValid(angle(0.0)));
  // At t = -pi/2 link2 is at (0, 0, 0.6): the link clears the post (gap 0), the cup does not.
  EXPECT_FALSE(c->isValid(angle(-M_PI / 2)));
  EXPECT_TRUE(c->isValid(angle(-M_PI / 4)));
  w.detach("cup", angle(-M_PI / 4));
  auto after = this->make(w);
  EXPECT_TRUE(after->isValid(angle(-M_PI / 2 + 0.3)));
  EXPECT_FALSE(after->isValid(angle(-M_PI / 4)));  // the cup left where it was put collides
  EXPECT_THROW(w.attach("nothing", w.robot->agent("arm"), angle(0.0)), tg::GeometryError);
}

TYPED_TEST(CollisionSuite, PandaInScene) {
  auto robot = tg::loadRobot("panda", kRobots);
  tg::TableSceneOptions o;
  o.object_count = 20;
  o.seed = 4;
  o.reach = {{Eigen::Vector3d(0, 0, 0.333), 0.8}};
  const tg::Scene scene = tg::generateTableScene(o);
  const tg::CollisionWorld w =
      tg::CollisionWorld::fromScene(robot, Eigen::Isometry3d::Identity(), scene);
  auto c = this->make(w);
  Eigen::VectorXd up = robot->defaultState();  // arm straight up: clear of the table
  EXPECT_TRUE(c->isValid(up));
  // Search a shoulder/elbow pair that puts the TCP 5 cm into the table (FK decides, not a guess).
  Eigen::VectorXd down = up;
  bool found = false;
  const int tcp = *robot->linkIndex("panda_hand_tcp");
  for (double j6 : {1.57, 0.5, 2.5, 3.5}) {
    for (double j2 = 0.0; j2 <= 1.76 && !found; j2 += 0.05) {
      for (double j4 = -0.1; j4 >= -3.0 && !found; j4 -= 0.05) {
        down[1] = j2;
        down[3] = j4;
        down[5] = j6;
        const Eigen::Vector3d p = robot->linkPose(down, tcp).translation();
        found = p.z() < -0.05 && p.x() > 0.3 && p.x() < 0.8 && std::abs(p.y()) < 0.1;
      }
    }
    if (found) break;
  }
  ASSERT_TRUE(found);
  EXPECT_FALSE(c->isValid(down));
  bool names_table = false;
  for (const auto& [a, b] : c->collidingPairs(down)) names_table |= b == "table";
  EXPECT_TRUE(names_table);
  EXPECT_TRUE(c->collidingPairs(up).empty());
  auto copy = c->clone();
  EXPECT_EQ(copy->isValid(down), c->isValid(down));
  EXPECT_EQ(copy->backendName(), c->backendName());
}

TEST(CollisionAgreement, FclAndBulletAgreeOutsideAContactMargin) {
  // Disagreements are allowed only within kMargin of contact: for each one, FCL with the robot
  // grown by kMargin must report a collision and FCL with it shrunk by kMargin must not.
  constexpr double kMargin = 0.005;
  constexpr int kStates = 10000;
  auto robot = tg::loadRobot("panda", kRobots);
  tg::TableSceneOptions o;
  o.object_count = 20;
  o.seed = 9;
  o.reach = {{Eigen::Vector3d(0, 0, 0.333), 0.8}};
  tg::CollisionWorld w = tg::CollisionWorld::fromScene(robot, Eigen::Isometry3d::Identity(),
                                                       tg::generateTableScene(o));
  tg::FclCollisionChecker fcl(w);
  tg::BulletCollisionChecker bullet(w);
  w.padding = kMargin;
  tg::FclCollisionChecker grown(w);
  w.padding = -kMargin;
  tg::FclCollisionChecker shrunk(w);
  std::mt19937_64 rng(2026);
  int disagreements = 0;
  int invalid = 0;
  for (int i = 0; i < kStates; ++i) {
    Eigen::VectorXd q(robot->variableCount());
    for (int v = 0; v < q.size(); ++v)
      q[v] =
          std::uniform_real_distribution<double>(robot->lowerLimit(v), robot->upperLimit(v))(rng);
    const bool a = fcl.isValid(q);
    const bool b = bullet.isValid(q);
    invalid += a ? 0 : 1;
    if (a == b) continue;
    ++disagreements;
    EXPECT_FALSE(grown.isValid(q)) << "state " << i << ": disagreement farther than the margin";
    EXPECT_TRUE(shrunk.isValid(q)) << "state " << i << ": disagreement deeper than the margin";
  }
  // Both answers occur often, so the comparison means something.
  EXPECT_GT(invalid, kStates / 10);
  EXPECT_LT(invalid, kStates * 9 / 10);
  EXPECT_LT(disagreements, kStates / 100);
  std::cout << "[ info ] " << disagreements << " disagreements, " << invalid << " invalid of "
            << kStates << " states\n";
}

TEST(FclDistance, MatchesTheGapOfTwoSpheres) {
  tg::CollisionWorld w;
  w.robot = toyRobot();
  // link2's sphere (r 0.05) at (0.3, 0, 0.3) for t = 0; a ball of r 0.02 whose surface is 7 cm
  // away.
  w.obstacles.push_back(sphereAt("ball", Eigen::Vector3d(0.3 + 0.05 + 0.07 + 0.02, 0, 0.3), 0.02));
  tg::FclCollisionChecker c(w);
  const std::optional<double> d = c.distance(angle(0.0));
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 0.07, 1e-6);  // the base cube is farther: 0.3 - 0.1 - 0.05 from link2
  EXPECT_EQ(*c.distance(angle(M_PI / 2)), 0.0);  // in self-collision
  EXPECT_FALSE(tg::BulletCollisionChecker(w).distance(angle(0.0)).has_value());  // not offered
}

TEST(OtherRobots, AnotherPandaIsAnObstacleAtItsConfiguration) {
  auto panda = tg::loadRobot("panda", kRobots);
  // Robot B stands 0.9 m in front of A, facing it (yaw pi).
  Eigen::Isometry3d b_base = Eigen::Isometry3d::Identity();
  b_base.translation() = Eigen::Vector3d(0.9, 0, 0);
  b_base.rotate(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  tg::CollisionWorld w;
  w.robot = panda;
  w.allowSelfCollisionsAt(panda->defaultState());
  tg::FclCollisionChecker alone(w);
  // Shoulder pitched forward, elbow a little bent: a self-collision-free state whose tool
  // reaches past the middle (x > 0.45) at y = 0, where B's tool then is too.
  Eigen::VectorXd reach = panda->defaultState();
  bool found = false;
  for (double j2 = 0.8; j2 <= 1.7 && !found; j2 += 0.1) {
    for (double j4 = -0.07; j4 >= -1.5 && !found; j4 -= 0.1) {
      reach[1] = j2;
      reach[3] = j4;
      const Eigen::Vector3d tip =
          panda->linkPose(reach, *panda->linkIndex("panda_hand_tcp")).translation();
      found = tip.x() > 0.45 && tip.z() > 0.1 && alone.isValid(reach);
    }
  }
  ASSERT_TRUE(found);
  w.addRobotObstacles(*panda, b_base, reach, "b_");  // B reaches towards A the same way
  ASSERT_EQ(w.obstacles.size(), 13u);                // every collision shape of B
  tg::FclCollisionChecker with_b(w);
  EXPECT_FALSE(with_b.isValid(reach));
  tg::CollisionWorld w2;
  w2.robot = panda;
  w2.allowed = w.allowed;
  w2.addRobotObstacles(*panda, b_base, panda->defaultState(), "b_");  // B upright: out of the way
  EXPECT_TRUE(tg::FclCollisionChecker(w2).isValid(reach));
}

TEST(SrdfPairs, ADisabledPairIsNotCheckedAndTheOthersStillAre) {
  // The toy arm at pi/2 has link2 inside the base cube. Disabling (link2, base) makes that state
  // valid; disabling another pair does not.
  const std::vector<tg::AgentSpec> agents{{"arm", "base", "tool", {}}};
  const auto listed = tg::RobotModel::loadString(kToyUrdf, "toy.urdf", agents, {{"link2", "base"}});
  const auto other = tg::RobotModel::loadString(kToyUrdf, "toy.urdf", agents, {{"link1", "link2"}});
  EXPECT_TRUE(listed->collisionDisabled(*listed->linkIndex("base"), *listed->linkIndex("link2")));
  EXPECT_FALSE(other->collisionDisabled(*other->linkIndex("base"), *other->linkIndex("link2")));
  for (tg::CollisionBackend backend : {tg::CollisionBackend::Fcl, tg::CollisionBackend::Bullet}) {
    SCOPED_TRACE(std::string(tg::collisionBackendName(backend)));
    tg::CollisionWorld w_listed, w_other;
    w_listed.robot = listed;
    w_other.robot = other;
    EXPECT_TRUE(tg::makeCollisionChecker(w_listed, backend)->isValid(angle(M_PI / 2)));
    EXPECT_TRUE(
        tg::makeCollisionChecker(w_listed, backend)->collidingPairs(angle(M_PI / 2)).empty());
    EXPECT_FALSE(tg::makeCollisionChecker(w_other, backend)->isValid(angle(M_PI / 2)));
    EXPECT_TRUE(tg::makeCollisionChecker(w_other, backend)->isValid(angle(0.0)));
  }
}

TEST(SrdfPairs, BaxterDropsExactlyTheDisabledPairsFromItsSelfContacts) {
  // The same URDF with and without the SRDF's disabled pairs, in random states: without them the
  // wrist and the upper forearm cylinders do overlap (so disabling them changes answers); with
  // them each backend reports exactly the other self contacts, and some of those remain (self
  // collision is still checked for the pairs the SRDF does not list).
  const auto with = tg::loadRobot("baxter", kRobots);
  const auto without = tg::RobotModel::loadFile(kRobots + "/baxter.urdf", {});
  tg::CollisionWorld w_with, w_without;
  w_with.robot = with;
  w_without.robot = without;
  using PairSet = std::set<std::pair<std::string, std::string>>;
  const auto normalized = [](const std::vector<std::pair<std::string, std::string>>& pairs) {
    PairSet out;
    for (const auto& [a, b] : pairs) out.emplace(std::min(a, b), std::max(a, b));
    return out;
  };
  for (tg::CollisionBackend backend : {tg::CollisionBackend::Fcl, tg::CollisionBackend::Bullet}) {
    SCOPED_TRACE(std::string(tg::collisionBackendName(backend)));
    const auto raw = tg::makeCollisionChecker(w_without, backend);
    const auto srdf = tg::makeCollisionChecker(w_with, backend);
    std::mt19937_64 rng(7);
    int wrist_forearm = 0, unlisted = 0;
    for (int i = 0; i < 400; ++i) {
      Eigen::VectorXd q(with->variableCount());
      for (int v = 0; v < with->variableCount(); ++v)
        q[v] =
            std::uniform_real_distribution<double>(with->lowerLimit(v), with->upperLimit(v))(rng);
      PairSet expected;
      for (const auto& [a, b] : normalized(raw->collidingPairs(q))) {
        wrist_forearm += a == "left_upper_forearm" && b == "left_wrist";
        if (!with->collisionDisabled(*with->linkIndex(a), *with->linkIndex(b)))
          expected.emplace(a, b);
      }
      unlisted += !expected.empty();
      EXPECT_EQ(normalized(srdf->collidingPairs(q)), expected) << "state " << i;
      EXPECT_EQ(srdf->isValid(q), expected.empty()) << "state " << i;
    }
    EXPECT_GT(wrist_forearm, 0);
    EXPECT_GT(unlisted, 0);
  }
}

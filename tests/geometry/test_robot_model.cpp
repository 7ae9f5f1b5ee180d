// Robot models: loading, FK against hand-computed poses (ROBOTS.md), KDL agreement, IK round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/robot/robot_model.h"

namespace tg = tamp::geometry;

namespace {

const std::string kRobots = std::string(TAMP_DOMAINS_DIR) + "/robots";

Eigen::Vector3d tipPosition(const tg::RobotModel& m, const std::string& link,
                            const Eigen::VectorXd& q) {
  return m.linkPose(q, *m.linkIndex(link)).translation();
}

Eigen::VectorXd randomState(const tg::RobotModel& m, std::mt19937_64& rng) {
  Eigen::VectorXd q(m.variableCount());
  for (int v = 0; v < m.variableCount(); ++v) {
    std::uniform_real_distribution<double> d(m.lowerLimit(v), m.upperLimit(v));
    q[v] = d(rng);
  }
  return q;
}

}  // namespace

TEST(RobotModel, PandaStructure) {
  auto m = tg::loadRobot("panda", kRobots);
  EXPECT_EQ(m->variableCount(), 9);  // 7 arm joints + 2 fingers
  const tg::Agent& arm = m->agent("arm");
  EXPECT_EQ(arm.variables.size(), 7u);
  EXPECT_EQ(arm.chain->dof(), 7);
  // Capsules written as cylinder + two spheres are fused back into one capsule per link.
  const tg::Link& link1 = m->links()[*m->linkIndex("panda_link1")];
  ASSERT_EQ(link1.collisions.size(), 1u);
  EXPECT_EQ(link1.collisions[0].shape.type, tg::ShapeType::Capsule);
  EXPECT_NEAR(link1.collisions[0].shape.length, 0.283, 1e-9);
  EXPECT_EQ(m->links()[*m->linkIndex("panda_link5")].collisions.size(), 2u);
  EXPECT_TRUE(m->isStaticLink(*m->linkIndex("panda_link0")));
  EXPECT_FALSE(m->isStaticLink(*m->linkIndex("panda_link1")));
  EXPECT_NEAR(m->lowerLimit(*m->variableIndex("panda_joint4")), -3.0718, 1e-12);
}

TEST(RobotModel, PandaFkMatchesHandComputedPoses) {
  auto m = tg::loadRobot("panda", kRobots);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m->variableCount());
  // ROBOTS.md: flange at (0.088, 0, 0.926) at q = 0 (joint 4 and 6 limits exclude 0, FK does not).
  EXPECT_TRUE(tipPosition(*m, "panda_link8", q).isApprox(Eigen::Vector3d(0.088, 0, 0.926), 1e-9));
  // By hand: at q = 0 the twists of joints 2..7 (-pi/2, +pi/2, +pi/2, -pi/2, +pi/2, +pi/2 about x)
  // leave the flange z axis pointing down; the TCP is 0.1034 further along it.
  const Eigen::Isometry3d flange = m->linkPose(q, *m->linkIndex("panda_link8"));
  const Eigen::Vector3d tcp = tipPosition(*m, "panda_hand_tcp", q);
  EXPECT_TRUE(tcp.isApprox(flange.translation() + 0.1034 * flange.linear().col(2), 1e-9));
  EXPECT_NEAR(flange.linear().col(2).z(), -1.0, 1e-9);  // by hand: flange z points down at q = 0
  // Joint 1 at +pi/2 turns the whole arm about world z: flange at (0, 0.088, 0.926).
  q[*m->variableIndex("panda_joint1")] = M_PI / 2;
  EXPECT_TRUE(tipPosition(*m, "panda_link8", q).isApprox(Eigen::Vector3d(0, 0.088, 0.926), 1e-9));
  // Joint 2 at +pi/2 (shoulder pitched forward): by hand, link3 origin leaves (0,0,0.333) along
  // +x by 0.316 -> (0.316, 0, 0.333).
  q.setZero();
  q[*m->variableIndex("panda_joint2")] = M_PI / 2;
  EXPECT_TRUE(tipPosition(*m, "panda_link3", q).isApprox(Eigen::Vector3d(0.316, 0, 0.333), 1e-9));
}

TEST(RobotModel, BaxterFkMatchesRobotsMd) {
  auto m = tg::loadRobot("baxter", kRobots);
  EXPECT_EQ(m->agent("left_arm").variables.size(), 7u);
  EXPECT_EQ(m->agent("right_arm").variables.size(), 7u);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m->variableCount());
  // ROBOTS.md: left_hand at (0.798, 0.993, 0.321) at q = 0 (3 decimals given); right mirrored.
  EXPECT_LT((tipPosition(*m, "left_hand", q) - Eigen::Vector3d(0.798, 0.993, 0.321)).norm(), 1e-3);
  EXPECT_LT((tipPosition(*m, "right_hand", q) - Eigen::Vector3d(0.798, -0.993, 0.321)).norm(),
            1e-3);
}

TEST(RobotModel, Pr2FkMatchesRobotsMd) {
  auto m = tg::loadRobot("pr2", kRobots);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m->variableCount());
  // ROBOTS.md: r_gripper_tool_frame at (0.951, -0.188, 0.791) in base_footprint at q = 0.
  EXPECT_LT(
      (tipPosition(*m, "r_gripper_tool_frame", q) - Eigen::Vector3d(0.951, -0.188, 0.791)).norm(),
      1e-3);
  // The planar base moves everything: x += 1, yaw = pi/2 -> tool at (1 + 0.188, 0.951, 0.791).
  q[*m->variableIndex("base_x_joint")] = 1.0;
  q[*m->variableIndex("base_theta_joint")] = M_PI / 2;
  EXPECT_LT(
      (tipPosition(*m, "r_gripper_tool_frame", q) - Eigen::Vector3d(1.188, 0.951, 0.791)).norm(),
      1e-3);
  // Torso lift raises the arms by the joint value.
  q.setZero();
  q[*m->variableIndex("torso_lift_joint")] = 0.2;
  EXPECT_NEAR(tipPosition(*m, "l_gripper_tool_frame", q).z(), 0.991, 1e-3);
  EXPECT_EQ(m->agent("base").variables.size(), 3u);
}

TEST(RobotModel, TreeFkAgreesWithKdlChain) {
  std::mt19937_64 rng(7);
  for (const std::string name : {"panda", "baxter", "pr2"}) {
    auto m = tg::loadRobot(name, kRobots);
    for (const tg::Agent& a : m->agents()) {
      for (int i = 0; i < 50; ++i) {
        const Eigen::VectorXd q = randomState(*m, rng);
        const Eigen::VectorXd qa = tg::jointsOf(a, q);
        const Eigen::Isometry3d tree =
            m->linkPose(q, a.base_link).inverse() * m->linkPose(q, a.tip_link);
        const Eigen::Isometry3d kdl = a.chain->forward(qa);
        EXPECT_TRUE(tree.isApprox(kdl, 1e-9)) << name << " " << a.spec.name;
      }
    }
  }
}

TEST(RobotModel, IkRoundTripsWithinLimits) {
  std::mt19937_64 rng(11);
  for (const std::string name : {"panda", "baxter", "pr2"}) {
    auto m = tg::loadRobot(name, kRobots);
    for (const tg::Agent& a : m->agents()) {
      int solved = 0;
      constexpr int kTrials = 30;
      for (int i = 0; i < kTrials; ++i) {
        const Eigen::VectorXd q = randomState(*m, rng);
        const Eigen::VectorXd qa = tg::jointsOf(a, q);
        const Eigen::Isometry3d target = a.chain->forward(qa);
        const tg::IkResult r = a.chain->inverse(target, Eigen::VectorXd(), rng);
        if (!r.solution) continue;
        ++solved;
        const Eigen::VectorXd& s = *r.solution;
        EXPECT_TRUE((s.array() >= a.chain->lower().array() - 1e-9).all());
        EXPECT_TRUE((s.array() <= a.chain->upper().array() + 1e-9).all());
        const Eigen::Isometry3d reached = a.chain->forward(s);
        EXPECT_LT((reached.translation() - target.translation()).norm(), 1e-4);
      }
      // Every target is reachable by construction; restarts should find nearly all of them.
      EXPECT_GE(solved, kTrials - 1) << name << " " << a.spec.name;
    }
  }
}

TEST(RobotModel, IkReportsUnreachableTarget) {
  auto m = tg::loadRobot("panda", kRobots);
  const tg::Agent& a = m->agent("arm");
  std::mt19937_64 rng(3);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0, 0.5);  // beyond the 0.855 m reach
  tg::IkOptions opt;
  opt.max_attempts = 5;
  const tg::IkResult r = a.chain->inverse(far, Eigen::VectorXd(), rng, opt);
  EXPECT_FALSE(r.solution.has_value());
  EXPECT_EQ(r.attempts, 5);
}

TEST(RobotModel, GripperOpening) {
  auto m = tg::loadRobot("baxter", kRobots);
  const tg::Agent& a = m->agent("left_arm");
  Eigen::VectorXd q = m->defaultState();
  m->setGripperOpening(a, 0.036, q);  // closed gap 0.016 -> each finger 0.01
  for (int v : a.gripper_variables) EXPECT_NEAR(q[v], 0.01, 1e-12);
  m->setGripperOpening(a, 1.0, q);  // clamped to the stroke
  for (int v : a.gripper_variables) EXPECT_NEAR(q[v], 0.020833, 1e-12);
}

TEST(RobotModelErrors, BadUrdfGivesClearError) {
  const std::vector<tg::AgentSpec> none;
  try {
    tg::RobotModel::loadString(
        "<robot name='x'><link name='a'/><joint name='j' type='revolute'>"
        "<parent link='a'/><child link='b'/></joint></robot>",
        "bad.urdf", none);
    FAIL() << "expected GeometryError";
  } catch (const tg::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.urdf"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tg::RobotModel::loadString("not xml at all", "junk.urdf", none), tg::GeometryError);
  EXPECT_THROW(tg::RobotModel::loadFile("/nonexistent/robot.urdf", none), tg::GeometryError);
  try {
    tg::RobotModel::loadString(
        "<robot name='x'><link name='a'><collision><geometry><mesh "
        "filename='m.stl'/></geometry></collision></link></robot>",
        "mesh.urdf", none);
    FAIL() << "expected GeometryError";
  } catch (const tg::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.urdf: link 'a'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tg::loadRobot("panda", kRobots).get()->agent("left_arm"), tg::GeometryError);
  try {
    tg::RobotModel::loadFile(kRobots + "/panda.urdf", {{"arm", "panda_link0", "no_such_link", {}}});
    FAIL() << "expected GeometryError";
  } catch (const tg::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_link"), std::string::npos) << e.what();
  }
}

TEST(RobotModel, BaxterDisablesTheForearmWristHandPairsOfItsSrdf) {
  const auto m = tg::loadRobot("baxter", kRobots);
  const auto link = [&](const std::string& n) { return *m->linkIndex(n); };
  const std::vector<std::pair<std::string, std::string>> srdf{
      {"lower_elbow", "lower_forearm"}, {"lower_elbow", "wrist"},  {"upper_forearm", "wrist"},
      {"lower_elbow", "hand"},          {"upper_forearm", "hand"}, {"lower_forearm", "hand"}};
  int disabled = 0;
  for (std::size_t a = 0; a < m->links().size(); ++a)
    for (std::size_t b = 0; b < m->links().size(); ++b)
      disabled += m->collisionDisabled(static_cast<int>(a), static_cast<int>(b));
  EXPECT_EQ(disabled, 2 * 2 * static_cast<int>(srdf.size()));  // both sides, both orders
  for (const std::string side : {"left", "right"}) {
    for (const auto& [a, b] : srdf) {
      EXPECT_TRUE(m->collisionDisabled(link(side + "_" + a), link(side + "_" + b))) << a << b;
      EXPECT_TRUE(m->collisionDisabled(link(side + "_" + b), link(side + "_" + a))) << b << a;
    }
    EXPECT_FALSE(m->collisionDisabled(link(side + "_upper_shoulder"), link(side + "_wrist")));
    EXPECT_FALSE(m->collisionDisabled(link(side + "_hand"), link(side + "_gripper_base")));
  }
  EXPECT_FALSE(m->collisionDisabled(link("left_wrist"), link("right_wrist")));
  EXPECT_FALSE(m->collisionDisabled(link("left_hand"), link("right_lower_forearm")));
}

TEST(RobotModelErrors, DisabledPairWithAnUnknownLinkNamesIt) {
  try {
    tg::RobotModel::loadFile(kRobots + "/panda.urdf", {}, {{"panda_link1", "no_such_link"}});
    FAIL() << "expected GeometryError";
  } catch (const tg::GeometryError& e) {
    EXPECT_NE(std::string(e.what()).find("panda.urdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(panda_link1, no_such_link)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(tg::RobotModel::loadFile(kRobots + "/panda.urdf", {}, {{"nope", "panda_link1"}}),
               tg::GeometryError);
}

TEST(RobotModel, ATeamIsEachCopyAtItsBaseWithItsOwnAgent) {
  const auto panda = tg::loadRobot("panda", kRobots);
  Eigen::Isometry3d b1 = Eigen::Isometry3d::Identity(), b2 = Eigen::Isometry3d::Identity();
  b1.translation() = Eigen::Vector3d(0.25, -0.15, 0.0);
  b1.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b2.translation() = Eigen::Vector3d(0.25, 0.65, 0.1);
  b2.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto team = tg::loadRobotTeam("panda", kRobots, {{"robot1", b1}, {"robot2", b2}});
  EXPECT_EQ(team->variableCount(), 2 * panda->variableCount());
  ASSERT_EQ(team->agents().size(), 2u);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q1 = randomState(*panda, rng), q2 = randomState(*panda, rng);
    Eigen::VectorXd q = team->defaultState();
    const tg::Agent& r1 = team->agent("robot1");
    const tg::Agent& r2 = team->agent("robot2");
    tg::setJoints(r1, tg::jointsOf(panda->agent("arm"), q1), q);
    tg::setJoints(r2, tg::jointsOf(panda->agent("arm"), q2), q);
    // Each copy's tool is the single Panda's, moved by its base; the other copy's joints do not
    // move it.
    const auto tool = [&](const tg::RobotModel& m, const std::string& link,
                          const Eigen::VectorXd& s) { return m.linkPose(s, *m.linkIndex(link)); };
    EXPECT_TRUE((b1 * tool(*panda, "panda_hand_tcp", q1))
                    .isApprox(tool(*team, "robot1_panda_hand_tcp", q), 1e-9));
    EXPECT_TRUE((b2 * tool(*panda, "panda_hand_tcp", q2))
                    .isApprox(tool(*team, "robot2_panda_hand_tcp", q), 1e-9));
    // The chains of the agents are the Panda's (IK works in each base's frame).
    EXPECT_EQ(r1.chain->dof(), 7);
  }
  // The agents' links are their own copies only.
  std::size_t of_r1 = 0;
  for (int l : tg::agentLinks(*team, team->agent("robot1"))) {
    EXPECT_EQ(team->links()[l].name.rfind("robot1_", 0), 0u) << team->links()[l].name;
    ++of_r1;
  }
  EXPECT_EQ(of_r1, panda->links().size());
  EXPECT_THROW(tg::loadRobotTeam("panda", kRobots, {{"a", b1}, {"a", b2}}), tg::GeometryError);
  EXPECT_THROW(tg::loadRobotTeam("panda", kRobots, {}), tg::GeometryError);
  EXPECT_THROW(tg::loadRobotTeam("nosuch", kRobots, {{"a", b1}}), tg::GeometryError);
}

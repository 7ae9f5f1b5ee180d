// Scenes: JSON round trip, validation errors naming the field, the seeded table generator.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/scene/scene_json.h"
#include "tamp/geometry/scene/table_scene_generator.h"
#include "tamp/geometry/skills/store.h"

namespace tg = tamp::geometry;

namespace {

std::string errorOf(const std::string& json) {
  try {
    tg::sceneFromJson(json, "s.json");
  } catch (const tg::GeometryError& e) {
    return e.what();
  }
  return "";
}

tg::TableSceneOptions pandaTable(int n, std::uint64_t seed) {
  tg::TableSceneOptions o;
  o.object_count = n;
  o.seed = seed;
  o.reach = {{Eigen::Vector3d(0, 0, 0.333), 0.8}};
  return o;
}

}  // namespace

TEST(SceneJson, RoundTripKeepsEverything) {
  tg::Scene s = tg::generateTableScene(pandaTable(12, 5));
  s.movable[2].target = true;
  s.movable[2].kind = "glass";
  tg::Region slot;
  slot.name = "slot_0";
  slot.pose.translation() = Eigen::Vector3d(0.1, -0.4, 0.0);
  slot.pose.rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  slot.size = Eigen::Vector2d(0.1, 0.2);
  s.regions.push_back(slot);
  const std::string path = ::testing::TempDir() + "/scene_roundtrip.json";
  tg::saveScene(s, path);
  const tg::Scene r = tg::loadScene(path);
  std::remove(path.c_str());
  ASSERT_EQ(r.fixed.size(), s.fixed.size());
  ASSERT_EQ(r.movable.size(), s.movable.size());
  ASSERT_EQ(r.regions.size(), s.regions.size());
  for (std::size_t i = 0; i < s.movable.size(); ++i) {
    EXPECT_EQ(r.movable[i].name, s.movable[i].name);
    EXPECT_EQ(r.movable[i].shape.type, s.movable[i].shape.type);
    EXPECT_NEAR(r.movable[i].shape.radius, s.movable[i].shape.radius, 1e-12);
    EXPECT_TRUE(r.movable[i].shape.box_size.isApprox(s.movable[i].shape.box_size, 1e-12));
    EXPECT_TRUE(r.movable[i].pose.isApprox(s.movable[i].pose, 1e-9));
    EXPECT_EQ(r.movable[i].kind, s.movable[i].kind);
    EXPECT_EQ(r.movable[i].colour, s.movable[i].colour);
    EXPECT_EQ(r.movable[i].target, s.movable[i].target);
  }
  EXPECT_TRUE(r.regions[1].pose.isApprox(slot.pose, 1e-9));
  EXPECT_TRUE(r.regions[1].size.isApprox(slot.size));
}

TEST(SceneJson, ErrorsNameFileAndField) {
  EXPECT_EQ(errorOf(R"({"movable": [{"name": "a", "pose": {"xyz": [0,0,0]}}]})"),
            "s.json: movable[0].shape: missing (required field)");
  EXPECT_EQ(errorOf(R"({"movable": [{"name": "a", "shape": {"type": "cylinder", "radius": -1,
                "length": 1}, "pose": {"xyz": [0,0,0]}}]})"),
            "s.json: movable[0].shape.radius: expected a positive number");
  EXPECT_EQ(errorOf(R"({"fixed": [{"name": "t", "shape": {"type": "box", "size": [1,1,1]},
                "pose": {"xyz": [0,0]}}]})"),
            "s.json: fixed[0].pose.xyz: expected an array of 3 numbers");
  EXPECT_EQ(
      errorOf(R"({"fixed": [{"name": "t", "shape": {"type": "cone"}, "pose": {"xyz": [0,0,0]}}]})"),
      "s.json: fixed[0].shape.type: expected box, cylinder, capsule or sphere, got 'cone'");
  EXPECT_EQ(errorOf(R"({"movable": [{"name": "a", "shape": {"type": "sphere", "radius": 1},
                "pose": {"xyz": [0,0,0]}, "target": "yes"}]})"),
            "s.json: movable[0].target: expected true or false");
  const std::string dup =
      R"({"name": "a", "shape": {"type": "sphere", "radius": 1}, "pose": {"xyz": [0,0,0]}})";
  EXPECT_EQ(errorOf("{\"fixed\": [" + dup + "], \"movable\": [" + dup + "]}"),
            "s.json: movable[0].name: duplicate body name 'a'");
  EXPECT_EQ(errorOf(R"({"regions": [{"name": "r", "pose": {"xyz": [0,0,0]}, "size": [1, "x"]}]})"),
            "s.json: regions[0].size[1]: expected a number, got string");
  const std::string syntax = errorOf("{\"fixed\": [\n  {]");
  EXPECT_EQ(syntax.rfind("s.json: invalid JSON", 0), 0u) << syntax;
  EXPECT_NE(syntax.find("line 2"), std::string::npos) << syntax;
  // Found by fuzzing: a number too large for a double was an uncaught out_of_range.
  const std::string overflow = errorOf(R"({"fixed": [], "regions": [0.7877E777777]})");
  EXPECT_EQ(overflow.rfind("s.json: invalid JSON", 0), 0u) << overflow;
  EXPECT_NE(overflow.find("number overflow"), std::string::npos) << overflow;
  EXPECT_THROW(tg::loadScene("/nonexistent/scene.json"), tg::GeometryError);
  try {
    tg::loadScene("/dev/zero");  // would read until memory runs out
    FAIL() << "no error";
  } catch (const tg::GeometryError& e) {
    EXPECT_STREQ(e.what(),
                 "/dev/zero: is not a regular file (a device, FIFO or socket), expected a regular "
                 "file (scene file)");
  }
}

TEST(TableSceneGenerator, SeededScenesAreReproducibleAndValid) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const tg::TableSceneOptions o = pandaTable(30, seed);
    const tg::Scene a = tg::generateTableScene(o);
    const tg::Scene b = tg::generateTableScene(o);
    ASSERT_EQ(a.movable.size(), 30u);
    EXPECT_EQ(tg::sceneToJson(a), tg::sceneToJson(b));
    const double top = o.table_centre.z() + 0.5 * o.table_size.z();
    for (std::size_t i = 0; i < a.movable.size(); ++i) {
      const tg::Body& bi = a.movable[i];
      const Eigen::Vector3d p = bi.pose.translation();
      EXPECT_NEAR(p.z() - bi.shape.halfHeight(), top, 1e-12) << "stands on the table";
      EXPECT_TRUE(a.regions[0].contains(p - Eigen::Vector3d(0, 0, bi.shape.halfHeight()), 1e-9));
      const double d = (p - o.reach[0].centre).norm();
      EXPECT_LE(d, o.reach[0].radius);
      EXPECT_GE(d, o.min_reach_distance);
      for (std::size_t j = 0; j < i; ++j) {
        const tg::Body& bj = a.movable[j];
        EXPECT_GE((p - bj.pose.translation()).head<2>().norm(),
                  tg::footprintRadius(bi) + tg::footprintRadius(bj) + o.clearance - 1e-12);
      }
    }
  }
  EXPECT_NE(tg::sceneToJson(tg::generateTableScene(pandaTable(10, 1))),
            tg::sceneToJson(tg::generateTableScene(pandaTable(10, 2))));
}

TEST(TableSceneGenerator, TooManyObjectsIsAnError) {
  tg::TableSceneOptions o = pandaTable(400, 1);
  o.max_tries_per_object = 200;
  EXPECT_THROW(tg::generateTableScene(o), tg::GeometryError);
}

TEST(Region, AFootprintIsInsideOnlyWhenAllOfItIs) {
  // A 0.5 x 1.0 m table top turned by 90 degrees about z, centred at (1, 0): x in [0.5, 1.5],
  // y in [-0.25, 0.25]. A centre on it is not enough: a disc overhanging the edge is outside.
  tg::Region top;
  top.pose.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  top.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  top.size = Eigen::Vector2d(0.5, 1.0);
  EXPECT_TRUE(top.containsFootprint({1.0, 0.0}, 0.02));
  EXPECT_TRUE(top.containsFootprint({1.0, 0.22}, 0.02));
  EXPECT_TRUE(top.contains({1.0, 0.24, 0.0}));
  EXPECT_FALSE(top.containsFootprint({1.0, 0.24}, 0.02));        // centre on it, 1 cm over the edge
  EXPECT_FALSE(top.containsFootprint({1.0, 0.22}, 0.02, 0.03));  // within the margin
  EXPECT_FALSE(top.containsFootprint({1.49, 0.0}, 0.02));
}

TEST(ArcSlots, PitchApartOnEachArcInsideTheRegionOuterArcFirstWithoutGaps) {
  // A storage area to the right of an arm's base at (0, -0.2): x in [0.3, 1.1], y in [-0.9, -0.5].
  tg::Region area;
  area.pose.translation() = Eigen::Vector3d(0.7, -0.7, 0.0);
  area.size = Eigen::Vector2d(0.8, 0.4);
  const Eigen::Vector2d base(0.0, -0.2);
  const std::vector<double> radii{0.95, 0.8, 0.65, 0.5};
  constexpr double kPitch = 0.1, kMargin = 0.03;
  const std::vector<Eigen::Vector2d> slots = tg::arcSlots(base, radii, kPitch, area, kMargin);
  ASSERT_GT(slots.size(), 8u);
  std::size_t arc = 0;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    EXPECT_TRUE(area.containsFootprint(slots[i], kMargin)) << slots[i].transpose();
    const double r = (slots[i] - base).norm();
    while (arc < radii.size() && std::abs(r - radii[arc]) > 1e-9) ++arc;  // outer arcs first
    ASSERT_LT(arc, radii.size()) << "slot " << i << " is on no arc at or after the last one";
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((slots[i] - slots[j]).norm(), kPitch - 1e-9) << "slots " << j << " and " << i;
  }
  // Every point of an arc that has room in the area is within one pitch of a slot on it.
  for (const double r : radii)
    for (int k = 0; k < 3600; ++k) {
      const double bearing = -M_PI + 2 * M_PI * k / 3600;
      const Eigen::Vector2d at = base + r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      if (!area.containsFootprint(at, kMargin)) continue;
      const bool near = std::any_of(slots.begin(), slots.end(), [&](const Eigen::Vector2d& s) {
        return std::abs((s - base).norm() - r) < 1e-9 && (s - at).norm() <= kPitch + 1e-9;
      });
      EXPECT_TRUE(near) << "r " << r << " bearing " << bearing << ": no slot within a pitch";
    }
}

#include "tamp/domains/pddl_writers/clutter_scene.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tamp::domains::pddl_writers {

namespace {
// mt19937 is fully specified by the standard; the distributions are not, so map by hand to
// keep instances identical across standard libraries.
double uniform(std::mt19937& g) {
  return static_cast<double>(g()) / 4294967296.0;
}

constexpr double kSmallRadius = 0.035;
constexpr double kLargeRadius = 0.07;
constexpr double kFingerClearance = 0.03;
constexpr double kLargeFraction = 0.2;

void placeObjects(ClutterScene& s, int objects, std::mt19937& g) {
  s.objects = objects;
  for (int i = 0; i < objects; ++i) {
    s.x.push_back(uniform(g));
    s.y.push_back(uniform(g));
    s.large.push_back(uniform(g) < kLargeFraction);
  }
}

bool corridorsOverlap(const ClutterScene& s, int a, int b) {
  const double ra = s.large[a] ? kLargeRadius : kSmallRadius;
  const double rb = s.large[b] ? kLargeRadius : kSmallRadius;
  return std::abs(s.x[a] - s.x[b]) < ra + rb + kFingerClearance;
}
}  // namespace

std::vector<int> ClutterScene::blockerCounts(int viewpoint) const {
  std::vector<int> count(objects, 0);
  for (const auto& [b, o] : blocks[viewpoint]) ++count[o];
  return count;
}

ClutterScene randomMultiClutterScene(int objects, unsigned seed) {
  std::mt19937 g(seed);
  ClutterScene s;
  placeObjects(s, objects, g);
  s.reach.assign(2, std::vector<bool>(objects));
  s.blocks.resize(2);
  for (int i = 0; i < objects; ++i) {
    s.reach[0][i] = s.y[i] < 0.65;  // robot 1 at y = 0
    s.reach[1][i] = s.y[i] > 0.35;  // robot 2 at y = 1
    for (int j = 0; j < objects; ++j) {
      if (i == j || !corridorsOverlap(s, i, j)) continue;
      if (s.y[i] < s.y[j]) s.blocks[0].push_back({i, j});
      if (s.y[i] > s.y[j]) s.blocks[1].push_back({i, j});
    }
  }
  std::vector<int> small;
  for (int i = 0; i < objects; ++i)
    if (!s.large[i]) small.push_back(i);
  if (small.empty()) {
    s.large[0] = false;
    small.push_back(0);
  }
  const int wanted = std::min<int>(static_cast<int>(small.size()), std::max(2, objects / 16));
  for (int k = 0; k < wanted; ++k) {
    const int pick = k + static_cast<int>(uniform(g) * (small.size() - k));
    std::swap(small[k], small[pick]);
    s.targets.push_back(small[k]);
  }
  std::sort(s.targets.begin(), s.targets.end());
  return s;
}

}  // namespace tamp::domains::pddl_writers

#include "top_down_svg.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace tamp::apps::render {
namespace {

using domains::TraceShape;

Eigen::Isometry3d isometry(const Pose7& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  out.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  return out;
}

Pose7 compose(const Pose7& a, const domains::TracePose& b) {
  const Eigen::Isometry3d t = isometry(a) * isometry(pose7(b));
  const Eigen::Quaterniond q(t.rotation());
  return {
      t.translation().x(), t.translation().y(), t.translation().z(), q.w(), q.x(), q.y(), q.z()};
}

// The picture's frame: robot at the bottom. Geometric world: x points away from the robot, y to
// its left; symbolic: x to its right, y away from it.
class View {
 public:
  explicit View(bool symbolic) : symbolic_(symbolic) {}
  Eigen::Vector2d map(double x, double y) const {
    return symbolic_ ? Eigen::Vector2d(x, -y) : Eigen::Vector2d(-y, -x);
  }
  // The picture's in-plane angle of the pose's x axis, degrees (SVG rotates clockwise).
  double angle(const Pose7& p) const {
    const Eigen::Vector3d ax = isometry(p).linear().col(0);
    const Eigen::Vector2d a = map(ax.x(), ax.y());
    return std::atan2(a.y(), a.x()) * 180.0 / M_PI;
  }
  void include(const Eigen::Vector2d& point, double margin) {
    lo_ = lo_.cwiseMin(point - Eigen::Vector2d::Constant(margin));
    hi_ = hi_.cwiseMax(point + Eigen::Vector2d::Constant(margin));
  }
  const Eigen::Vector2d& lo() const { return lo_; }
  const Eigen::Vector2d& hi() const { return hi_; }

 private:
  bool symbolic_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi_ = Eigen::Vector2d::Constant(-std::numeric_limits<double>::max());
};

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

// The footprint of a shape seen from above: a rotated rectangle or a circle.
void shape(std::ostream& out, const View& view, const TraceShape& s, const Pose7& p,
           const std::string& style) {
  const Eigen::Vector2d c = view.map(p[0], p[1]);
  const Eigen::Vector3d axis = isometry(p).linear().col(2);
  const bool upright = std::abs(axis.z()) > 0.7;
  if (s.type == "sphere" || ((s.type == "cylinder" || s.type == "capsule") && upright)) {
    out << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << s.radius << "\" "
        << style << "/>\n";
    return;
  }
  double w = s.size[0], h = s.size[1];
  double angle = view.angle(p);
  if (s.type != "box") {  // a lying cylinder: its length along its axis
    w = s.length + (s.type == "capsule" ? 2 * s.radius : 0.0);
    h = 2 * s.radius;
    const Eigen::Vector2d a = view.map(axis.x(), axis.y());
    angle = std::atan2(a.y(), a.x()) * 180.0 / M_PI;
  }
  out << "<rect x=\"" << -w / 2 << "\" y=\"" << -h / 2 << "\" width=\"" << w << "\" height=\"" << h
      << "\" transform=\"translate(" << c.x() << ' ' << c.y() << ") rotate(" << angle << ")\" "
      << style << "/>\n";
}

// Text at (x, y) in metres, set at `size` pixels: renderers hint fonts badly at sizes below one
// unit, so the text gets its own pixel-sized frame.
void text(std::ostream& out, double x, double y, double px_per_m, const std::string& content,
          const char* anchor = "middle", double size = 12) {
  out << "<text transform=\"translate(" << x << ' ' << y << ") scale(" << 1.0 / px_per_m
      << ")\" font-family=\"sans-serif\" font-size=\"" << size << "\" text-anchor=\"" << anchor
      << "\" fill=\"#333\">" << xmlEscaped(content) << "</text>\n";
}

double extent(const TraceShape& s) {
  return s.type == "box" ? 0.5 * std::hypot(s.size[0], s.size[1]) : s.radius + s.length / 2;
}

}  // namespace

const char* roleColour(const std::string& role) {
  if (role == "target") return "#d62728";
  if (role == "blocking") return "#ff7f0e";
  if (role == "large") return "#7b4fb0";
  return "#8c8c8c";
}

std::string topDownSvg(const domains::RunTrace& trace, const ReplayFrames& frames,
                       SceneMoment moment) {
  const domains::TraceScene& scene = trace.scene;
  const bool symbolic = scene.world == "symbolic";
  View view(symbolic);
  const std::vector<Pose7>& objects =
      moment == SceneMoment::kEnd && !frames.after.empty() ? frames.after.back() : frames.initial;
  for (const domains::TraceBody& b : scene.fixed) {
    if (b.shape.type != "box") {
      view.include(view.map(b.pose.xyz[0], b.pose.xyz[1]), extent(b.shape));
      continue;
    }
    const Eigen::Isometry3d pose = isometry(pose7(b.pose));
    for (double sx : {-0.5, 0.5})
      for (double sy : {-0.5, 0.5}) {
        const Eigen::Vector3d corner =
            pose * Eigen::Vector3d(sx * b.shape.size[0], sy * b.shape.size[1], 0.0);
        view.include(view.map(corner.x(), corner.y()), 0.05);
      }
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    view.include(view.map(frames.initial[i][0], frames.initial[i][1]), 0.1);
    view.include(view.map(objects[i][0], objects[i][1]), 0.1);
  }
  for (const auto& [name, xy] : scene.arm_bases) view.include(view.map(xy[0], xy[1]), 0.15);
  // The robot is not fitted in: its pedestal would dwarf the table; its arms reach into the
  // picture from the bottom edge.
  if (view.lo().x() > view.hi().x()) view.include(Eigen::Vector2d::Zero(), 1.0);

  const Eigen::Vector2d lo = view.lo(), size = view.hi() - view.lo();
  const double px_per_m = 800.0 / std::max(size.x(), 1e-3);
  std::ostringstream out;
  out.precision(4);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << 800 << "\" height=\""
      << static_cast<int>(std::ceil(size.y() * px_per_m)) + 40 << "\" viewBox=\"" << lo.x() << ' '
      << lo.y() << ' ' << size.x() << ' ' << size.y() + 40 / px_per_m << "\">\n";
  out << "<rect x=\"" << lo.x() << "\" y=\"" << lo.y() << "\" width=\"" << size.x()
      << "\" height=\"" << size.y() + 40 / px_per_m << "\" fill=\"white\"/>\n";
  const double stroke = 1.0 / px_per_m, font = 12.0 / px_per_m;
  for (const domains::TraceBody& b : scene.fixed)
    shape(out, view, b.shape, pose7(b.pose),
          "fill=\"#efe6d2\" stroke=\"#a89c80\" stroke-width=\"" + std::to_string(stroke) + "\"");
  for (const domains::TraceRegion& r : scene.regions) {
    if (r.name.find("table") != std::string::npos) continue;  // the table itself is drawn
    const TraceShape box{"box", {r.size[0], r.size[1], 0.0}, 0.0, 0.0};
    const bool storage = r.name.find("storage") != std::string::npos;
    shape(out, view, box, pose7(r.pose),
          std::string("fill=\"none\" stroke=\"") + (storage ? "#2ca02c" : "#1f77b4") +
              "\" stroke-dasharray=\"" + std::to_string(4 * stroke) + "\" stroke-width=\"" +
              std::to_string(2 * stroke) + "\"");
    const Eigen::Vector2d c = view.map(r.pose.xyz[0], r.pose.xyz[1]);
    text(out, c.x(), c.y(), px_per_m, r.name);
  }
  // The robot at its start configuration (its links' shapes from above), or the arm bases.
  if (!frames.frames.empty())
    for (std::size_t l = 0; l < frames.links.size(); ++l)
      for (const domains::TraceLinkShape& s : frames.links[l].shapes)
        shape(out, view, s.shape, compose(frames.frames.front().links[l], s.origin),
              "fill=\"#c8d3e0\" fill-opacity=\"0.6\" stroke=\"#7a8ca3\" stroke-width=\"" +
                  std::to_string(stroke) + "\"");
  for (const auto& [name, xy] : scene.arm_bases) {
    const Eigen::Vector2d c = view.map(xy[0], xy[1]);
    out << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << 0.04
        << "\" fill=\"#c8d3e0\" stroke=\"#7a8ca3\" stroke-width=\"" << stroke << "\"/>\n";
    text(out, c.x(), c.y() + 0.08, px_per_m, name);
  }

  // Re-arranged objects at the end: the order they first moved in, and their paths.
  std::map<std::size_t, int> order;
  std::size_t rearranged = 0;  // the objects a primitive named; the rest of `order` was knocked
  std::vector<std::vector<Eigen::Vector2d>> paths(scene.objects.size());
  if (moment == SceneMoment::kEnd) {
    for (std::size_t i = 0; i < scene.objects.size(); ++i)
      paths[i].push_back(view.map(frames.initial[i][0], frames.initial[i][1]));
    for (const ReplayFrame& f : frames.frames) {
      for (const auto& [i, p] : f.moving) paths[i].push_back(view.map(p[0], p[1]));
      if (symbolic) continue;  // no poses between the table and the shelves
      if (f.end && f.step >= 0)
        for (std::size_t i = 0; i < scene.objects.size(); ++i) {
          const Pose7& p = frames.after[static_cast<std::size_t>(f.step)][i];
          const Eigen::Vector2d at = view.map(p[0], p[1]);
          if ((at - paths[i].back()).norm() > 0.01) paths[i].push_back(at);
        }
    }
    if (symbolic)
      for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Pose7& p = frames.after.empty() ? frames.initial[i] : frames.after.back()[i];
        const Eigen::Vector2d at = view.map(p[0], p[1]);
        if ((at - paths[i].front()).norm() > 0.01) paths[i] = {paths[i].front(), at};
      }
    int next = 1;
    for (const domains::TraceStep& step : trace.steps)
      for (std::size_t i = 0; i < scene.objects.size(); ++i)
        if (scene.objects[i].name == step.object && step.succeeded && !order.count(i) &&
            paths[i].size() > 1)
          order[i] = next++;
    rearranged = order.size();
    // Moved by contact: only what went further than the simulator's settling (millimetres)
    // counts and is drawn.
    constexpr double kContactMove = 0.02;  // m
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      if (order.count(i) || paths[i].size() < 2) continue;
      double furthest = 0;
      for (const Eigen::Vector2d& p : paths[i])
        furthest = std::max(furthest, (p - paths[i].front()).norm());
      if (furthest > kContactMove) order[i] = next++;
    }
  }
  // Lowest first, so that what stands on top of another object (a disk on a larger one) shows.
  std::vector<std::size_t> by_height(scene.objects.size());
  for (std::size_t i = 0; i < by_height.size(); ++i) by_height[i] = i;
  std::stable_sort(by_height.begin(), by_height.end(),
                   [&](std::size_t a, std::size_t b) { return objects[a][2] < objects[b][2]; });
  for (const std::size_t i : by_height) {
    const domains::TraceBody& b = scene.objects[i];
    shape(out, view, b.shape, objects[i],
          std::string("fill=\"") + roleColour(b.role) + "\" stroke=\"black\" stroke-width=\"" +
              std::to_string(stroke) + "\"");
  }
  for (const auto& [i, number] : order) {
    std::string points;
    for (const Eigen::Vector2d& p : paths[i])
      points += std::to_string(p.x()) + "," + std::to_string(p.y()) + " ";
    out << "<polyline points=\"" << points << "\" fill=\"none\" stroke=\""
        << roleColour(scene.objects[i].role) << "\" stroke-width=\"" << 2 * stroke
        << "\" stroke-opacity=\"0.8\"/>\n";
    const Eigen::Vector2d end = paths[i].back();
    // The number beside the object's end, up and to the right.
    const Eigen::Vector2d label = end + Eigen::Vector2d(1.3, -1.3) * font;
    out << "<circle cx=\"" << label.x() << "\" cy=\"" << label.y() << "\" r=\"" << 0.9 * font
        << "\" fill=\"white\" stroke=\"black\" stroke-width=\"" << stroke << "\"/>\n";
    text(out, label.x(), label.y() + 0.35 * font, px_per_m, std::to_string(number), "middle", 10);
  }
  // Legend and caption along the bottom, over whatever reaches into it (the robot's links).
  out << "<rect x=\"" << lo.x() << "\" y=\"" << lo.y() + size.y() << "\" width=\"" << size.x()
      << "\" height=\"" << 40 / px_per_m << "\" fill=\"white\"/>\n";
  const double y = lo.y() + size.y() + 25 / px_per_m;
  double x = lo.x() + 10 / px_per_m;
  for (const char* role : {"target", "blocking", "large", "other"}) {
    out << "<rect x=\"" << x << "\" y=\"" << y - font << "\" width=\"" << font << "\" height=\""
        << font << "\" fill=\"" << roleColour(role) << "\"/>\n";
    text(out, x + 1.4 * font, y, px_per_m, role, "start");
    x += 90 / px_per_m;
  }
  std::string caption = trace.planner + ", " + std::to_string(trace.objects) + " objects";
  if (!trace.domain.empty())  // a run's trace, not a scene file
    caption =
        trace.planner + ", " + trace.world + ", " + std::to_string(trace.objects) +
        " objects, seed " + std::to_string(trace.seed) + ": " +
        (moment == SceneMoment::kStart
             ? std::string("start")
             : "end (" + trace.status + ", " + std::to_string(rearranged) + " re-arranged" +
                   (order.size() > rearranged
                        ? ", " + std::to_string(order.size() - rearranged) + " moved by contact)"
                        : std::string(")")));
  text(out, x, y, px_per_m, caption, "start");
  out << "</svg>\n";
  return out.str();
}

}  // namespace tamp::apps::render

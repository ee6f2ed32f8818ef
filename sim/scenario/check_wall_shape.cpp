// A wall's outline is checked where it is written: a repeated point makes a zero-length segment, which Box2D and
// the camera cannot build (the run would fail without a location), and a polygon without area or crossing
// itself is a list of points in the wrong order.
#include <cmath>
#include <cstdio>

#include "sim/scenario/section_parsers.hpp"
#include "sim/scenario/point_text.hpp"

namespace smartobj::sim::scenario {

namespace {

// Shorter than this, a segment is a point typed twice (walls are drawn to the centimetre).
constexpr double kMinSegmentM = 1e-3;
// Below this area (m^2), a polygon's points lie on one line.
constexpr double kMinAreaM2 = 1e-6;

double cross(const Point2D& o, const Point2D& a, const Point2D& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Segments ab and cd share a point (crossing, touching or overlapping).
bool segments_meet(const Point2D& a, const Point2D& b, const Point2D& c, const Point2D& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const auto on = [](const Point2D& p, const Point2D& q, const Point2D& r, double side) {
    return side == 0.0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

std::string index(std::size_t i) { return "[" + std::to_string(i) + "]"; }

}  // namespace

void check_wall_shape(const YAML::Node& points_node, const std::vector<Point2D>& p, bool closed,
                      const std::string& what, const std::string& file) {
  const std::size_t n = p.size();
  for (std::size_t i = 1; i < n; ++i)
    if (std::hypot(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y) < kMinSegmentM)
      fail_at(points_node[i], file, what + index(i) + ": " + point_text(p[i]) + " repeats the point before it (a segment needs a length)");
  if (!closed) return;
  if (std::hypot(p[0].x - p[n - 1].x, p[0].y - p[n - 1].y) < kMinSegmentM)
    fail_at(points_node[n - 1], file, what + index(n - 1) + ": " + point_text(p[n - 1]) +
                                          " repeats the first point (a polygon closes itself: leave it out)");
  // Every pair of edges that do not share a corner (an outline folding back on itself meets one too); polygons
  // of walls have a handful of points.
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segments_meet(p[i], p[i + 1], p[j], p[(j + 1) % n]))
        fail_at(points_node, file, what + ": edges " + index(i) + "-" + index(i + 1) + " and " + index(j) + "-" +
                                       index((j + 1) % n) + " cross or touch (the points are out of order)");
    }
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i) twice_area += cross({0.0, 0.0}, p[i], p[(i + 1) % n]);
  if (std::abs(twice_area) / 2 < kMinAreaM2) fail_at(points_node, file, what + ": the points lie on one line (the polygon has no area)");
}

}  // namespace smartobj::sim::scenario

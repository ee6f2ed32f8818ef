#include "sim/generator/building_checks.hpp"

#include <cstdio>
#include <deque>
#include <optional>
#include <algorithm>


namespace smartobj::sim::generator {

namespace {

std::string xy(Point2D p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x, p.y);
  return buf;
}

double point_segment_distance(Point2D p, Point2D a, Point2D b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double point_rect_distance(Point2D p, const Rect& r) {
  const double dx = std::max({0.0, r.x0 - p.x, p.x - r.x1}), dy = std::max({0.0, r.y0 - p.y, p.y - r.y1});
  return std::hypot(dx, dy);
}

// Liang-Barsky: does segment a-b pass through the open interior of r?
bool segment_crosses_rect(Point2D a, Point2D b, const Rect& r) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

double segment_rect_distance(Point2D a, Point2D b, const Rect& r) {
  if (segment_crosses_rect(a, b, r) || r.contains(a) || r.contains(b)) return 0.0;
  double d = std::min(point_rect_distance(a, r), point_rect_distance(b, r));
  for (Point2D c : {Point2D{r.x0, r.y0}, Point2D{r.x1, r.y0}, Point2D{r.x0, r.y1}, Point2D{r.x1, r.y1}})
    d = std::min(d, point_segment_distance(c, a, b));
  return d;
}

// The piece an object at base_z_m > 0 stands on: its top holds the whole footprint at that height.
std::optional<std::size_t> support_of(const Building& b, const Item& o) {
  for (std::size_t i = 0; i < b.furniture.size(); ++i)
    if (std::abs(b.furniture[i].height_m - o.base_z_m) < 1e-6 && b.furniture[i].footprint.contains(o.footprint))
      return i;
  return std::nullopt;
}

void check_overlaps(const Building& b, std::vector<std::string>& problems) {
  constexpr double kSlack = 1e-6;
  auto against_walls = [&](const Rect& r, const std::string& what) {
    for (std::size_t w = 0; w < b.walls.size(); ++w)
      if (segment_rect_distance(b.walls[w].a, b.walls[w].b, r) < b.walls[w].thickness_m / 2 - kSlack)
        problems.push_back(what + " overlaps wall " + std::to_string(w) + " " + xy(b.walls[w].a) + "-" + xy(b.walls[w].b));
    if (!b.bounds.contains(r)) problems.push_back(what + " leaves the bounds");
  };
  for (std::size_t i = 0; i < b.furniture.size(); ++i) {
    const Piece& f = b.furniture[i];
    against_walls(f.footprint, "furniture " + f.name);
    for (std::size_t j = i + 1; j < b.furniture.size(); ++j)
      if (f.footprint.overlaps(b.furniture[j].footprint))
        problems.push_back("furniture " + f.name + " overlaps furniture " + b.furniture[j].name);
  }
  for (std::size_t i = 0; i < b.objects.size(); ++i) {
    const Item& o = b.objects[i];
    const std::string what = "object " + o.name;
    against_walls(o.footprint, what);
    std::optional<std::size_t> support;
    if (o.base_z_m > 0) {
      support = support_of(b, o);
      if (!support) problems.push_back(what + " stands at base_z_m " + std::to_string(o.base_z_m) + " but on no furniture top");
    } else {
      for (const Piece& f : b.furniture)
        if (o.footprint.overlaps(f.footprint)) problems.push_back(what + " on the floor overlaps furniture " + f.name);
    }
    for (std::size_t j = i + 1; j < b.objects.size(); ++j) {
      const Item& p = b.objects[j];
      const bool same_level = std::abs(p.base_z_m - o.base_z_m) < 1e-6;
      if (same_level && o.footprint.overlaps(p.footprint)) problems.push_back(what + " overlaps object " + p.name);
    }
  }
}

void check_start(const Building& b, const CheckOptions& opt, std::vector<std::string>& problems) {
  const std::string what = "robot start " + xy(b.start);
  if (!b.bounds.grown(-opt.robot_radius_m).contains(b.start)) problems.push_back(what + " is too near the bounds");
  for (const WallSegment& w : b.walls)
    if (point_segment_distance(b.start, w.a, w.b) < opt.robot_radius_m + w.thickness_m / 2)
      problems.push_back(what + " overlaps the wall " + xy(w.a) + "-" + xy(w.b));
  for (const Piece& f : b.furniture)
    if (point_rect_distance(b.start, f.footprint) < opt.robot_radius_m) problems.push_back(what + " overlaps " + f.name);
  for (const Item& o : b.objects)
    if (o.base_z_m == 0 && point_rect_distance(b.start, o.footprint) < opt.robot_radius_m)
      problems.push_back(what + " overlaps " + o.name);
}

// Distance from p to the nearest wall surface, piece of furniture or object on the floor (objects on the floor
// block the robot too; the mission's plan does not know them, so they must not close a way).
double obstacle_distance(const Building& b, Point2D p) {
  double d = 1e300;
  for (const WallSegment& w : b.walls) d = std::min(d, point_segment_distance(p, w.a, w.b) - w.thickness_m / 2);
  for (const Piece& f : b.furniture) d = std::min(d, point_rect_distance(p, f.footprint));
  for (const Item& o : b.objects)
    if (o.base_z_m == 0) d = std::min(d, point_rect_distance(p, o.footprint));
  return d;
}

double cross(Point2D o, Point2D a, Point2D b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

bool segments_intersect(Point2D p1, Point2D p2, Point2D q1, Point2D q2) {
  const double d1 = cross(q1, q2, p1), d2 = cross(q1, q2, p2), d3 = cross(p1, p2, q1), d4 = cross(p1, p2, q2);
  return ((d1 > 0) != (d2 > 0) || d1 == 0 || d2 == 0) && ((d3 > 0) != (d4 > 0) || d3 == 0 || d4 == 0) &&
         std::min(p1.x, p2.x) <= std::max(q1.x, q2.x) && std::min(q1.x, q2.x) <= std::max(p1.x, p2.x) &&
         std::min(p1.y, p2.y) <= std::max(q1.y, q2.y) && std::min(q1.y, q2.y) <= std::max(p1.y, p2.y);
}

// The camera's line of sight crosses no wall (its centre line: a sight line along a wall's face is not blocked).
bool walls_clear(const Building& b, Point2D from, Point2D to) {
  for (const WallSegment& w : b.walls)
    if (segments_intersect(from, to, w.a, w.b)) return false;
  return true;
}

// Reachable free floor: a flood fill over cell centres at the clearance, from the start's cell.
struct Reach {
  int nx = 0, ny = 0;
  std::vector<char> free, reached;
  Point2D centre(int i, int j, const Rect& bounds, double cell) const {
    return {bounds.x0 + (i + 0.5) * cell, bounds.y0 + (j + 0.5) * cell};
  }
};

Reach flood_fill(const Building& b, const CheckOptions& opt, std::vector<std::string>& problems) {
  Reach r;
  r.nx = static_cast<int>(b.bounds.width() / opt.cell_m);
  r.ny = static_cast<int>(b.bounds.depth() / opt.cell_m);
  r.free.assign(static_cast<std::size_t>(r.nx * r.ny), 0);
  r.reached.assign(r.free.size(), 0);
  for (int j = 0; j < r.ny; ++j)
    for (int i = 0; i < r.nx; ++i)
      // A micrometre of slack: a cell exactly at the clearance (centimetre geometry, cells on a 5 cm offset) is
      // free whatever the last bits of the numbers, so the file's geometry and the generator's agree.
      r.free[j * r.nx + i] = obstacle_distance(b, r.centre(i, j, b.bounds, opt.cell_m)) >= opt.clearance_m - 1e-6;
  const int si = static_cast<int>((b.start.x - b.bounds.x0) / opt.cell_m);
  const int sj = static_cast<int>((b.start.y - b.bounds.y0) / opt.cell_m);
  if (si < 0 || sj < 0 || si >= r.nx || sj >= r.ny || !r.free[sj * r.nx + si]) {
    problems.push_back("robot start " + xy(b.start) + " is not free at the planner's clearance");
    return r;
  }
  std::deque<int> queue{sj * r.nx + si};
  r.reached[queue.front()] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    const int i = c % r.nx, j = c / r.nx;
    const int next[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& n : next) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= r.nx || n[1] >= r.ny) continue;
      const int k = n[1] * r.nx + n[0];
      if (r.free[k] && !r.reached[k]) {
        r.reached[k] = 1;
        queue.push_back(k);
      }
    }
  }
  return r;
}

void check_reachability(const Building& b, const Reach& r, const CheckOptions& opt, std::vector<std::string>& problems) {
  for (int k = 0; k < r.nx * r.ny; ++k)
    if (r.free[k] && !r.reached[k]) {
      problems.push_back("free floor at " + xy(r.centre(k % r.nx, k / r.nx, b.bounds, opt.cell_m)) +
                         " cannot be reached from the start");
      break;
    }
  for (std::size_t room = 0; room < b.rooms.size(); ++room) {
    bool any = false;
    for (int k = 0; k < r.nx * r.ny && !any; ++k)
      any = r.reached[k] && b.rooms[room].contains(r.centre(k % r.nx, k / r.nx, b.bounds, opt.cell_m));
    if (!any) problems.push_back("room " + std::to_string(room) + " has no floor reachable from the start");
  }
}

bool sight_clear(const Building& b, Point2D from, std::size_t object, std::optional<std::size_t> support) {
  const Point2D to = b.objects[object].footprint.centre();
  if (!walls_clear(b, from, to)) return false;
  for (std::size_t i = 0; i < b.furniture.size(); ++i)
    if (i != support && segment_crosses_rect(from, to, b.furniture[i].footprint)) return false;
  for (std::size_t i = 0; i < b.objects.size(); ++i)
    if (i != object && b.objects[i].base_z_m == 0 && segment_crosses_rect(from, to, b.objects[i].footprint)) return false;
  return true;
}

void check_visibility(const Building& b, const Reach& r, const CheckOptions& opt, std::vector<std::string>& problems) {
  for (std::size_t o = 0; o < b.objects.size(); ++o) {
    const Item& item = b.objects[o];
    const Point2D c = item.footprint.centre();
    const auto support = item.base_z_m > 0 ? support_of(b, item) : std::nullopt;
    bool seen = false;
    for (int k = 0; k < r.nx * r.ny && !seen; ++k) {
      if (!r.reached[k]) continue;
      const Point2D p = r.centre(k % r.nx, k / r.nx, b.bounds, opt.cell_m);
      seen = std::hypot(p.x - c.x, p.y - c.y) <= opt.view_range_m && sight_clear(b, p, o, support);
    }
    if (!seen)
      problems.push_back("object " + item.name + " at " + xy(c) + " is seen from no reachable floor within " +
                         std::to_string(opt.view_range_m) + " m");
  }
}

}  // namespace

std::vector<std::string> check_building(const Building& b, const CheckOptions& opt) {
  std::vector<std::string> problems;
  check_overlaps(b, problems);
  check_start(b, opt, problems);
  const Reach reach = flood_fill(b, opt, problems);
  if (reach.reached.empty() || std::none_of(reach.reached.begin(), reach.reached.end(), [](char c) { return c; }))
    return problems;
  check_reachability(b, reach, opt, problems);
  check_visibility(b, reach, opt, problems);
  return problems;
}

}  // namespace smartobj::sim::generator

#include "core/robot/grid_planner.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>

namespace smartobj::core::robot {
namespace {

using common::Point2D;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSnapRadius_m = 1.5;
// A point with no free cell in view within kSnapRadius_m (a pose estimate that drifted outside the building or
// into a wall) starts from the nearest free cell within this, whatever lies between: the robot is somewhere free.
constexpr double kLostSnapRadius_m = 4.0;

double cross(Point2D o, Point2D a, Point2D b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

// q lies on segment a-b, given that it is collinear with it.
bool within_box(Point2D a, Point2D b, Point2D q) {
  return std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= q.y &&
         q.y <= std::max(a.y, b.y);
}

// Closed segments: touching and collinear overlap count as crossing (a camera ray grazing a wall end is blocked).
bool segments_intersect(Point2D p1, Point2D p2, Point2D q1, Point2D q2) {
  const double d1 = cross(q1, q2, p1), d2 = cross(q1, q2, p2);
  const double d3 = cross(p1, p2, q1), d4 = cross(p1, p2, q2);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within_box(q1, q2, p1)) || (d2 == 0 && within_box(q1, q2, p2)) ||
         (d3 == 0 && within_box(p1, p2, q1)) || (d4 == 0 && within_box(p1, p2, q2));
}

// Squared, so the hot loops take one square root per answer (std::hypot's care costs too much here).
double point_segment_distance2(Point2D p, Point2D a, Point2D b) {
  const double vx = b.x - a.x, vy = b.y - a.y;
  const double len2 = vx * vx + vy * vy;
  double t = len2 > 0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = p.x - (a.x + t * vx), ey = p.y - (a.y + t * vy);
  return ex * ex + ey * ey;
}

double point_segment_distance(Point2D p, Point2D a, Point2D b) { return std::sqrt(point_segment_distance2(p, a, b)); }

double segment_segment_distance(Point2D p1, Point2D p2, Point2D q1, Point2D q2) {
  if (segments_intersect(p1, p2, q1, q2)) return 0.0;
  return std::sqrt(std::min({point_segment_distance2(p1, q1, q2), point_segment_distance2(p2, q1, q2),
                             point_segment_distance2(q1, p1, p2), point_segment_distance2(q2, p1, p2)}));
}

// Signed distance from p (in the box's own frame) to an axis-aligned box of half sizes hx, hy.
double box_local_distance(Point2D q, double hx, double hy) {
  const double dx = std::abs(q.x) - hx, dy = std::abs(q.y) - hy;
  if (dx <= 0 && dy <= 0) return std::max(dx, dy);
  const double ox = std::max(dx, 0.0), oy = std::max(dy, 0.0);
  return std::sqrt(ox * ox + oy * oy);
}

// Neighbour offsets: the four straight moves first, then the diagonals.
constexpr int kDx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, 1, -1, -1};

}  // namespace

GridPlanner::BoxFrame::BoxFrame(const FloorPlan::Box& box)
    : cx(box.centre.x), cy(box.centre.y), c(std::cos(box.centre.theta)), s(std::sin(box.centre.theta)),
      hx(0.5 * box.size_x_m), hy(0.5 * box.size_y_m) {}

Point2D GridPlanner::BoxFrame::to_local(Point2D p) const {
  const double dx = p.x - cx, dy = p.y - cy;
  return {c * dx + s * dy, -s * dx + c * dy};
}

double GridPlanner::BoxFrame::distance(Point2D p) const { return box_local_distance(to_local(p), hx, hy); }

double GridPlanner::BoxFrame::segment_distance(Point2D a, Point2D b) const {
  const Point2D la = to_local(a), lb = to_local(b);
  // An end inside gives a negative distance; otherwise the segment is outside and its distance is to an edge.
  double d = std::min(box_local_distance(la, hx, hy), box_local_distance(lb, hx, hy));
  const Point2D corner[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  for (int k = 0; k < 4; ++k) d = std::min(d, segment_segment_distance(la, lb, corner[k], corner[(k + 1) % 4]));
  return d;
}

GridPlanner::GridPlanner(const FloorPlan& plan, GridPlannerConfig config) : plan_(plan), config_(config) {
  for (const auto& w : plan_.walls) {
    const double h = 0.5 * w.thickness_m;
    wall_boxes_.push_back({std::min(w.a.x, w.b.x) - h, std::min(w.a.y, w.b.y) - h, std::max(w.a.x, w.b.x) + h,
                           std::max(w.a.y, w.b.y) + h});
  }
  for (const auto& box : plan_.boxes) {
    boxes_.emplace_back(box);
    // Half extents of the turned rectangle along the world axes.
    const BoxFrame& f = boxes_.back();
    const double ex = std::abs(f.c) * f.hx + std::abs(f.s) * f.hy, ey = std::abs(f.s) * f.hx + std::abs(f.c) * f.hy;
    box_boxes_.push_back({f.cx - ex, f.cy - ey, f.cx + ex, f.cy + ey});
  }
  assert(config_.resolution_m > 0 && plan_.max.x > plan_.min.x && plan_.max.y > plan_.min.y);
  const double res = config_.resolution_m;
  nx_ = std::max(1, static_cast<int>(std::ceil((plan_.max.x - plan_.min.x) / res - 1e-9)));
  ny_ = std::max(1, static_cast<int>(std::ceil((plan_.max.y - plan_.min.y) / res - 1e-9)));
  const int n = nx_ * ny_;
  distance_.resize(n);
  free_.resize(n);
  penalty_.resize(n);
  for (int i = 0; i < n; ++i) {
    const Point2D c = centre(i);
    distance_[i] = obstacle_distance(c);
    free_[i] = free(c) ? 1 : 0;
    penalty_[i] = config_.clearance_cost_weight * penalty(distance_[i]);
  }
  // Which moves are open from each cell, decided once: both cells free, no corner cutting, and the segment
  // itself clear. Distance is 1-Lipschitz, so a segment whose ends have half its length to spare is clear
  // without the exact test; only the thin band next to obstacles pays for it.
  moves_.assign(n, 0);
  for (int iy = 0; iy < ny_; ++iy) {
    for (int ix = 0; ix < nx_; ++ix) {
      const int i = index(ix, iy);
      if (!free_[i]) continue;
      std::uint8_t mask = 0;
      for (int k = 0; k < 8; ++k) {
        const int jx = ix + kDx[k], jy = iy + kDy[k];
        if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) continue;
        const int j = index(jx, jy);
        if (!free_[j]) continue;
        const bool diagonal = k >= 4;
        if (diagonal && (!free_[index(jx, iy)] || !free_[index(ix, jy)])) continue;
        const double half = 0.5 * res * (diagonal ? std::numbers::sqrt2 : 1.0);
        const double spare = std::min(distance_[i], distance_[j]) - half;
        if (spare >= config_.clearance_m || segment_free(centre(i), centre(j)))
          mask |= static_cast<std::uint8_t>(1u << k);
      }
      moves_[i] = mask;
    }
  }
}

Point2D GridPlanner::centre(int idx) const {
  const int ix = idx % nx_, iy = idx / nx_;
  return {plan_.min.x + (ix + 0.5) * config_.resolution_m, plan_.min.y + (iy + 0.5) * config_.resolution_m};
}

int GridPlanner::cell_of(Point2D p) const {
  const double fx = std::floor((p.x - plan_.min.x) / config_.resolution_m);
  const double fy = std::floor((p.y - plan_.min.y) / config_.resolution_m);
  if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return -1;
  return index(static_cast<int>(fx), static_cast<int>(fy));
}

bool GridPlanner::inside(Point2D p) const {
  return p.x >= plan_.min.x && p.x <= plan_.max.x && p.y >= plan_.min.y && p.y <= plan_.max.y;
}

double GridPlanner::obstacle_distance(Point2D p) const {
  double d = kInf;
  for (const auto& w : plan_.walls) d = std::min(d, point_segment_distance(p, w.a, w.b) - 0.5 * w.thickness_m);
  for (const auto& b : boxes_) d = std::min(d, b.distance(p));
  return d;
}

double GridPlanner::segment_clearance(Point2D a, Point2D b, double cap) const {
  // Obstacles whose bounding box is farther than cap from the segment's cannot bring the answer below cap.
  const Aabb seg{std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
  double d = kInf;
  for (std::size_t k = 0; k < plan_.walls.size(); ++k) {
    if (seg.gap(wall_boxes_[k]) > cap) continue;
    const auto& w = plan_.walls[k];
    d = std::min(d, segment_segment_distance(a, b, w.a, w.b) - 0.5 * w.thickness_m);
  }
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    if (seg.gap(box_boxes_[k]) > cap) continue;
    d = std::min(d, boxes_[k].segment_distance(a, b));
  }
  return d;
}

bool GridPlanner::free(Point2D p) const { return inside(p) && obstacle_distance(p) >= config_.clearance_m; }

bool GridPlanner::segment_free(Point2D a, Point2D b) const {
  // The bounds are convex, so a segment with both ends inside stays inside.
  return inside(a) && inside(b) && segment_clearance(a, b, config_.clearance_m) >= config_.clearance_m;
}

bool GridPlanner::walls_clear(Point2D a, Point2D b) const {
  return std::none_of(plan_.walls.begin(), plan_.walls.end(),
                      [&](const FloorPlan::Wall& w) { return segments_intersect(a, b, w.a, w.b); });
}

bool GridPlanner::sight_clear(Point2D a, Point2D b) const {
  return std::none_of(plan_.walls.begin(), plan_.walls.end(), [&](const FloorPlan::Wall& w) {
    return !w.transparent && segments_intersect(a, b, w.a, w.b);
  });
}

std::optional<int> GridPlanner::nearest_free_cell(Point2D p, double max_radius_m, bool visible_only) const {
  const double res = config_.resolution_m;
  const int x0 = std::max(0, static_cast<int>(std::floor((p.x - max_radius_m - plan_.min.x) / res)));
  const int y0 = std::max(0, static_cast<int>(std::floor((p.y - max_radius_m - plan_.min.y) / res)));
  const int x1 = std::min(nx_ - 1, static_cast<int>(std::floor((p.x + max_radius_m - plan_.min.x) / res)));
  const int y1 = std::min(ny_ - 1, static_cast<int>(std::floor((p.y + max_radius_m - plan_.min.y) / res)));
  std::optional<int> best;
  double best_d2 = max_radius_m * max_radius_m;
  // Scanned in index order with a strict comparison, so equal distances go to the lower index.
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const int i = index(ix, iy);
      if (!free_[i]) continue;
      const Point2D c = centre(i);
      const double d2 = (c.x - p.x) * (c.x - p.x) + (c.y - p.y) * (c.y - p.y);
      if (d2 > best_d2 || (best && d2 == best_d2)) continue;
      if (visible_only && !walls_clear(p, c)) continue;
      best = i;
      best_d2 = d2;
    }
  }
  return best;
}

std::optional<Point2D> GridPlanner::nearest_free(Point2D p, double max_radius_m) const {
  const auto cell = nearest_free_cell(p, max_radius_m, false);
  if (!cell) return std::nullopt;
  return centre(*cell);
}

std::optional<int> GridPlanner::snap_cell(Point2D p, bool is_start) const {
  const int own = cell_of(p);
  if (own >= 0 && free_[own]) return own;
  // Not through a wall: the nearest cell on the far side of thin drywall would strand the robot.
  if (const auto seen = nearest_free_cell(p, kSnapRadius_m, true)) return seen;
  if (!is_start) return std::nullopt;
  return nearest_free_cell(p, kLostSnapRadius_m, false);
}

double GridPlanner::penalty(double distance) const {
  const double span = config_.preferred_clearance_m - config_.clearance_m;
  if (span <= 0) return 0.0;
  return std::clamp((config_.preferred_clearance_m - distance) / span, 0.0, 1.0);
}

std::optional<std::vector<int>> GridPlanner::astar(int start, int goal) const {
  const auto n = nx_ * ny_;
  const double res = config_.resolution_m;
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  const int gx = goal % nx_, gy = goal / nx_;
  const auto heuristic = [&](int i) {
    const int dx = std::abs(i % nx_ - gx), dy = std::abs(i / nx_ - gy);
    return res * (dx + dy + (std::numbers::sqrt2 - 2.0) * std::min(dx, dy));
  };
  // (f, cell) pairs: ties in f go to the lower cell index, so the search order never depends on memory.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[start] = 0.0;
  open.emplace(heuristic(start), start);
  while (!open.empty()) {
    const int i = open.top().second;
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    if (i == goal) break;
    const std::uint8_t mask = moves_[i];
    const int ix = i % nx_, iy = i / nx_;
    for (int k = 0; k < 8; ++k) {
      if (!(mask & (1u << k))) continue;
      const int j = index(ix + kDx[k], iy + kDy[k]);
      if (closed[j]) continue;
      const double length = res * (k >= 4 ? std::numbers::sqrt2 : 1.0);
      const double cost = length * (1.0 + 0.5 * (penalty_[i] + penalty_[j]));
      const double gj = g[i] + cost;
      if (gj < g[j]) {
        g[j] = gj;
        parent[j] = i;
        open.emplace(gj + heuristic(j), j);
      }
    }
  }
  if (!closed[goal]) return std::nullopt;
  std::vector<int> cells;
  for (int i = goal; i != -1; i = parent[i]) cells.push_back(i);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

std::optional<std::vector<Point2D>> GridPlanner::plan(Point2D from, Point2D to) const {
  const auto start = snap_cell(from, true);
  const auto goal = snap_cell(to, false);
  if (!start || !goal) return std::nullopt;
  const auto cells = astar(*start, *goal);
  if (!cells) return std::nullopt;

  // The chain to simplify: from, the cell centres, and the goal itself when it is free (else its snapped cell).
  std::vector<Point2D> chain;
  std::vector<double> clearance;
  chain.reserve(cells->size() + 2);
  chain.push_back(from);
  clearance.push_back(obstacle_distance(from));
  for (int c : *cells) {
    chain.push_back(centre(c));
    clearance.push_back(distance_[c]);
  }
  if (free(to)) {
    chain.push_back(to);
    clearance.push_back(obstacle_distance(to));
  }

  // Line-of-sight shortcutting. A shortcut must be free and must not come closer to obstacles than the
  // stretch it replaces did (up to preferred_clearance_m), or it would undo the keep-off-walls cost; half a
  // cell of slack allows for the grid path's own corners. A step no shortcut can replace is kept as is.
  const auto can_join = [&](std::size_t i, std::size_t j) {
    const double replaced = *std::min_element(clearance.begin() + static_cast<std::ptrdiff_t>(i),
                                              clearance.begin() + static_cast<std::ptrdiff_t>(j) + 1);
    const double required = std::max(config_.clearance_m, std::min(config_.preferred_clearance_m, replaced) -
                                                              0.5 * config_.resolution_m);
    return inside(chain[i]) && inside(chain[j]) && segment_clearance(chain[i], chain[j], required) >= required;
  };
  // Greedy forward pass: from each kept point, go as far along the chain as sight allows.
  std::vector<std::size_t> kept{0};
  while (kept.back() + 1 < chain.size()) {
    std::size_t j = kept.back() + 1;
    while (j + 1 < chain.size() && can_join(kept.back(), j + 1)) ++j;
    kept.push_back(j);
  }
  // The forward pass stops at the first blocked sight line; a second pass drops corners it left needlessly.
  for (std::size_t k = 1; k + 1 < kept.size();) {
    if (can_join(kept[k - 1], kept[k + 1]))
      kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(k));
    else
      ++k;
  }
  std::vector<Point2D> out;
  for (std::size_t k = 1; k < kept.size(); ++k) out.push_back(chain[kept[k]]);
  return out;
}

double GridPlanner::path_length(Point2D from, const std::vector<Point2D>& path) {
  double length = 0.0;
  for (const Point2D& p : path) {
    length += common::distance(from, p);
    from = p;
  }
  return length;
}

double added_path_length(const GridPlanner& before, const GridPlanner& after, Point2D from, Point2D to) {
  const auto was = before.plan(from, to);
  if (!was) return 0.0;
  const auto now = after.plan(from, to);
  if (!now) return std::numeric_limits<double>::infinity();
  return GridPlanner::path_length(from, *now) - GridPlanner::path_length(from, *was);
}

}  // namespace smartobj::core::robot

#include "core/robot/coverage_route.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace smartobj::core::robot {
namespace {

using common::Point2D;

// Positions exactly `spacing` apart, as many as fit in [lo, hi], centred in it.
std::vector<double> stations(double lo, double hi, double spacing) {
  if (hi <= lo) return {0.5 * (lo + hi)};
  const int gaps = static_cast<int>(std::floor((hi - lo) / spacing + 1e-9));
  const double offset = 0.5 * ((hi - lo) - gaps * spacing);
  std::vector<double> s;
  for (int k = 0; k <= gaps; ++k) s.push_back(lo + offset + k * spacing);
  return s;
}

// Points along a lane from lo to hi inclusive, evenly spaced and no more than `spacing` apart.
std::vector<double> lane_points(double lo, double hi, double spacing) {
  if (hi <= lo) return {0.5 * (lo + hi)};
  const int gaps = std::max(1, static_cast<int>(std::ceil((hi - lo) / spacing - 1e-9)));
  std::vector<double> s;
  for (int k = 0; k <= gaps; ++k) s.push_back(lo + (hi - lo) * k / gaps);
  return s;
}

bool same(Point2D a, Point2D b) { return common::distance(a, b) < 1e-9; }

}  // namespace

std::vector<Point2D> coverage_route(const FloorPlan& plan, double lane_spacing_m, double margin_m,
                                    const GridPlanner* planner) {
  assert(lane_spacing_m > 0 && margin_m >= 0);
  const double x0 = plan.min.x + margin_m, x1 = plan.max.x - margin_m;
  const double y0 = plan.min.y + margin_m, y1 = plan.max.y - margin_m;
  // Lanes run along the longer side so there are fewer turns.
  const bool along_x = (plan.max.x - plan.min.x) >= (plan.max.y - plan.min.y);
  const std::vector<double> across = along_x ? stations(y0, y1, lane_spacing_m) : stations(x0, x1, lane_spacing_m);
  const std::vector<double> along =
      along_x ? lane_points(x0, x1, lane_spacing_m) : lane_points(y0, y1, lane_spacing_m);

  std::vector<Point2D> lanes;
  for (std::size_t lane = 0; lane < across.size(); ++lane) {
    for (std::size_t k = 0; k < along.size(); ++k) {
      const double a = lane % 2 == 0 ? along[k] : along[along.size() - 1 - k];
      lanes.push_back(along_x ? Point2D{a, across[lane]} : Point2D{across[lane], a});
    }
  }
  if (planner == nullptr) return lanes;

  std::vector<Point2D> route;
  for (Point2D p : lanes) {
    if (!planner->free(p)) {
      const auto moved = planner->nearest_free(p, 0.5 * lane_spacing_m);
      if (!moved) continue;
      p = *moved;
    }
    if (route.empty()) {
      route.push_back(p);
      continue;
    }
    if (same(route.back(), p)) continue;
    const auto path = planner->plan(route.back(), p);
    if (!path) {
      // A first point that reaches nothing (a closed room in the corner) would strand the whole route.
      if (route.size() == 1) route.back() = p;
      continue;
    }
    for (const Point2D& q : *path)
      if (!same(route.back(), q)) route.push_back(q);
  }
  return route;
}

}  // namespace smartobj::core::robot

#include "core/robot/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace smartobj::core::robot {

using common::Point2D;

namespace {

constexpr double kMinSeparationRad = std::numbers::pi / 3;
constexpr double kMinCornerDistanceM = 0.5;

template <typename IsNew>
std::optional<Viewpoint> nearest(const GridPlanner* planner, Point2D robot, Point2D e, double search_radius_m,
                                 const IsNew& is_new) {
  std::optional<Viewpoint> best;
  const double toward_robot = std::atan2(robot.y - e.y, robot.x - e.x);
  for (double radius : {search_radius_m, search_radius_m * 0.7, search_radius_m * 1.4}) {
    for (int k = 0; k < 16; ++k) {
      // Start from the robot's side, alternate left and right: ties go to the nearest direction.
      const int step = (k + 1) / 2 * ((k % 2) ? 1 : -1);
      const double bearing = common::wrap_angle(toward_robot + step * std::numbers::pi / 8);
      const Point2D p{e.x + radius * std::cos(bearing), e.y + radius * std::sin(bearing)};
      if (!is_new(bearing, p)) continue;
      Viewpoint c{p, bearing, {p}, 0.0};
      if (planner) {
        if (!planner->free(p) || !planner->sight_clear(p, e)) continue;
        auto path = planner->plan(robot, p);
        if (!path) continue;
        c.cost_m = GridPlanner::path_length(robot, *path);
        c.path = std::move(*path);
      } else {
        c.cost_m = std::hypot(p.x - robot.x, p.y - robot.y);
      }
      if (!best || c.cost_m < best->cost_m) best = std::move(c);
    }
    if (best) break;
  }
  return best;
}

}  // namespace

std::optional<Viewpoint> next_viewpoint(const GridPlanner* planner, Point2D robot, Point2D estimate,
                                        double search_radius_m, const std::vector<Viewpoint>& tried) {
  auto around = nearest(planner, robot, estimate, search_radius_m, [&](double bearing, Point2D) {
    return std::none_of(tried.begin(), tried.end(), [&](const Viewpoint& v) {
      return std::abs(common::wrap_angle(v.bearing_rad - bearing)) < kMinSeparationRad;
    });
  });
  if (around) return around;
  return nearest(planner, robot, estimate, search_radius_m, [&](double, Point2D p) {
    return std::none_of(tried.begin(), tried.end(), [&](const Viewpoint& v) {
      return std::hypot(p.x - v.at.x, p.y - v.at.y) < kMinCornerDistanceM;
    });
  });
}

}  // namespace smartobj::core::robot

#include "core/robot/viewpoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace smartobj::core::robot {
namespace {

using common::Point2D;
using common::distance;

double angle_between(double a, double b) { return std::abs(common::wrap_angle(a - b)); }

// A floor plan of `extent` with one closed square of walls from `lo` to `hi`.
FloorPlan walled_square(Point2D extent, Point2D lo, Point2D hi) {
  FloorPlan plan;
  plan.min = {0, 0};
  plan.max = extent;
  plan.walls = {{lo, {hi.x, lo.y}}, {{hi.x, lo.y}, hi}, {hi, {lo.x, hi.y}}, {{lo.x, hi.y}, lo}};
  return plan;
}

TEST(Viewpoints, TheFirstFacesTheRobotAndTheNextLieSixtyDegreesAround) {
  const Point2D robot{0.0, 0.0}, estimate{4.0, 0.0};
  std::vector<Viewpoint> tried;
  const auto first = next_viewpoint(nullptr, robot, estimate, 1.5, tried);
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->at.x, 2.5, 1e-9);
  EXPECT_NEAR(first->at.y, 0.0, 1e-9);
  tried.push_back(*first);
  for (int k = 0; k < 4; ++k) {
    const auto next = next_viewpoint(nullptr, robot, estimate, 1.5, tried);
    ASSERT_TRUE(next) << k;
    EXPECT_NEAR(distance(next->at, estimate), 1.5, 1e-9);
    for (const auto& v : tried) EXPECT_GE(angle_between(next->bearing_rad, v.bearing_rad), std::numbers::pi / 3 - 1e-9);
    tried.push_back(*next);
  }
}

TEST(Viewpoints, InACornerASecondLookComesFromHalfAMetreAway) {
  // A 3 m square room; the object's estimate 0.3 m from two walls. Every reachable point on the rings lies
  // within 45 degrees of the first viewpoint's direction, so the 60-degree rule alone gives up after one look.
  const GridPlanner planner(walled_square({3, 3}, {0, 0}, {3, 3}));
  const Point2D robot{1.0, 1.0}, estimate{2.7, 2.7};
  std::vector<Viewpoint> tried;
  const auto first = next_viewpoint(&planner, robot, estimate, 1.5, tried);
  ASSERT_TRUE(first);
  EXPECT_NEAR(first->bearing_rad, -0.75 * std::numbers::pi, 1e-9);  // toward the robot
  tried.push_back(*first);
  const auto second = next_viewpoint(&planner, robot, estimate, 1.5, tried);
  ASSERT_TRUE(second);
  EXPECT_LT(angle_between(second->bearing_rad, first->bearing_rad), std::numbers::pi / 3);  // the fallback
  EXPECT_GE(distance(second->at, first->at), 0.5);
  EXPECT_TRUE(planner.free(second->at));
  EXPECT_TRUE(planner.walls_clear(second->at, estimate));
  ASSERT_FALSE(second->path.empty());
  EXPECT_EQ(second->path.back().x, second->at.x);
  EXPECT_EQ(second->path.back().y, second->at.y);
}

TEST(Viewpoints, NoneWhenNothingOnTheRingsIsReachable) {
  // The estimate in a closed 1 m cell: no ring point is free.
  const GridPlanner planner(walled_square({6, 6}, {2, 2}, {3, 3}));
  EXPECT_FALSE(next_viewpoint(&planner, {5.0, 5.0}, {2.5, 2.5}, 1.5, {}));
}

}  // namespace
}  // namespace smartobj::core::robot

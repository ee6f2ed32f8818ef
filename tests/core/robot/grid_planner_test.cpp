#include "core/robot/grid_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/rng.hpp"
#include "core/robot/coverage_route.hpp"
#include "tests/core/robot/floor_plans.hpp"

namespace smartobj::core::robot {
namespace {

using common::Point2D;
using test::room_with_door;

// Every point of every segment from `from` through `path` is free (sampled every 1 cm).
void expect_path_free(const GridPlanner& planner, Point2D from, const std::vector<Point2D>& path) {
  Point2D a = from;
  for (const Point2D& b : path) {
    const double length = common::distance(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(length / 0.01)));
    for (int k = 0; k <= n; ++k) {
      const Point2D p{a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n};
      ASSERT_TRUE(planner.free(p)) << "(" << p.x << ", " << p.y << ") on segment (" << a.x << ", " << a.y << ")-("
                                   << b.x << ", " << b.y << ")";
    }
    a = b;
  }
}


// The office of the issue: outer walls 0.2 m, drywall 0.1 m with four doors, one desk.
FloorPlan office() {
  FloorPlan plan;
  plan.min = {0, 0};
  plan.max = {10, 8};
  plan.walls = {{{0, 0}, {10, 0}, 0.2},     {{10, 0}, {10, 8}, 0.2},     {{10, 8}, {0, 8}, 0.2},
                {{0, 8}, {0, 0}, 0.2},      {{4, 0}, {4, 2.9}, 0.1},     {{4, 4.1}, {4, 5.9}, 0.1},
                {{4, 7.1}, {4, 8}, 0.1},    {{4, 4.5}, {6.4, 4.5}, 0.1}, {{7.6, 4.5}, {10, 4.5}, 0.1}};
  plan.boxes = {{{2.5, 2.0, 0.0}, 1.4, 0.7}};
  return plan;
}

// The y where the path crosses the line x = x_line, or NaN if it never does.
double crossing_y(Point2D from, const std::vector<Point2D>& path, double x_line) {
  Point2D a = from;
  for (const Point2D& b : path) {
    if ((a.x - x_line) * (b.x - x_line) <= 0 && a.x != b.x) return a.y + (b.y - a.y) * (x_line - a.x) / (b.x - a.x);
    a = b;
  }
  return std::nan("");
}

TEST(GridPlanner, FreeRespectsClearanceAndBounds) {
  const GridPlanner planner(room_with_door());
  EXPECT_TRUE(planner.free({1.5, 2.0}));
  EXPECT_FALSE(planner.free({2.8, 1.0}));    // 0.15 m from the drywall surface
  EXPECT_TRUE(planner.free({2.5, 1.0}));     // 0.45 m from it
  EXPECT_FALSE(planner.free({0.3, 2.0}));    // 0.2 m from the outer wall surface
  EXPECT_FALSE(planner.free({-1.0, 2.0}));   // outside the bounds
  EXPECT_TRUE(planner.free({3.0, 2.0}));     // the middle of the door
}

TEST(GridPlanner, PathGoesThroughTheDoorOverFreeSpace) {
  const GridPlanner planner(room_with_door());
  const Point2D from{1.0, 0.8}, to{5.0, 0.8};
  const auto path = planner.plan(from, to);
  ASSERT_TRUE(path.has_value());
  ASSERT_FALSE(path->empty());
  EXPECT_DOUBLE_EQ(path->back().x, to.x);
  EXPECT_DOUBLE_EQ(path->back().y, to.y);
  const double y = crossing_y(from, *path, 3.0);
  EXPECT_GT(y, 1.5);
  EXPECT_LT(y, 2.5);
  expect_path_free(planner, from, *path);
  // Shortcutting leaves corners only: a door detour needs a handful of waypoints, not a cell per step.
  EXPECT_LE(path->size(), 6u);
  EXPECT_GT(GridPlanner::path_length(from, *path), 4.0);
  EXPECT_LT(GridPlanner::path_length(from, *path), 6.0);
}

// The smallest obstacle distance along the path (sampled every 1 cm).
double min_clearance(const GridPlanner& planner, Point2D from, const std::vector<Point2D>& path) {
  double d = 1e9;
  Point2D a = from;
  for (const Point2D& b : path) {
    const int n = std::max(1, static_cast<int>(std::ceil(common::distance(a, b) / 0.01)));
    for (int k = 0; k <= n; ++k)
      d = std::min(d, planner.obstacle_distance({a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n}));
    a = b;
  }
  return d;
}

TEST(GridPlanner, PathsKeepOffWallsWhenTheyCan) {
  // Without the clearance cost the path through the door grazes a jamb; with it, it keeps nearer the middle.
  GridPlannerConfig tight;
  tight.preferred_clearance_m = tight.clearance_m;
  const GridPlanner hugging(room_with_door(), tight), keeping_off(room_with_door());
  const Point2D from{1.0, 0.8}, to{5.0, 0.8};
  const auto a = hugging.plan(from, to), b = keeping_off.plan(from, to);
  ASSERT_TRUE(a && b);
  const double da = min_clearance(hugging, from, *a), db = min_clearance(keeping_off, from, *b);
  EXPECT_GE(da, tight.clearance_m - 1e-9);
  EXPECT_GT(db, da + 0.03) << "hugging " << da << ", keeping off " << db;
}

TEST(GridPlanner, EnclosedGoalHasNoPath) {
  FloorPlan plan = room_with_door();
  // A closed 2 x 2 m cell in the right half.
  plan.walls.push_back({{4, 1}, {5.8, 1}, 0.1});
  plan.walls.push_back({{5.8, 1}, {5.8, 3}, 0.1});
  plan.walls.push_back({{5.8, 3}, {4, 3}, 0.1});
  plan.walls.push_back({{4, 3}, {4, 1}, 0.1});
  const GridPlanner planner(plan);
  ASSERT_TRUE(planner.free({4.9, 2.0}));
  EXPECT_FALSE(planner.plan({1.0, 2.0}, {4.9, 2.0}).has_value());
}

// Glass keeps the robot out but not the camera: a path around it, a line of sight through it.
TEST(GridPlanner, AGlassWallBlocksThePathNotTheSight) {
  FloorPlan plan = room_with_door();
  plan.walls.push_back({{4, 1}, {5.8, 1}, 0.1});
  plan.walls.push_back({{5.8, 1}, {5.8, 3}, 0.1});
  plan.walls.push_back({{5.8, 3}, {4, 3}, 0.1});
  plan.walls.push_back({{4, 3}, {4, 1}, 0.1, true});
  const GridPlanner planner(plan);
  const Point2D outside{3.3, 2.0}, inside{4.9, 2.0};
  EXPECT_FALSE(planner.walls_clear(outside, inside));
  EXPECT_TRUE(planner.sight_clear(outside, inside));
  EXPECT_FALSE(planner.plan(outside, inside).has_value()) << "the glass cell has no door";
  EXPECT_FALSE(planner.sight_clear({4.9, 0.5}, inside)) << "the drywall side still hides it";
}

// A pose estimate outside the building (drift through the outer wall) plans from the nearest free cell inside
// instead of finding no path at all; a goal out there still has none.
TEST(GridPlanner, AStartOutsideTheWallsPlansFromTheNearestFreeCell) {
  const GridPlanner planner(room_with_door());
  const Point2D lost{2.0, -1.2}, goal{2.0, 2.0};
  const auto path = planner.plan(lost, goal);
  ASSERT_TRUE(path.has_value());
  EXPECT_TRUE(planner.free(path->front())) << "the first waypoint is the free cell it starts from";
  EXPECT_FALSE(planner.plan(goal, lost).has_value());
}

TEST(GridPlanner, BlockedStartAndGoalSnap) {
  const GridPlanner planner(room_with_door());
  const Point2D from{2.85, 1.0};  // 0.1 m from the drywall: blocked
  ASSERT_FALSE(planner.free(from));
  const auto path = planner.plan(from, {0.2, 3.9});  // goal in the corner: blocked too
  ASSERT_TRUE(path.has_value());
  // The first waypoint is the snapped start on the same side of the wall, the last the snapped goal.
  EXPECT_TRUE(planner.free(path->front()));
  EXPECT_LT(path->front().x, 3.0);
  EXPECT_LT(common::distance(path->front(), from), 0.5);
  EXPECT_TRUE(planner.free(path->back()));
  EXPECT_LT(common::distance(path->back(), {0.2, 3.9}), 1.5);
  expect_path_free(planner, path->front(), std::vector<Point2D>(path->begin() + 1, path->end()));
}

TEST(GridPlanner, GoalFarFromFreeSpaceHasNoPath) {
  FloorPlan plan = room_with_door();
  plan.boxes.push_back({{4.5, 2.0, 0.0}, 3.0, 3.5});  // fills most of the right half
  const GridPlanner planner(plan);
  EXPECT_FALSE(planner.plan({1.0, 2.0}, {4.5, 2.0}).has_value());
}

TEST(GridPlanner, WallsClear) {
  const GridPlanner planner(room_with_door());
  EXPECT_TRUE(planner.walls_clear({1.0, 2.0}, {5.0, 2.0}));   // through the door
  EXPECT_FALSE(planner.walls_clear({1.0, 1.0}, {5.0, 1.0}));  // through the drywall
  EXPECT_FALSE(planner.walls_clear({1.0, 3.0}, {5.0, 3.5}));
  EXPECT_TRUE(planner.walls_clear({1.0, 1.0}, {2.0, 3.0}));   // inside one room
  EXPECT_FALSE(planner.walls_clear({1.0, 1.0}, {3.0, 1.5}));  // ending on the door jamb counts as blocked

  FloorPlan with_desk = room_with_door();
  with_desk.boxes.push_back({{1.5, 2.0, 0.0}, 1.0, 1.0});
  EXPECT_TRUE(GridPlanner(with_desk).walls_clear({0.5, 2.0}, {2.5, 2.0}));  // furniture does not block sight
}

TEST(GridPlanner, RotatedBoxBlocks) {
  FloorPlan plan;
  plan.max = {6, 6};
  // A 3 x 0.4 m box turned 45 degrees about (3, 3): its ends are near (1.94, 1.94) and (4.06, 4.06).
  plan.boxes.push_back({{3.0, 3.0, std::numbers::pi / 4}, 3.0, 0.4});
  const GridPlanner planner(plan);
  EXPECT_FALSE(planner.free({2.0, 2.0}));  // on the box's axis
  EXPECT_FALSE(planner.free({3.2, 3.2}));
  EXPECT_TRUE(planner.free({2.0, 4.0}));   // 1.41 m off the axis
  EXPECT_TRUE(planner.free({4.5, 1.5}));
  EXPECT_TRUE(planner.free({4.4, 3.0}));   // inside the box if it were not turned; 0.79 m from it as it is
  const Point2D from{1.5, 4.5}, to{4.5, 1.5};
  const auto path = planner.plan(from, to);
  ASSERT_TRUE(path.has_value());
  expect_path_free(planner, from, *path);
  EXPECT_GT(GridPlanner::path_length(from, *path), common::distance(from, to) + 0.2);  // it went around
}

TEST(GridPlanner, NearestFree) {
  const GridPlanner planner(room_with_door());
  const auto free_point = planner.nearest_free({2.9, 1.0});
  ASSERT_TRUE(free_point.has_value());
  EXPECT_TRUE(planner.free(*free_point));
  // The drywall surface is at x = 2.95, so free centres have x <= 2.63: the grid's nearest is at 2.55.
  EXPECT_NEAR(free_point->x, 2.55, 1e-9);
  EXPECT_NEAR(free_point->y, 1.0, 0.051);  // 0.95 or 1.05: equally near, up to rounding
  // A free point gives its own cell centre.
  const auto own = planner.nearest_free({1.52, 2.03});
  ASSERT_TRUE(own.has_value());
  EXPECT_NEAR(own->x, 1.55, 1e-9);
  EXPECT_NEAR(own->y, 2.05, 1e-9);
  // Nothing free within a small radius of the wall.
  EXPECT_FALSE(planner.nearest_free({2.95, 1.0}, 0.2).has_value());
}

TEST(GridPlanner, SamePlanTwice) {
  const FloorPlan plan = office();
  const GridPlanner a(plan), b(plan);
  const auto pa = a.plan({0.8, 0.9}, {9.0, 6.0});
  const auto pb = b.plan({0.8, 0.9}, {9.0, 6.0});
  const auto pa2 = a.plan({0.8, 0.9}, {9.0, 6.0});
  ASSERT_TRUE(pa && pb && pa2);
  ASSERT_EQ(pa->size(), pb->size());
  ASSERT_EQ(pa->size(), pa2->size());
  for (std::size_t i = 0; i < pa->size(); ++i) {
    EXPECT_EQ((*pa)[i].x, (*pb)[i].x);
    EXPECT_EQ((*pa)[i].y, (*pb)[i].y);
    EXPECT_EQ((*pa)[i].x, (*pa2)[i].x);
    EXPECT_EQ((*pa)[i].y, (*pa2)[i].y);
  }
}

TEST(GridPlanner, OfficeFromCornerToFarRoomPassesADoor) {
  const GridPlanner planner(office());
  const Point2D from{0.8, 0.9}, to{9.0, 6.0};
  const auto path = planner.plan(from, to);
  ASSERT_TRUE(path.has_value());
  expect_path_free(planner, from, *path);
  EXPECT_DOUBLE_EQ(path->back().x, 9.0);
  EXPECT_DOUBLE_EQ(path->back().y, 6.0);
  const double y = crossing_y(from, *path, 4.0);
  const bool west_door = y > 2.9 && y < 4.1, north_door = y > 5.9 && y < 7.1;
  EXPECT_TRUE(west_door || north_door) << "crosses x = 4 at y = " << y;
  EXPECT_LE(path->size(), 8u);
}

TEST(GridPlanner, RandomOfficePlansAreFreeAndEndAtTheGoal) {
  // Many start/goal pairs, so exact segment checks and snapping meet corners, jambs and the desk.
  const GridPlanner planner(office());
  auto rng = common::Rng::stream(7, "grid_planner_test");
  int planned = 0;
  for (int k = 0; k < 40; ++k) {
    const Point2D from{rng.uniform(0.3, 9.7), rng.uniform(0.3, 7.7)}, to{rng.uniform(0.3, 9.7), rng.uniform(0.3, 7.7)};
    const auto path = planner.plan(from, to);
    if (!path) continue;
    ++planned;
    ASSERT_FALSE(path->empty());
    if (planner.free(to)) {
      EXPECT_EQ(path->back().x, to.x);
      EXPECT_EQ(path->back().y, to.y);
    }
    // From a blocked start, the first leg leaves the blocked zone; everything after it is free.
    const bool start_free = planner.free(from);
    expect_path_free(planner, start_free ? from : path->front(),
                     std::vector<Point2D>(path->begin() + (start_free ? 0 : 1), path->end()));
  }
  EXPECT_GE(planned, 36);  // only points deep in a wall or the desk fail to snap
}

// What a stalled robot would add to its map: a 0.3 m box where it thinks its front is.
FloorPlan with_box(FloorPlan plan, Point2D at) {
  plan.boxes.push_back({{at.x, at.y, 0.0}, 0.3, 0.3});
  return plan;
}

TEST(AddedPathLength, ABoxInTheOnlyDoorCutsTheGoalOff) {
  const GridPlanner before(room_with_door());
  const GridPlanner after(with_box(room_with_door(), {3.0, 2.0}));
  EXPECT_TRUE(std::isinf(added_path_length(before, after, {1, 2}, {5, 2})));
}

TEST(AddedPathLength, ABoxInOneOfTwoDoorsIsALongDetour) {
  // The south-east door (x = 4, y 2.9-4.1) closed: from the west room to the south-east room by the north-east one.
  const GridPlanner before(office());
  const GridPlanner after(with_box(office(), {4.0, 3.5}));
  const double detour = added_path_length(before, after, {2.5, 3.5}, {5.5, 2.5});
  EXPECT_GT(detour, 5.0);
  EXPECT_TRUE(std::isfinite(detour));
}

TEST(AddedPathLength, ABoxInOpenFloorCostsLittleAndAnUnreachableGoalNothing) {
  const GridPlanner before(office());
  const GridPlanner after(with_box(office(), {2.0, 4.0}));
  // Straight through the box's place before; around it (0.3 m plus the clearance on the way) after.
  const double detour = added_path_length(before, after, {1.5, 4.0}, {3.0, 4.0});
  EXPECT_GT(detour, 0.2);
  EXPECT_LT(detour, 1.5);
  // Neither planner reaches a goal inside a closed box of the plan: nothing is lost by learning.
  FloorPlan closed = room_with_door();
  closed.walls.push_back({{4.5, 0.5}, {5.5, 0.5}, 0.1});
  closed.walls.push_back({{5.5, 0.5}, {5.5, 1.5}, 0.1});
  closed.walls.push_back({{5.5, 1.5}, {4.5, 1.5}, 0.1});
  closed.walls.push_back({{4.5, 1.5}, {4.5, 0.5}, 0.1});
  const GridPlanner closed_before(closed), closed_after(with_box(closed, {4.0, 2.0}));
  EXPECT_EQ(added_path_length(closed_before, closed_after, {1, 2}, {5.0, 1.0}), 0.0);
}

TEST(CoverageRoute, WithoutPlannerIsALawnMowerOverTheInsetBounds) {
  const FloorPlan plan = office();
  const auto route = coverage_route(plan, 2.0, 0.8);
  ASSERT_FALSE(route.empty());
  // Lanes along x (the longer side) at y = 1, 3, 5, 7: centred in [0.8, 7.2].
  EXPECT_DOUBLE_EQ(route.front().x, 0.8);
  EXPECT_DOUBLE_EQ(route.front().y, 1.0);
  EXPECT_DOUBLE_EQ(route.back().y, 7.0);
  for (const Point2D& p : route) {
    EXPECT_GE(p.x, 0.8 - 1e-9);
    EXPECT_LE(p.x, 9.2 + 1e-9);
    EXPECT_GE(p.y, 0.8 - 1e-9);
    EXPECT_LE(p.y, 7.2 + 1e-9);
  }
  // Successive lanes run in opposite directions.
  const std::size_t per_lane = route.size() / 4;
  EXPECT_DOUBLE_EQ(route[per_lane - 1].x, 9.2);
  EXPECT_DOUBLE_EQ(route[per_lane].x, 9.2);
  EXPECT_DOUBLE_EQ(route[per_lane].y, 3.0);
}

TEST(CoverageRoute, WithPlannerStaysFreeAndVisitsEveryRoom) {
  const FloorPlan plan = office();
  const GridPlanner planner(plan);
  const auto route = coverage_route(plan, 2.0, 0.8, &planner);
  ASSERT_GE(route.size(), 2u);
  for (const Point2D& p : route) {
    EXPECT_TRUE(planner.free(p)) << p.x << ", " << p.y;
    EXPECT_GE(p.x, plan.min.x);
    EXPECT_LE(p.x, plan.max.x);
    EXPECT_GE(p.y, plan.min.y);
    EXPECT_LE(p.y, plan.max.y);
  }
  expect_path_free(planner, route.front(), std::vector<Point2D>(route.begin() + 1, route.end()));
  bool west = false, south_east = false, north_east = false;
  for (const Point2D& p : route) {
    west = west || p.x < 4.0;
    south_east = south_east || (p.x > 4.0 && p.y < 4.5);
    north_east = north_east || (p.x > 4.0 && p.y > 4.5);
  }
  EXPECT_TRUE(west && south_east && north_east);
}

TEST(CoverageRoute, ClosedRoomAtTheFirstLanePointDoesNotStrandTheRoute) {
  FloorPlan plan = office();
  // A closed 1.6 x 1.6 m store room around the first lane point (0.8, 1.0).
  plan.walls.push_back({{0.1, 1.8}, {1.8, 1.8}, 0.1});
  plan.walls.push_back({{1.8, 1.8}, {1.8, 0.1}, 0.1});
  const GridPlanner planner(plan);
  ASSERT_TRUE(planner.free({0.8, 1.0}));
  const auto route = coverage_route(plan, 2.0, 0.8, &planner);
  ASSERT_GE(route.size(), 10u);
  for (const Point2D& p : route) EXPECT_FALSE(p.x < 1.8 && p.y < 1.8) << p.x << ", " << p.y;
  expect_path_free(planner, route.front(), std::vector<Point2D>(route.begin() + 1, route.end()));
}

}  // namespace
}  // namespace smartobj::core::robot

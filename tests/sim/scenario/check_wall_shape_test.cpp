// A wall outline Box2D or the camera could not build, or a polygon typed out of order, is refused at the
// point or list that makes it so.
#include <gtest/gtest.h>

#include "tests/support/load_error.hpp"

namespace smartobj::sim::scenario {
namespace {

using test::load_error;

std::string with_wall(const std::string& wall) {
  return "world:\n  bounds: {min: [0, 0], max: [6, 5]}\n  walls:\n    - " + wall + "\nrobot:\n  start: {x: 5, y: 4}\n";
}

TEST(CheckWallShape, ARepeatedPointIsNamedWhereItIsWritten) {
  EXPECT_EQ(load_error(with_wall("{points: [[3, 0], [3, 0]]}")),
            "test.yaml:4:25: error: world.walls[0].points[1]: (3, 0) repeats the point before it (a segment needs a "
            "length)");
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [2, 1], [2, 1], [2, 2]]}")),
            "test.yaml:4:34: error: world.walls[0].polygon[2]: (2, 1) repeats the point before it (a segment needs a "
            "length)");
}

TEST(CheckWallShape, APolygonThatRepeatsItsFirstPointIsTold) {
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [2, 1], [2, 2], [1, 1]]}")),
            "test.yaml:4:42: error: world.walls[0].polygon[3]: (1, 1) repeats the first point (a polygon closes "
            "itself: leave it out)");
}

TEST(CheckWallShape, APolygonOnOneLineHasNoArea) {
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [2, 1], [4, 1]]}")),
            "test.yaml:4:17: error: world.walls[0].polygon: the points lie on one line (the polygon has no area)");
}

TEST(CheckWallShape, ASelfCrossingOrFoldedPolygonIsOutOfOrder) {
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [2, 2], [1, 2], [2, 1]]}")),
            "test.yaml:4:17: error: world.walls[0].polygon: edges [0]-[1] and [2]-[3] cross or touch (the points are "
            "out of order)");
  // A spike: the outline runs back along its own edge.
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [3, 1], [2, 1], [2, 2]]}")),
            "test.yaml:4:17: error: world.walls[0].polygon: edges [0]-[1] and [2]-[3] cross or touch (the points are "
            "out of order)");
}

TEST(CheckWallShape, OrdinaryOutlinesLoad) {
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [2, 1], [2, 2], [1, 2]]}")), "");
  EXPECT_EQ(load_error(with_wall("{polygon: [[1, 1], [3, 1], [3, 3], [2, 2], [1, 3]]}")), "");  // concave
  // A polyline may cross itself: that is two walls meeting, not an outline out of order.
  EXPECT_EQ(load_error(with_wall("{points: [[1, 1], [2, 2], [1, 2], [2, 1]]}")), "");
}

}  // namespace
}  // namespace smartobj::sim::scenario

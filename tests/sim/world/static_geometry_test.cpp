#include "sim/world/static_geometry.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>

#include "tests/sim/world/test_scenarios.hpp"

namespace smartobj::sim::world {
namespace {

TEST(StaticGeometry, BoundsBecomeFourWallsOutsideTheBounds) {
  scenario::Scenario s;
  s.bounds = {{0.0, 0.0}, {10.0, 8.0}};
  const auto g = build_static_geometry(s);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].kind, ObstacleKind::kBoundary);
  EXPECT_DOUBLE_EQ(g[0].pose.y + g[0].half_y_m, 0.0);   // bottom: inner face on y = 0
  EXPECT_DOUBLE_EQ(g[1].pose.x - g[1].half_x_m, 10.0);  // right
  EXPECT_DOUBLE_EQ(g[2].pose.y - g[2].half_y_m, 8.0);   // top
  EXPECT_DOUBLE_EQ(g[3].pose.x + g[3].half_x_m, 0.0);   // left
}

TEST(StaticGeometry, WallSegmentsOverlapAtCornersAndPolygonsClose) {
  scenario::Scenario s;
  scenario::Wall room;
  room.points = {{1.0, 1.0}, {3.0, 1.0}, {3.0, 2.0}};
  room.closed = true;
  room.thickness_m = 0.2;
  room.material = "glass";
  s.walls.push_back(room);
  const auto g = build_static_geometry(s);
  ASSERT_EQ(g.size(), 4u + 3u);
  const Obstacle& first = g[4];
  EXPECT_EQ(first.kind, ObstacleKind::kWall);
  EXPECT_EQ(first.material, "glass");
  EXPECT_DOUBLE_EQ(first.pose.x, 2.0);
  EXPECT_DOUBLE_EQ(first.half_x_m, 1.0 + 0.1);
  EXPECT_DOUBLE_EQ(first.half_y_m, 0.1);
  EXPECT_NEAR(g[5].pose.theta, std::numbers::pi / 2.0, 1e-12);
  EXPECT_EQ(g[6].source_index, 0u);  // the closing segment
}

TEST(StaticGeometry, ObjectsOnDesksAreNotObstacles) {
  scenario::Scenario s;
  scenario::SceneObject floor_box, desk_box, bin;
  floor_box.name = "crate";
  desk_box.name = "mug";
  desk_box.base_z_m = 0.75;
  bin.name = "bin";
  bin.shape = scenario::Shape::kCylinder;
  bin.size_x_m = 0.4;
  s.objects = {floor_box, desk_box, bin};
  scenario::Furniture desk;
  desk.pose = {2.0, 2.0, 0.3};
  s.furniture.push_back(desk);
  const auto g = build_static_geometry(s);
  ASSERT_EQ(g.size(), 4u + 1u + 2u);
  EXPECT_EQ(g[4].kind, ObstacleKind::kFurniture);
  EXPECT_DOUBLE_EQ(g[4].half_x_m, 0.5);
  EXPECT_EQ(g[5].source_index, 0u);
  EXPECT_EQ(g[6].source_index, 2u);
  EXPECT_EQ(g[6].shape, ObstacleShape::kCircle);
  EXPECT_DOUBLE_EQ(g[6].radius_m, 0.2);
}

TEST(StaticGeometry, DegenerateWallsAreErrorsThatSayWhere) {
  scenario::Scenario s;
  scenario::Wall w;
  w.points = {{1.0, 1.0}, {1.0, 1.0}};
  w.where = {"office.yaml", 12, 5};
  s.walls.push_back(w);
  try {
    build_static_geometry(s);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("office.yaml:12:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("zero length"), std::string::npos) << e.what();
  }
  s.walls[0].points = {{1.0, 1.0}};
  EXPECT_THROW(build_static_geometry(s), std::invalid_argument);
  s.walls[0].points = {{1.0, 1.0}, {2.0, 1.0}};
  s.walls[0].thickness_m = 0.0;
  EXPECT_THROW(build_static_geometry(s), std::invalid_argument);
}

}  // namespace
}  // namespace smartobj::sim::world

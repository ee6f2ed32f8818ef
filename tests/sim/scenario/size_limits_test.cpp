// Sizes and coordinates the physics, the camera or the planning grid cannot simulate are refused where they
// are written, with the range that is accepted.
#include <gtest/gtest.h>

#include "tests/support/load_error.hpp"

namespace smartobj::sim::scenario {
namespace {

using test::load_error;
using test::room_with;

TEST(SizeLimits, AnObjectTooLargeToSimulateIsRefusedAtItsSize) {
  EXPECT_EQ(load_error(room_with("objects:\n  - {name: a, pose: {x: 2, y: 4}, shape: cylinder, diameter_m: 1e20, "
                                 "height_m: 0.3, texture: metal}\n")),
            "test.yaml:8:64: error: objects[0].diameter_m: expected a number in [0.01, 5], got 1e+20");
  EXPECT_EQ(load_error(room_with("objects:\n  - {name: a, pose: {x: 2, y: 4}, size_m: [0.2, 0], height_m: 0.3, "
                                 "texture: metal}\n")),
            "test.yaml:8:49: error: objects[0].size_m[1]: expected a number in [0.01, 5], got 0");
}

TEST(SizeLimits, FurnitureOutsideItsRangeIsRefused) {
  const std::string yaml =
      "world:\n  bounds: {min: [0, 0], max: [6, 5]}\n  furniture:\n"
      "    - {pose: {x: 3, y: 3}, size_m: [30, 0.6]}\nrobot:\n  start: {x: 1, y: 1}\n";
  EXPECT_EQ(load_error(yaml), "test.yaml:4:37: error: world.furniture[0].size_m[0]: expected a number in [0.05, 20], got 30");
}

TEST(SizeLimits, BoundsFarOutOrTooLargeAreRefused) {
  EXPECT_EQ(load_error("world:\n  bounds: {min: [0, 0], max: [1e20, 5]}\nrobot:\n  start: {x: 1, y: 1}\n"),
            "test.yaml:2:31: error: world.bounds.max[0]: expected a number in [-1000, 1000], got 1e+20");
  EXPECT_EQ(load_error("world:\n  bounds: {min: [0, 0], max: [500, 5]}\nrobot:\n  start: {x: 1, y: 1}\n"),
            "test.yaml:2:11: error: world.bounds: 500 m x 5 m, expected at most 200 m on each side");
}

}  // namespace
}  // namespace smartobj::sim::scenario

// Sizes and coordinates the physics, the camera or the planning grid cannot simulate are refused where they
// are written, with the range that is accepted.
#include <gtest/gtest.h>

#include "sim/scenario/size_limits.hpp"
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

// 65,000 motes validated and then ran for hours: refused at the first object past the limit, saying why.
TEST(SizeLimits, MoreMotesThanARunCanSimulateAreRefusedAtTheFirstOneTooMany) {
  auto motes = [](int n) {
    std::string yaml = "world:\n  bounds: {min: [0, 0], max: [200, 200]}\nrobot:\n  start: {x: 0.5, y: 0.5}\nobjects:\n";
    for (int i = 0; i < n; ++i)
      yaml += "  - {name: o" + std::to_string(i) + ", mote_id: " + std::to_string(i + 1) + ", pose: {x: " +
              std::to_string(2 + (i % 100) * 1.5) + ", y: " + std::to_string(2 + (i / 100) * 1.5) +
              "}, size_m: [0.1, 0.1], height_m: 0.1, texture: metal}\n";
    return yaml;
  };
  EXPECT_EQ(load_error(motes(static_cast<int>(kMaxMotes))), "");
  const std::string error = load_error(motes(static_cast<int>(kMaxMotes) + 1));
  EXPECT_EQ(error.rfind("test.yaml:" + std::to_string(6 + kMaxMotes) + ":5: error: objects[" + std::to_string(kMaxMotes) +
                            "]: more than 256 smart objects (motes)",
                        0),
            0u)
      << error;
  // Dummy objects carry no mote: any number of them is only geometry.
  std::string dummies = motes(static_cast<int>(kMaxMotes));
  dummies += "  - {name: extra, pose: {x: 190, y: 190}, size_m: [0.1, 0.1], height_m: 0.1, texture: metal}\n";
  EXPECT_EQ(load_error(dummies), "");
}

TEST(SizeLimits, ACameraOfMorePixelsThanARunCanRenderIsRefused) {
  EXPECT_EQ(load_error(room_with("camera: {width: 1920, height: 1080}\n")), "");
  EXPECT_EQ(load_error(room_with("camera: {width: 4096, height: 480}\n")), "");
  const std::string error = load_error(room_with("camera: {width: 4096, height: 4096}\n"));
  EXPECT_EQ(error.rfind("test.yaml:7:10: error: camera: 4096 x 4096 = 16777216 pixels, more than the 2073600 (1920 x 1080)", 0),
            0u)
      << error;
  EXPECT_NE(load_error(room_with("camera: {height: 4096}\n")).find("camera: 640 x 4096"), std::string::npos);
}

}  // namespace
}  // namespace smartobj::sim::scenario

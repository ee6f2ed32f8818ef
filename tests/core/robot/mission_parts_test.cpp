// The mission's small parts: where a frame's robot pose is taken from, where a sighting puts the object,
// and which recognitions the mission refuses to act on (for their shape, or for where the floor plan puts them).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/robot/object_sighting.hpp"
#include "core/robot/pose_track.hpp"
#include "tests/core/robot/floor_plans.hpp"

namespace smartobj::core::robot {
namespace {

using common::Pose2D;
using common::Time;

TEST(PoseTrack, InterpolatesBetweenSamplesTheShortWayRoundAndClamps) {
  PoseTrack track;
  track.push(Time::ms(0), {0, 0, 3.0});
  track.push(Time::ms(100), {1, 2, -3.0});  // crossed +-pi: the short way is +0.28 rad
  const Pose2D mid = track.at(Time::ms(50));
  EXPECT_NEAR(mid.x, 0.5, 1e-12);
  EXPECT_NEAR(mid.y, 1.0, 1e-12);
  EXPECT_NEAR(std::abs(mid.theta), std::numbers::pi, 1e-9);
  EXPECT_NEAR(track.at(Time::ms(-5)).x, 0.0, 1e-12);
  EXPECT_NEAR(track.at(Time::ms(500)).y, 2.0, 1e-12);
  EXPECT_NEAR(track.yaw_rate(Time::ms(0), Time::ms(100)), (2 * std::numbers::pi - 6.0) / 0.1, 1e-9);
}

TEST(PoseTrack, ForgetsWhatIsOlderThanItsSpan) {
  PoseTrack track(Time::s(1));
  for (int i = 0; i <= 30; ++i) track.push(Time::ms(100 * i), {static_cast<double>(i), 0, 0});
  EXPECT_NEAR(track.at(Time::ms(0)).x, 20.0, 1e-12);  // clamped to the oldest kept sample (t = 2 s)
}

TEST(ObjectSighting, WithoutIntrinsicsPutsTheObjectAlongTheBearingFromTheCamera) {
  const CameraMount2D mount{0.15, 0.0, 0.0};
  vision::Recognition r;
  r.present = true;
  r.bearing_rad = std::numbers::pi / 2;  // to the left
  r.distance_m = 2.0;
  const auto p = sighted_position({1.0, 1.0, 0.0}, mount, r, {});
  EXPECT_NEAR(p.x, 1.15, 1e-12);
  EXPECT_NEAR(p.y, 3.0, 1e-12);
  const auto q = sighted_position({0.0, 0.0, std::numbers::pi}, mount, r, {});  // facing -x: left is -y
  EXPECT_NEAR(q.x, -0.15, 1e-12);
  EXPECT_NEAR(q.y, -2.0, 1e-12);
}

ports::CameraIntrinsics pinhole() {
  ports::CameraIntrinsics k;
  k.fx = k.fy = 320.0;  // 90 degrees across 640 px
  k.cx = 320.0;
  k.cy = 240.0;
  k.width = 640;
  k.height = 480;
  return k;
}

TEST(ObjectSighting, TheDepthIsAlongTheOpticalAxisNotTheRay) {
  // An object 2 m ahead and 2 m to the right of a level camera: 45 degrees off-axis, at depth 2 m.
  const CameraMount2D mount{0.0, 0.0, 0.0};
  vision::Recognition r;
  r.present = true;
  r.distance_m = 2.0;
  r.centre = {320.0f + 320.0f, 240.0f};  // x = 1 at depth 1
  const auto p = sighted_position({0.0, 0.0, 0.0}, mount, r, pinhole());
  EXPECT_NEAR(p.x, 2.0, 1e-9);
  EXPECT_NEAR(p.y, -2.0, 1e-9);
}

TEST(ObjectSighting, APitchedCameraPutsAFloorObjectAtItsFloorDistance) {
  // The camera 1 m up, pitched 30 degrees down, an object centre on the floor 1.5 m ahead: depth and
  // image row from the geometry, back to the floor distance.
  const double pitch = -std::numbers::pi / 6, h = 1.0, ahead = 1.5;
  const CameraMount2D mount{0.0, 0.0, 0.0, pitch};
  const double depth = std::cos(pitch) * ahead + std::sin(pitch) * (0.0 - h);  // forward . (centre - camera)
  const double down = std::sin(pitch) * ahead - std::cos(pitch) * (0.0 - h);   // image-down . (centre - camera)
  vision::Recognition r;
  r.present = true;
  r.distance_m = depth;
  r.centre = {320.0f, static_cast<float>(240.0 + 320.0 * down / depth)};
  const auto p = sighted_position({0.0, 0.0, 0.0}, mount, r, pinhole());
  EXPECT_NEAR(p.x, ahead, 1e-5);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
}

vision::Recognition good_recognition() {
  vision::Recognition r;
  r.present = true;
  r.distance_m = 1.5;
  r.box = cv::Rect2f(300, 200, 60, 80);
  r.inlier_points = {{310, 210}, {330, 250}, {350, 270}};
  return r;
}

TEST(ObjectSighting, RefusesHugeCloseOrScatteredRecognitions) {
  ports::CameraIntrinsics k;
  k.width = 640;
  k.height = 480;
  EXPECT_TRUE(plausible_sighting(good_recognition(), k));
  auto r = good_recognition();
  r.present = false;
  EXPECT_FALSE(plausible_sighting(r, k));
  r = good_recognition();
  r.distance_m = 0.24;
  EXPECT_FALSE(plausible_sighting(r, k));
  r = good_recognition();
  r.box = cv::Rect2f(60, 30, 520, 340);  // most of the frame
  EXPECT_FALSE(plausible_sighting(r, k));
  r = good_recognition();
  r.inlier_points.push_back({600, 20});  // far outside the box
  EXPECT_FALSE(plausible_sighting(r, k));
}

// A level camera (fy 320, rows 0-480, 10 % margin: rows 48-432 are tan 0.6 above and below the axis).
TEST(ObjectSighting, TheNearestFramedDistanceKeepsTheBoxInsideTheFrame) {
  const CameraMount2D level{0.0, 0.0, 0.0};
  vision::Recognition r;
  r.present = true;
  // Bottom row 360 seen from 1.5 m: 0.5625 m below the camera, at the frame's margin row from 0.9375 m.
  r.box = cv::Rect2f(300, 300, 40, 60);
  EXPECT_NEAR(nearest_framed_distance(r, pinhole(), level, 1.5, 0.1, 0.5), 1.5 * 0.375 / 0.6, 1e-6);
  // Its top above the camera too (row 60): the top limits first.
  r.box = cv::Rect2f(300, 60, 40, 300);
  EXPECT_NEAR(nearest_framed_distance(r, pinhole(), level, 1.5, 0.1, 0.5), 1.5 * 0.5625 / 0.6, 1e-6);
  // Rows near the axis: only the width, 160 px at 1.5 m, half the frame's 640 from 0.75 m.
  r.box = cv::Rect2f(240, 220, 160, 40);
  EXPECT_NEAR(nearest_framed_distance(r, pinhole(), level, 1.5, 0.1, 0.5), 0.75, 1e-6);
  // The same bottom point (0.5625 m below, 1.5 m ahead) in a camera pitched 0.3 rad down: its lowest row
  // looks 0.3 rad further down, so the point stays framed down to 0.5625 / tan(0.3 + atan 0.6).
  const CameraMount2D down{0.0, 0.0, 0.0, -0.3};
  const double bottom_row = 240.0 + 320.0 * std::tan(std::atan(0.375) - 0.3);
  r.box = cv::Rect2f(300, 200, 40, static_cast<float>(bottom_row - 200.0));
  EXPECT_NEAR(nearest_framed_distance(r, pinhole(), down, 1.5, 0.1, 0.5), 0.5625 / std::tan(0.3 + std::atan(0.6)), 1e-4);
  // Without intrinsics: no nearer look.
  EXPECT_EQ(nearest_framed_distance(r, {}, level, 1.5, 0.1, 0.5), 1.5);
}

// room_with_door: a wall at x = 3 with its door between y = 1.5 and 2.5, the building 6 x 4 m.
TEST(ObjectSighting, RefusesWhatIsClearlyBehindAnOpaqueWallOrOutsideTheBuilding) {
  FloorPlan plan = test::room_with_door();
  const GridPlanner planner(plan);
  const Pose2D robot{0.85, 2.0, 0.0}, camera{1.0, 2.0, 0.0};
  const double slack = 0.35;
  EXPECT_TRUE(in_sight_on_plan(planner, robot, camera, {4.5, 2.0}, slack));   // through the door
  EXPECT_FALSE(in_sight_on_plan(planner, robot, camera, {4.5, 0.8}, slack));  // through the wall
  // Just past the wall: within the depth's error, an object standing against it.
  EXPECT_TRUE(in_sight_on_plan(planner, robot, camera, {3.3, 1.0}, slack));
  EXPECT_FALSE(in_sight_on_plan(planner, robot, camera, {3.3, 1.0}, 0.0));
  EXPECT_TRUE(in_sight_on_plan(planner, robot, camera, {7.0, 2.0}, slack));  // brought inside by the slack
  // Glass lets the camera through.
  plan.walls[4].transparent = true;
  EXPECT_TRUE(in_sight_on_plan(GridPlanner(plan), robot, camera, {4.5, 0.8}, slack));
  // A robot pose estimate inside the wall cannot judge: everything is allowed.
  EXPECT_TRUE(in_sight_on_plan(planner, {3.0, 0.8, 0.0}, {3.15, 0.8, 0.0}, {4.5, 0.8}, slack));
}

TEST(ObjectSighting, RefusesWhatIsOutsideThePlansBoundsWithNoWallInTheWay) {
  FloorPlan open;  // bounds only, no walls
  open.min = {0, 0};
  open.max = {6, 4};
  const GridPlanner planner(open);
  const Pose2D robot{0.85, 2.0, 0.0}, camera{1.0, 2.0, 0.0};
  EXPECT_TRUE(in_sight_on_plan(planner, robot, camera, {5.5, 2.0}, 0.35));
  EXPECT_FALSE(in_sight_on_plan(planner, robot, camera, {12.0, 2.0}, 0.35));
}

}  // namespace
}  // namespace smartobj::core::robot

// The floor compass on ray-cast floors: every pixel that sees the floor is painted by where it lands, so the
// picture is what the camera model says (lens distortion included) and the true heading is known exactly.
#include "core/vision/floor_compass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "core/vision/recogniser.hpp"

namespace smartobj::core::vision {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

ports::CameraIntrinsics camera_intrinsics(double k1 = 0.0) {
  ports::CameraIntrinsics k;
  k.fx = k.fy = 320;
  k.cx = 319.5;
  k.cy = 239.5;
  k.k1 = k1;
  k.width = 640;
  k.height = 480;
  return k;
}

const FloorCamera kCamera{0.15, 0.0, 1.0, 0.0, -10 * kDeg};

// The image a robot at `pose` (map frame) sees of a floor painted by `paint(x, y)` (grey level); walls and
// sky (rays that miss the floor) are a flat 200.
cv::Mat render(const ports::CameraIntrinsics& k, double x, double y, double theta,
               const std::function<int(double, double)>& paint) {
  cv::Mat img(k.height, k.width, CV_8UC1, cv::Scalar(200));
  const double c = std::cos(theta), s = std::sin(theta);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const auto p = floor_point(kCamera, normalised_from_pixel(k, u, v));
      if (!p) continue;
      img.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(paint(x + c * p->x - s * p->y, y + s * p->x + c * p->y));
    }
  return img;
}

// 0.5 m tiles with 2 cm grout lines, running at `grid` in the map frame.
std::function<int(double, double)> tiles(double grid) {
  return [grid](double x, double y) {
    const double c = std::cos(grid), s = std::sin(grid);
    const double a = c * x + s * y, b = -s * x + c * y;
    const auto near_line = [](double t) { return std::abs(t - 0.5 * std::round(t / 0.5)) < 0.01; };
    return near_line(a) || near_line(b) ? 90 : 190;
  };
}

TEST(FloorCompass, ReadsTheHeadingModuloNinetyDegreesFromTiles) {
  for (const double theta_deg : {0.0, 7.0, -23.0, 44.0, 131.0}) {
    for (const double grid_deg : {0.0, 15.0}) {
      SCOPED_TRACE(testing::Message() << "heading " << theta_deg << " deg, grid " << grid_deg << " deg");
      const auto k = camera_intrinsics();
      const auto r = read_floor_compass(render(k, 3.1, 2.3, theta_deg * kDeg, tiles(grid_deg * kDeg)), k, kCamera);
      ASSERT_TRUE(r.has_value());
      EXPECT_NEAR(wrap_quarter_turn(r->grid_in_robot_rad - (grid_deg - theta_deg) * kDeg), 0.0, 0.3 * kDeg);
      EXPECT_GE(r->segments, 5);
      EXPECT_GE(r->sigma_rad, FloorCompassConfig{}.min_sigma_rad);
    }
  }
}

// The cost knobs (bench/compass): a coarser Hough step and a half-resolution search still read the heading,
// the half-resolution reading less accurately (bench: 0.5 deg rms). A step that is not positive gives no
// reading.
TEST(FloorCompass, ReadsWithTheCostKnobsAndRefusesAStepThatIsNotPositive) {
  const auto k = camera_intrinsics();
  const cv::Mat img = render(k, 3.1, 2.3, 7 * kDeg, tiles(0.0));
  FloorCompassConfig p;
  p.hough_theta_rad = 3 * kDeg;
  const auto coarse = read_floor_compass(img, k, kCamera, p);
  ASSERT_TRUE(coarse.has_value());
  EXPECT_NEAR(wrap_quarter_turn(coarse->grid_in_robot_rad + 7 * kDeg), 0.0, 0.3 * kDeg);
  p.downsample = 2;
  const auto half = read_floor_compass(img, k, kCamera, p);
  ASSERT_TRUE(half.has_value());
  EXPECT_NEAR(wrap_quarter_turn(half->grid_in_robot_rad + 7 * kDeg), 0.0, 0.6 * kDeg);
  p.hough_theta_rad = 0.0;
  EXPECT_FALSE(read_floor_compass(img, k, kCamera, p).has_value());
  p.hough_theta_rad = -1.0;
  EXPECT_FALSE(read_floor_compass(img, k, kCamera, p).has_value());
}

TEST(FloorCompass, UndistortsBeforeProjecting) {
  const auto k = camera_intrinsics(-0.08);
  const auto r = read_floor_compass(render(k, 1.0, 1.0, 20 * kDeg, tiles(0.0)), k, kCamera);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->grid_in_robot_rad, -20 * kDeg, 0.3 * kDeg);
}

// Nothing to read: a plain floor, and a floor whose only lines run radially from the camera's foot, which
// is what the vertical edges of walls and furniture look like once projected (and what a reading must
// not be taken from).
TEST(FloorCompass, GivesNoReadingWithoutAGrid) {
  const auto k = camera_intrinsics();
  EXPECT_FALSE(read_floor_compass(render(k, 0, 0, 0, [](double, double) { return 150; }), k, kCamera).has_value());
  // Spokes 3 degrees apart ahead of the robot, like the edges of a doorway and a desk in front of it.
  const auto radial = [](double x, double y) {
    const double a = std::atan2(y, x - 0.15) / (3 * kDeg);
    return std::abs(a) < 2.5 && std::abs(a - std::round(a)) < 0.2 ? 80 : 190;
  };
  const cv::Mat spokes = render(k, 0, 0, 0, radial);
  EXPECT_FALSE(read_floor_compass(spokes, k, kCamera).has_value());
  EXPECT_FALSE(read_floor_compass(cv::Mat(), k, kCamera).has_value());
}

TEST(FloorCompass, FloorPointsLieOnTheFloorWherePitchAndHeightPutThem) {
  // The optical axis, pitched 10 degrees down from 1 m: the floor 1 / tan(10 deg) ahead of the camera.
  const auto p = floor_point(kCamera, {0.0, 0.0});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 0.15 + 1.0 / std::tan(10 * kDeg), 1e-9);
  EXPECT_NEAR(p->y, 0.0, 1e-12);
  EXPECT_FALSE(floor_point(kCamera, {0.0, -0.3}).has_value());  // above the horizon
  const auto left = floor_point(kCamera, {-0.5, 0.4});
  ASSERT_TRUE(left.has_value());
  EXPECT_GT(left->y, 0.0);  // image left is the robot's left
}

}  // namespace
}  // namespace smartobj::core::vision

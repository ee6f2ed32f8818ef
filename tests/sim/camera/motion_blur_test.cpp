// Motion blur: an in-place turn smears a vertical edge over f * omega * T pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sim/camera/simulated_camera.hpp"
#include "tests/sim/camera/test_scenes.hpp"

namespace smartobj::sim::camera {
namespace {

using core::common::Pose2D;

// Width of an edge's transition along the middle row: the derivative of the normalised profile is a
// box of width L for a linear ramp, whose variance is L^2 / 12 (robust to the sub-frame staircase).
double transition_width(const cv::Mat& bgr) {
  cv::Mat grey;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  std::vector<double> row(grey.cols);
  for (int y = grey.rows / 2 - 10; y < grey.rows / 2 + 10; ++y)
    for (int x = 0; x < grey.cols; ++x) row[x] += grey.at<std::uint8_t>(y, x);
  double sum = 0, mean = 0, var = 0;
  std::vector<double> d(grey.cols - 1);
  for (int x = 0; x + 1 < grey.cols; ++x) {
    d[x] = std::max(0.0, row[x + 1] - row[x]);
    sum += d[x];
    mean += d[x] * (x + 0.5);
  }
  mean /= sum;
  for (int x = 0; x + 1 < grey.cols; ++x) var += d[x] * (x + 0.5 - mean) * (x + 0.5 - mean);
  return std::sqrt(12.0 * var / sum);
}

Scene edge_scene() {
  Scene s = testing::void_scene();
  Solid wall;  // a tall white slab whose left edge is straight ahead at mid-exposure
  wall.pose = {3.0, -1.5, 0.0};
  wall.size_x = 0.05;
  wall.size_y = 3.0;
  wall.size_z = 2.0;
  wall.texture = testing::flat({255, 255, 255});
  s.objects.push_back(wall);
  return s;
}

CameraConfig edge_camera(double exposure_ms) {
  CameraConfig c = testing::clean_camera();
  c.mount = {0, 0, 0.3, 0, 0};
  c.exposure.fixed_exposure_ms = exposure_ms;
  c.sensor.reference_exposure_ms = exposure_ms;  // same brightness whatever T is
  c.blur.max_subframes = 64;
  return c;
}

TEST(MotionBlur, SharpWhenStill) {
  const CapturedFrame f = render_one_shot(edge_scene(), edge_camera(30), {}, 0.0, 0.0, 30);
  EXPECT_EQ(f.subframes, 1);
  EXPECT_LT(transition_width(f.frame.image), 2.0);
}

// Sub-frames are jittered by sub-pixel offsets so their mean is anti-aliased; without that, each edge
// snaps to a pixel boundary and a 9.6 px smear measured 8.5 px (-11 %); with it 9.2 px.
TEST(MotionBlur, TurnSmearsEdgeOverFocalTimesAngle) {
  for (const auto& [omega, t_ms] :
       std::vector<std::pair<double, double>>{{1.0, 30.0}, {2.0, 40.0}, {-1.5, 20.0}, {-1.5, 50.0}, {4.0, 30.0}}) {
    const CapturedFrame f = render_one_shot(edge_scene(), edge_camera(t_ms), {}, 0.0, omega, t_ms);
    const double expected = f.frame.intrinsics.fx * std::abs(omega) * t_ms * 1e-3;
    EXPECT_GT(f.subframes, 1);
    EXPECT_NEAR(f.expected_motion_px, expected, 1e-6);
    EXPECT_NEAR(transition_width(f.frame.image), expected, 0.10 * expected) << "omega " << omega << " T " << t_ms;
  }
}

TEST(MotionBlur, SubframesGrowWithMotionUpToTheCap) {
  const CameraConfig c = edge_camera(30);
  SimulatedCamera cam(edge_scene(), c, 0);
  EXPECT_EQ(cam.subframes_for(0.0), 1);
  EXPECT_EQ(cam.subframes_for(5.2), 6);
  EXPECT_EQ(cam.subframes_for(1000.0), c.blur.max_subframes);
}

}  // namespace
}  // namespace smartobj::sim::camera

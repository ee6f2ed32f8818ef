// The renderer's geometry agrees with the pinhole model the core will assume.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include "sim/camera/simulated_camera.hpp"
#include "tests/sim/camera/test_scenes.hpp"

namespace smartobj::sim::camera {
namespace {

using core::common::Pose2D;
using core::common::Time;

// Pinhole projection of a world point seen from camera pose p (OpenCV pixel convention).
cv::Point2d project(const core::ports::CameraIntrinsics& k, const CameraPose3D& p, double X, double Y, double Z) {
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw), cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double d[3] = {X - p.x, Y - p.y, Z - p.z};
  const double f[3] = {cy * cp, sy * cp, sp}, r[3] = {sy, -cy, 0};
  const double u[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]};
  const double zc = d[0] * f[0] + d[1] * f[1] + d[2] * f[2];
  const double xc = d[0] * r[0] + d[1] * r[1] + d[2] * r[2];
  const double yc = -(d[0] * u[0] + d[1] * u[1] + d[2] * u[2]);  // image y points down
  return {k.fx * xc / zc + k.cx, k.fy * yc / zc + k.cy};
}

TEST(Projection, BoxCornersLandOnPinholePixels) {
  unsetenv("DISPLAY");  // rendering is headless by construction
  Scene scene = testing::void_scene();
  Solid box;
  box.pose = {3.0, 0.4, 0.5};
  box.base_z = 0.2;
  box.size_x = 0.6;
  box.size_y = 0.4;
  box.size_z = 0.5;
  box.texture = testing::flat({255, 255, 255});
  scene.objects.push_back(box);
  CameraConfig config = testing::clean_camera();
  config.mount = {0.15, -0.05, 0.35, 0.08, 0.0};
  const Pose2D robot{0.2, -0.1, 0.12};

  const CapturedFrame shot = render_one_shot(scene, config, robot);
  cv::Mat grey, mask;
  cv::cvtColor(shot.frame.image, grey, cv::COLOR_BGR2GRAY);
  cv::threshold(grey, mask, 128, 255, cv::THRESH_BINARY);
  const cv::Rect seen = cv::boundingRect(mask);
  ASSERT_GT(seen.area(), 1000);

  // A convex solid's silhouette has the bounding box of its projected corners.
  const CameraPose3D cam = camera_pose(robot, config.mount);
  EXPECT_NEAR(shot.camera_pose_mid.x, cam.x, 1e-12);
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  const double c = std::cos(box.pose.theta), s = std::sin(box.pose.theta);
  for (int i = 0; i < 8; ++i) {
    const double lx = (i & 1 ? 0.5 : -0.5) * box.size_x, ly = (i & 2 ? 0.5 : -0.5) * box.size_y;
    const double z = box.base_z + (i & 4 ? box.size_z : 0.0);
    const cv::Point2d p = project(shot.frame.intrinsics, cam, box.pose.x + c * lx - s * ly, box.pose.y + s * lx + c * ly, z);
    u0 = std::min(u0, p.x), u1 = std::max(u1, p.x), v0 = std::min(v0, p.y), v1 = std::max(v1, p.y);
  }
  // Pixel centres at integers: the first covered column is the first centre right of the edge.
  EXPECT_NEAR(seen.x, u0, 1.0);
  EXPECT_NEAR(seen.x + seen.width - 1, u1, 1.0);
  EXPECT_NEAR(seen.y, v0, 1.0);
  EXPECT_NEAR(seen.y + seen.height - 1, v1, 1.0);
}

TEST(Projection, IntrinsicsFollowTheFieldOfView) {
  const auto k = intrinsics(CameraConfig{});
  EXPECT_NEAR(k.fx, 320.0, 1e-9);  // 640 px, 90 degrees
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

TEST(Projection, DistortionMovesAnOffAxisPointAsTheModelSays) {
  Scene scene = testing::void_scene();
  Solid dot;  // a small bright cube well off the axis
  dot.pose = {2.0, 1.2, 0.0};
  dot.base_z = 0.25;
  dot.size_x = 0.002;  // a thin card facing the camera: its centroid is its centre
  dot.size_y = dot.size_z = 0.1;
  dot.texture = testing::flat({255, 255, 255});
  scene.objects.push_back(dot);
  CameraConfig config = testing::clean_camera();
  config.mount = {0, 0, 0.3, 0, 0};
  config.k1 = -0.2;
  config.k2 = 0.03;
  const CapturedFrame shot = render_one_shot(scene, config, {});
  cv::Mat grey;
  cv::cvtColor(shot.frame.image, grey, cv::COLOR_BGR2GRAY);
  const cv::Moments m = cv::moments(grey, false);
  ASSERT_GT(m.m00, 0);
  // Where the model puts the cube's centre (a small target's centroid follows its centre closely).
  const auto& k = shot.frame.intrinsics;
  const double xn = -1.2 / 2.0, yn = -(0.3 - 0.3) / 2.0;
  const double r2 = xn * xn + yn * yn, f = 1 + k.k1 * r2 + k.k2 * r2 * r2;
  EXPECT_NEAR(m.m10 / m.m00, k.fx * xn * f + k.cx, 1.5);
  EXPECT_NEAR(m.m01 / m.m00, k.fy * yn * f + k.cy, 1.5);
}

}  // namespace
}  // namespace smartobj::sim::camera

namespace smartobj::sim::camera {
namespace {

// A label must read left to right and upright: red left half, blue right half, green top band.
TEST(Projection, TexturesAreNotMirroredOnBoxesOrCylinders) {
  cv::Mat label(64, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  label(cv::Rect(32, 0, 32, 64)).setTo(cv::Scalar(255, 0, 0));
  label(cv::Rect(0, 0, 64, 16)).setTo(cv::Scalar(0, 255, 0));
  struct Case {
    Shape shape;
    double yaw;
  };
  // A box shows the whole label on every side; a cylinder's side facing the camera at yaw 0 is the
  // middle of the label (s = 0.5), where red meets blue.
  for (const Case c : {Case{Shape::kBox, 0.0}, Case{Shape::kBox, 1.5707963267948966},
                       Case{Shape::kBox, 3.141592653589793}, Case{Shape::kCylinder, 0.0}}) {
    Scene scene = testing::void_scene();
    Solid s;
    s.shape = c.shape;
    s.pose = {1.5, 0.0, c.yaw};
    s.size_x = s.size_y = s.size_z = 0.6;
    s.texture = TextureSpec::from_image(label);
    scene.objects.push_back(s);
    CameraConfig config = testing::clean_camera();
    config.mount = {0, 0, 0.3, 0, 0};
    const cv::Mat img = render_one_shot(scene, config, {}).frame.image;
    const cv::Vec3b left = img.at<cv::Vec3b>(250, 300), right = img.at<cv::Vec3b>(250, 340);
    EXPECT_GT(left[2], 200) << "left half red, shape " << static_cast<int>(c.shape) << " yaw " << c.yaw;
    EXPECT_GT(right[0], 200) << "right half blue, shape " << static_cast<int>(c.shape) << " yaw " << c.yaw;
    if (c.shape != Shape::kBox) continue;
    int top_row = 0;  // first non-background row in the middle column: the top edge of the facing side
    while (top_row < img.rows && img.at<cv::Vec3b>(top_row, 300) == cv::Vec3b(0, 0, 0)) ++top_row;
    // Skip the box's top face (seen edge-on from 0.3 m height under a 0.6 m top: it is above the eye,
    // so not visible) and read the band just below the edge.
    EXPECT_GT(img.at<cv::Vec3b>(top_row + 4, 300)[1], 200) << "green band on top, yaw " << c.yaw;
  }
}

}  // namespace
}  // namespace smartobj::sim::camera

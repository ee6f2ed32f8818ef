// Reference views for descriptor clouds, frame/video output, and the Camera port's event timing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "sim/camera/camera_port.hpp"
#include "sim/camera/frame_output.hpp"
#include "sim/camera/reference_views.hpp"
#include "tests/sim/camera/test_scenes.hpp"
#include "tests/support/scratch_dir.hpp"

namespace smartobj::sim::camera {
namespace {

using namespace core::common::time_literals;

Solid mug() {
  Solid m;
  m.shape = Shape::kCylinder;
  m.size_x = 0.25;
  m.size_z = 0.3;
  m.texture = TextureSpec::named("mug");
  return m;
}

// Pixels that differ from the flat background.
cv::Rect object_box(const cv::Mat& bgr, cv::Scalar background) {
  cv::Mat diff, mask;
  cv::absdiff(bgr, background, diff);
  cv::cvtColor(diff, mask, cv::COLOR_BGR2GRAY);
  cv::threshold(mask, mask, 3, 255, cv::THRESH_BINARY);
  return cv::boundingRect(mask);
}

TEST(ReferenceViews, RingIsCentredAndShrinksWithDistance) {
  CameraConfig c;
  c.width = 320;
  c.height = 240;
  ReferenceViewConfig o;
  o.aim_pitch = true;
  ReferenceViewRenderer views(mug(), c, o);
  const auto ring = views.render_ring({1.0, 3.0, 5.0}, 30.0);
  ASSERT_EQ(ring.size(), 36u);
  double area_prev = 1e9;
  for (int d = 0; d < 3; ++d) {
    const cv::Rect box = object_box(ring[d * 12].image, o.background_bgr);
    EXPECT_NEAR(box.x + 0.5 * box.width, 0.5 * c.width, 2.0);
    EXPECT_NEAR(box.y + 0.5 * box.height, 0.5 * c.height, 6.0);  // the top cap shows when looking down
    EXPECT_LT(box.area(), area_prev);
    area_prev = box.area();
    // Projected width ~ f * diameter / distance.
    EXPECT_NEAR(box.width, views.intrinsics().fx * 0.25 / ring[d * 12].distance_m, 3.0);
  }
  // Different bearings see different sides of the label.
  EXPECT_GT(cv::norm(ring[0].image, ring[3].image, cv::NORM_L1), 0.0);
  EXPECT_NEAR(ring[3].bearing_rad, std::acos(0.0), 1e-12);
}

// What a view's image scale measures is the depth of the object's centre along the optical axis, which
// each cloud entry carries, not its range: a level camera 0.75 m up sees a mug on the floor 1.2 m away
// (27 degrees below the axis) as wide as depth 1.2 m gives, not as the 1.34 m range would.
TEST(ReferenceViews, DepthIsAlongTheOpticalAxisAndSetsTheImageScale) {
  CameraConfig c;
  c.width = 640;
  c.height = 480;
  c.mount.height = 0.75;
  c.mount.pitch = 0.0;
  ReferenceViewRenderer views(mug(), c, ReferenceViewConfig{});
  const ReferenceView v = views.render(1.2, 0.0);
  const double centre_z = 0.15, range = std::hypot(1.2, 0.75 - centre_z);
  EXPECT_NEAR(v.depth_m, 1.2, 1e-12);
  const cv::Rect box = object_box(v.image, ReferenceViewConfig{}.background_bgr);
  const double fx = views.intrinsics().fx;
  EXPECT_LT(std::abs(box.width - fx * 0.25 / v.depth_m), std::abs(box.width - fx * 0.25 / range));
  EXPECT_NEAR(box.width, fx * 0.25 / v.depth_m, 3.0);
  c.mount.pitch = -0.3;  // pitched down: depth = cos(p) d + sin(p) (centre_z - camera z)
  ReferenceViewRenderer pitched(mug(), c, ReferenceViewConfig{});
  EXPECT_NEAR(pitched.render(1.2, 0.0).depth_m, std::cos(-0.3) * 1.2 + std::sin(-0.3) * (centre_z - 0.75), 1e-12);
}

// A small object's view is magnified to min_object_px, centred, and its image scale still says where the
// robot's camera would see it that size: at depth / zoom, the scale a 1 m view has at 1 / zoom m.
TEST(ReferenceViews, SmallObjectsAreMagnifiedAtTheSameScaleLaw) {
  CameraConfig c;
  c.mount.height = 1.0;
  c.mount.pitch = -0.17;
  Solid small = mug();
  small.size_x = small.size_y = 0.1;
  small.size_z = 0.12;
  small.base_z = 0.75;
  ReferenceViewConfig o;
  o.min_object_px = 160;
  o.max_zoom = 16;  // 0.12 m at 2 m is 19 px: zoom 8.3
  ReferenceViewRenderer zoomed(small, c, o);
  ReferenceViewRenderer plain(small, c, ReferenceViewConfig{});
  const ReferenceView z = zoomed.render(2.0, 0.0), p = plain.render(2.0, 0.0);
  const double fx = plain.intrinsics().fx;
  EXPECT_NEAR(z.zoom, 160.0 / (fx * 0.12 / z.depth_m), 1e-9);
  EXPECT_DOUBLE_EQ(p.zoom, 1.0);
  EXPECT_DOUBLE_EQ(z.depth_m, p.depth_m);
  const cv::Rect zb = object_box(z.image, o.background_bgr), pb = object_box(p.image, o.background_bgr);
  EXPECT_NEAR(zb.width, fx * 0.1 / (z.depth_m / z.zoom), 3.0);
  EXPECT_NEAR(zb.width, z.zoom * pb.width, 0.1 * zb.width);
  EXPECT_NEAR(zb.x + 0.5 * zb.width, 0.5 * c.width, 2.0);
  EXPECT_NEAR(zb.y + 0.5 * zb.height, 0.5 * c.height, 8.0);
  // The ring keeps each plain view before its magnified one.
  const auto ring = zoomed.render_ring({2.0}, 180.0);
  ASSERT_EQ(ring.size(), 4u);
  EXPECT_DOUBLE_EQ(ring[0].zoom, 1.0);
  EXPECT_GT(ring[1].zoom, 1.0);
  EXPECT_EQ(cv::norm(ring[0].image, p.image, cv::NORM_INF), 0.0);
  // A view already large enough is not magnified; max_zoom caps the rest.
  EXPECT_DOUBLE_EQ(zoomed.render(0.2, 0.0).zoom, 1.0);
  o.max_zoom = 2.0;
  EXPECT_DOUBLE_EQ(ReferenceViewRenderer(small, c, o).render(2.0, 0.0).zoom, 2.0);
}

TEST(FrameOutput, PngErrorsNameThePathAndVideoIsWritten) {
  const cv::Mat img(48, 64, CV_8UC3, cv::Scalar(10, 200, 30));
  try {
    save_png("/no/such/dir/frame.png", img);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/dir/frame.png"), std::string::npos);
  }
  const auto path = (smartobj::test::temp_path("smartobj_camera_test.mp4")).string();
  std::string written;
  {
    VideoRecorder video(path, 10.0, img.size());
    for (int i = 0; i < 5; ++i) video.write(img);
    EXPECT_EQ(video.frames_written(), 5);
    EXPECT_THROW(video.write(cv::Mat(10, 10, CV_8UC3)), std::invalid_argument);
    written = video.path();
  }
  EXPECT_GT(std::filesystem::file_size(written), 0u);
  std::filesystem::remove(written);
}

// A mug 2 m ahead, seen by a 160 x 120 camera at 10 frames a second.
Scene mug_ahead() {
  Scene scene = testing::void_scene();
  scene.objects.push_back(mug());
  scene.objects.back().pose = {2.0, 0.0, 0.0};
  return scene;
}

CameraConfig small_streaming_camera() {
  CameraConfig c;
  c.width = 160;
  c.height = 120;
  c.frame_rate_hz = 10.0;
  return c;
}

TEST(CameraPort, FramesEndOnThePeriodAndCarryTheirTruth) {
  kernel::Simulator sim;
  const Scene scene = mug_ahead();
  const CameraConfig c = small_streaming_camera();
  SimulatedCamera camera(scene, c, 3);
  CameraPort port(sim, camera, constant_twist_history({}, core::common::Time::zero(), 0.5, 0.0));
  std::vector<core::common::Time> stamps;
  std::vector<double> truth_x;
  port.set_frame_handler([&](const core::ports::CameraFrame& f) {
    stamps.push_back(f.exposure_end);
    EXPECT_EQ(f.pixels().size(), cv::Size(160, 120));
  });
  port.set_truth_sink([&](const CapturedFrame& f) { truth_x.push_back(f.camera_pose_end.x); });
  port.set_streaming(true);
  sim.run_until(350_ms);
  port.set_streaming(false);
  sim.run_until(1_s);
  ASSERT_EQ(stamps, (std::vector<core::common::Time>{100_ms, 200_ms, 300_ms}));
  ASSERT_EQ(truth_x.size(), 3u);
  EXPECT_NEAR(truth_x[2], 0.5 * 0.3 + c.mount.x, 1e-9);  // robot at 0.5 m/s, camera ahead of its centre
}

// A frame is rendered only when its pixels are asked for, and then exactly as if it had been rendered at
// once: its noise depends on its own exposure alone, not on the frames skipped before it.
TEST(CameraPort, OnlyFramesWhosePixelsAreAskedForAreRenderedAndTheyAreTheSame) {
  kernel::Simulator sim;
  const Scene scene = mug_ahead();
  const CameraConfig c = small_streaming_camera();
  const PoseHistory history = constant_twist_history({}, core::common::Time::zero(), 0.5, 0.3);
  SimulatedCamera camera(scene, c, 3);
  CameraPort port(sim, camera, history);
  int delivered = 0;
  cv::Mat third;
  port.set_frame_handler([&](const core::ports::CameraFrame& f) {
    if (++delivered == 3) third = f.pixels().clone();
  });
  port.set_streaming(true);
  sim.run_until(450_ms);
  EXPECT_EQ(delivered, 4);
  EXPECT_EQ(camera.frames_rendered(), 1u);
  SimulatedCamera eager(scene, c, 3);
  const cv::Mat expected = eager.capture(history, 300_ms).frame.image;
  ASSERT_EQ(third.size(), expected.size());
  EXPECT_EQ(cv::norm(third, expected, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace smartobj::sim::camera

namespace smartobj::sim::camera {
namespace {

// Several renderers in one thread (a run's camera beside a reference-view renderer) and renderers in
// other threads (Monte Carlo workers) must not disturb each other.
TEST(SceneRendererContexts, InterleavedAndThreadedRenderersAgree) {
  Scene a = testing::void_scene(), b = testing::void_scene();
  a.objects.push_back(mug());
  a.objects.back().pose = {1.5, 0.0, 0.0};
  b.objects.push_back(mug());
  b.objects.back().pose = {2.5, 0.3, 1.0};
  b.objects.back().texture = TextureSpec::named("book");
  CameraConfig c;
  c.width = 160;
  c.height = 120;
  const CameraPose3D pose{0, 0, 0.3, 0, 0};
  auto solo = [&](const Scene& s) {
    SceneRenderer r(s, intrinsics(c), c.near_m, c.far_m);
    return r.render(pose).clone();
  };
  const cv::Mat ref_a = solo(a), ref_b = solo(b);
  ASSERT_GT(cv::norm(ref_a, ref_b, cv::NORM_INF), 0.0);
  SceneRenderer ra(a, intrinsics(c), c.near_m, c.far_m), rb(b, intrinsics(c), c.near_m, c.far_m);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(cv::norm(ra.render(pose), ref_a, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(rb.render(pose), ref_b, cv::NORM_INF), 0.0);
  }
  cv::Mat from_thread;
  std::thread worker([&] { from_thread = solo(b); });
  worker.join();
  EXPECT_EQ(cv::norm(from_thread, ref_b, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(ra.render(pose), ref_a, cv::NORM_INF), 0.0);
}

}  // namespace
}  // namespace smartobj::sim::camera

namespace smartobj::sim::camera {
namespace {

TEST(SceneRendererContexts, FlatColourRendersUntexturedAtItsColour) {
  Scene s = testing::void_scene();
  Solid wall;
  wall.pose = {1.0, 0.0, 0.0};
  wall.size_x = 0.05;
  wall.size_y = wall.size_z = 3.0;
  wall.texture = TextureSpec::colour({30, 120, 210});
  s.objects.push_back(wall);
  CameraConfig c;
  c.width = 160;
  c.height = 120;
  SceneRenderer r(s, intrinsics(c), c.near_m, c.far_m);
  const cv::Vec4b px = r.render({0, 0, 0.3, 0, 0}).at<cv::Vec4b>(60, 80);
  EXPECT_NEAR(px[0], 30, 1);
  EXPECT_NEAR(px[1], 120, 1);
  EXPECT_NEAR(px[2], 210, 1);
}

}  // namespace
}  // namespace smartobj::sim::camera

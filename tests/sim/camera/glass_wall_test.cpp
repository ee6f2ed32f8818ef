// Glass walls: the camera sees what stands behind a pane (slightly tinted), not behind a painted wall, and
// the blended pane keeps rendering deterministic and leaves what stands in front of it untouched.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sim/camera/scene_renderer.hpp"
#include "tests/sim/camera/test_scenes.hpp"

namespace smartobj::sim::camera {
namespace {

using testing::clean_camera;
using testing::void_scene;

// A poster-like box 3 m ahead of the camera, its face a grey-level noise pattern (every pixel different).
Scene poster_behind(bool with_wall, bool glass) {
  Scene s = void_scene();
  cv::Mat img(64, 64, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(img, cv::RNG::UNIFORM, cv::Scalar::all(20), cv::Scalar::all(235));
  Solid poster;
  poster.pose = {3.0, 0.0, 0.0};
  poster.base_z = 0.5;
  poster.size_x = 0.05;
  poster.size_y = 1.0;
  poster.size_z = 1.0;
  poster.texture = TextureSpec::from_image(img);
  s.objects.push_back(poster);
  if (with_wall) {
    Wall w;
    w.a = {1.5, -3.0};
    w.b = {1.5, 3.0};
    w.texture = TextureSpec::colour({210, 222, 225});
    w.glass = glass;
    s.walls.push_back(w);
  }
  return s;
}

const CameraPose3D kEye{0.0, 0.0, 1.0, 0.0, 0.0};

cv::Mat render_grey(const Scene& s) {
  const CameraConfig c = clean_camera();
  SceneRenderer r(s, intrinsics(c), c.near_m, c.far_m);
  cv::Mat grey;
  cv::cvtColor(r.render(kEye), grey, cv::COLOR_BGRA2GRAY);
  return grey;
}

// The poster's face seen from kEye (1 m wide, 1 m tall, centred 1 m up, 3 m ahead), shrunk to stay inside.
cv::Rect poster_rect(const cv::Mat& img) {
  const auto k = intrinsics(clean_camera());
  const int half = static_cast<int>(0.4 * k.fx / 2.975);
  return cv::Rect(static_cast<int>(k.cx) - half, static_cast<int>(k.cy) - half, 2 * half, 2 * half) &
         cv::Rect(0, 0, img.cols, img.rows);
}

double correlation(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat fa, fb;
  a.convertTo(fa, CV_64F);
  b.convertTo(fb, CV_64F);
  fa -= cv::mean(fa);
  fb -= cv::mean(fb);
  return fa.dot(fb) / std::sqrt(fa.dot(fa) * fb.dot(fb) + 1e-12);
}

TEST(GlassWall, ObjectBehindGlassIsSeenAndBehindDrywallIsNot) {
  const cv::Mat open = render_grey(poster_behind(false, false));
  const cv::Mat glass = render_grey(poster_behind(true, true));
  const cv::Mat drywall = render_grey(poster_behind(true, false));
  const cv::Rect r = poster_rect(open);
  cv::Scalar mean, sd_open, sd;
  cv::meanStdDev(open(r), mean, sd_open);
  ASSERT_GT(sd_open[0], 20.0) << "the poster's pattern must be in the frame without a wall";
  // Through glass: the same pattern, its contrast reduced by about the pane's opacity (0.12).
  EXPECT_GT(correlation(open(r), glass(r)), 0.98);
  cv::meanStdDev(glass(r), mean, sd);
  EXPECT_GT(sd[0], 0.8 * sd_open[0]);
  const double tint = cv::norm(open(r), glass(r), cv::NORM_L1) / r.area();
  EXPECT_GT(tint, 2.0) << "the pane must show (a slight tint)";
  EXPECT_LT(tint, 40.0) << "the pane must be mostly clear";
  // Behind a painted wall: one flat colour, nothing of the pattern.
  cv::meanStdDev(drywall(r), mean, sd);
  EXPECT_LT(sd[0], 1.0);
}

TEST(GlassWall, PaneLeavesWhatIsInFrontUntouched) {
  // The same poster moved in front of the pane (1 m ahead): the pane is drawn last without depth writes,
  // but the depth test still keeps it off the nearer poster.
  Scene in_front = poster_behind(true, true);
  in_front.objects[0].pose.x = 1.0;
  Scene alone = in_front;
  alone.walls.clear();
  const cv::Mat a = render_grey(in_front), b = render_grey(alone);
  const auto k = intrinsics(clean_camera());
  const int half = static_cast<int>(0.4 * k.fx / 0.975);
  const cv::Rect r = cv::Rect(static_cast<int>(k.cx) - half, static_cast<int>(k.cy) - half, 2 * half, 2 * half) &
                     cv::Rect(0, 0, a.cols, a.rows);
  EXPECT_EQ(cv::norm(a(r), b(r), cv::NORM_INF), 0.0);
}

TEST(GlassWall, RenderingIsDeterministic) {
  const cv::Mat a = render_grey(poster_behind(true, true)), b = render_grey(poster_behind(true, true));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
}

TEST(GlassWall, BadGlazingIsRejected) {
  Scene s = poster_behind(true, true);
  s.walls[0].glazing.opacity = 1.5;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s.walls[0].glazing.opacity = 0.1;
  s.walls[0].glazing.frame_m = 2.0;
  EXPECT_THROW(validate(s), std::invalid_argument);
}

}  // namespace
}  // namespace smartobj::sim::camera

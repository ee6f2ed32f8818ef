// Sensor and exposure: determinism, noise level, and the exposure-gain trade in dim light.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include "sim/camera/simulated_camera.hpp"
#include "tests/sim/camera/test_scenes.hpp"

namespace smartobj::sim::camera {
namespace {

Scene office_corner() {
  Scene s;
  Wall wall;
  wall.a = {4, -3};
  wall.b = {4, 3};
  wall.texture = TextureSpec::named("wall_brick");
  s.walls.push_back(wall);
  Solid mug;
  mug.shape = Shape::kCylinder;
  mug.pose = {2.0, 0.2, 0.0};
  mug.size_x = 0.3;
  mug.size_z = 0.4;
  mug.texture = TextureSpec::named("mug");
  s.objects.push_back(mug);
  Solid box;
  box.pose = {2.5, -0.6, 0.4};
  box.size_x = box.size_y = box.size_z = 0.4;
  box.texture = TextureSpec::named("cereal_box");
  s.objects.push_back(box);
  s.lighting.lights.push_back({Light::Type::kPoint, 1.5, 0.0, 2.4, 0.5, 0.05});
  return s;
}

TEST(Sensor, SameSeedGivesIdenticalBytesWithoutDisplay) {
  unsetenv("DISPLAY");
  const CameraConfig c;
  const auto a = render_one_shot(office_corner(), c, {0, 0, 0.1}, 0.3, 0.8, 20, 42);
  const auto b = render_one_shot(office_corner(), c, {0, 0, 0.1}, 0.3, 0.8, 20, 42);
  const auto other = render_one_shot(office_corner(), c, {0, 0, 0.1}, 0.3, 0.8, 20, 43);
  ASSERT_EQ(a.frame.image.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(a.frame.image, b.frame.image, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a.frame.image, other.frame.image, cv::NORM_INF), 0.0);
}

TEST(Sensor, ReusedCameraIsDeterministicAndFrameTimesAreStamped) {
  SimulatedCamera cam(office_corner(), CameraConfig{}, 7);
  const auto history = constant_twist_history({}, core::common::Time::zero(), 0.2, 0.5);
  using namespace core::common::time_literals;
  const auto f1 = cam.capture(history, 100_ms);
  cam.capture(history, 167_ms);
  const auto f1_again = cam.capture(history, 100_ms);
  EXPECT_EQ(cv::norm(f1.frame.image, f1_again.frame.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(f1.frame.exposure_end, 100_ms);
  EXPECT_EQ(f1.frame.exposure_end - f1.frame.exposure_start, cam.exposure().duration);
}

// Shot noise grows as sqrt(signal); high gain in dim light makes a noisier frame.
TEST(Sensor, DimLightRaisesExposureThenGainAndNoise) {
  CameraConfig c;
  const Exposure bright = choose_exposure(c, 1.0), dim = choose_exposure(c, 0.1);
  EXPECT_NEAR(bright.duration.milliseconds(), c.sensor.reference_exposure_ms, 1e-6);
  EXPECT_DOUBLE_EQ(bright.gain, 1.0);
  EXPECT_NEAR(dim.duration.milliseconds(), c.exposure.max_exposure_ms, 1e-6);
  EXPECT_NEAR(dim.gain, 80.0 / c.exposure.max_exposure_ms, 1e-9);

  Scene flat = testing::void_scene();
  Solid card;
  card.pose = {1.0, 0, 0};
  card.size_x = 0.01;
  card.size_y = card.size_z = 3.0;
  card.texture = testing::flat({128, 128, 128});
  flat.objects.push_back(card);
  auto noise_sd = [&](double brightness) {
    flat.lighting.brightness = brightness;
    const cv::Mat img = render_one_shot(flat, c, {}, 0, 0, 0, 1).frame.image;
    cv::Scalar mean, sd;
    cv::meanStdDev(img(cv::Rect(280, 200, 80, 80)), mean, sd);
    return std::pair{mean[1], sd[1]};
  };
  const auto [m_bright, sd_bright] = noise_sd(1.0);
  const auto [m_dim, sd_dim] = noise_sd(0.1);
  EXPECT_NEAR(m_bright, 128.0, 3.0);  // auto exposure restores the nominal level
  EXPECT_NEAR(m_dim, 128.0, 3.0);
  EXPECT_GT(sd_bright, 0.3);
  EXPECT_GT(sd_dim, 1.5 * sd_bright);
}

TEST(Sensor, ClearErrorsForBadInputs) {
  Scene s = office_corner();
  s.objects[0].texture = TextureSpec::from_file("/no/such/label.png");
  try {
    SimulatedCamera cam(s, CameraConfig{}, 0);
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/label.png"), std::string::npos);
  }
  CameraConfig bad;
  bad.hfov_deg = 0;
  EXPECT_THROW(SimulatedCamera(office_corner(), bad, 0), std::invalid_argument);
}

}  // namespace
}  // namespace smartobj::sim::camera

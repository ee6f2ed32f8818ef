#include "bench/recognition/rendered_source.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"
#include "core/vision/blur_psf.hpp"
#include "sim/camera/reference_views.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/textures/smart_textures.hpp"

namespace smartobj::bench::recognition {
namespace {

using core::common::Rng;
using core::common::Time;
namespace cam = sim::camera;
constexpr double kPi = std::numbers::pi;

cam::Solid box(const std::string& name, const std::string& texture, std::uint64_t seed) {
  cam::Solid s;
  s.name = name;
  s.shape = cam::Shape::kBox;
  s.size_x = s.size_y = s.size_z = 0.30;
  s.texture = cam::TextureSpec::named(texture, seed);
  return s;
}

// Image outline (convex hull of the projected corners) of a box seen from `c`.
std::vector<cv::Point2f> project_box(const cam::Solid& s, const cam::CameraPose3D& c,
                                     const core::ports::CameraIntrinsics& k) {
  std::vector<cv::Point2f> pts;
  const double cy = std::cos(s.pose.theta), sy = std::sin(s.pose.theta);
  const double fx = std::cos(c.yaw) * std::cos(c.pitch), fy = std::sin(c.yaw) * std::cos(c.pitch), fz = std::sin(c.pitch);
  const double rx = std::sin(c.yaw), ry = -std::cos(c.yaw);  // right of the optical axis
  // down = forward x right
  const double dx = -ry * fz, dy = rx * fz, dz = ry * fx - rx * fy;
  for (int i = 0; i < 8; ++i) {
    const double lx = (i & 1 ? 0.5 : -0.5) * s.size_x, ly = (i & 2 ? 0.5 : -0.5) * s.size_y;
    const double z = s.base_z + (i & 4 ? s.size_z : 0.0);
    const double px = s.pose.x + cy * lx - sy * ly - c.x, py = s.pose.y + sy * lx + cy * ly - c.y, pz = z - c.z;
    const double depth = px * fx + py * fy + pz * fz;
    if (depth <= 0.05) return {};
    pts.emplace_back(static_cast<float>(k.cx + k.fx * (px * rx + py * ry) / depth),
                     static_cast<float>(k.cy + k.fy * (px * dx + py * dy + pz * dz) / depth));
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(pts, hull);
  return hull;
}

}  // namespace

RenderedFrameSource::RenderedFrameSource(RenderedConfig params) : params_(std::move(params)) {
  config_.exposure.mode = cam::ExposurePolicy::Mode::kFixed;
  const auto& types = sim::textures::smart_texture_types();
  const int n = std::min<int>(params_.objects, static_cast<int>(types.size()));
  for (int i = 0; i < n; ++i) {
    const std::string& t = types[static_cast<std::size_t>(i)];
    smart_.push_back(box(t, t, params_.seed));
    dummies_.push_back(box(t + "_lookalike", t + "_lookalike", params_.seed));
  }
  for (int i = n; i < static_cast<int>(types.size()) && dummies_.size() < smart_.size() + 4; ++i)
    dummies_.push_back(box(types[static_cast<std::size_t>(i)], types[static_cast<std::size_t>(i)], params_.seed));
  for (const auto& s : smart_) {
    ObjectModel m;
    m.name = s.name;
    cam::ReferenceViewRenderer r(s, config_);
    for (const auto& v : r.render_ring(params_.view_distance_m, params_.view_step_deg)) {
      cv::Mat diff, mask;
      cv::absdiff(v.image, cv::Scalar(128, 128, 128), diff);
      cv::cvtColor(diff, mask, cv::COLOR_BGR2GRAY);
      cv::threshold(mask, mask, 6, 255, cv::THRESH_BINARY);
      if (cv::countNonZero(mask) < 50) continue;
      const cv::Rect box = (cv::boundingRect(mask) + cv::Size(32, 32) - cv::Point(16, 16)) &
                           cv::Rect(0, 0, v.image.cols, v.image.rows);
      m.views.push_back({v.image(box).clone(), mask(box).clone(), v.distance_m, v.bearing_rad});
    }
    objects_.push_back(std::move(m));
  }
}

TestFrame RenderedFrameSource::frame(int index, double blur_px) const {
  Rng rng = Rng::stream(params_.seed, "rendered-frame-" + std::to_string(index));
  cam::Scene scene;
  scene.floor.texture = cam::TextureSpec::named("floor_tiles", params_.seed);
  TestFrame tf;
  const bool positive = rng.bernoulli(0.75);
  tf.object = positive ? static_cast<int>(rng.uniform_int(smart_.size())) : -1;
  // Robot at 1-3 m from the origin, looking at it with up to 20 deg of offset.
  const double d = rng.uniform(1.0, 3.0), bearing = rng.uniform(-kPi, kPi);
  core::common::Pose2D robot{d * std::cos(bearing), d * std::sin(bearing), 0};
  robot.theta = core::common::wrap_angle(bearing + kPi + rng.uniform(-0.35, 0.35));
  const double side = robot.theta + kPi / 2;
  auto put = [&](cam::Solid s, double lateral, double depth) {
    // `lateral` to the robot's left, `depth` farther from the robot than the origin.
    s.pose = {lateral * std::cos(side) + depth * std::cos(robot.theta),
              lateral * std::sin(side) + depth * std::sin(robot.theta), rng.uniform(-kPi, kPi)};
    scene.objects.push_back(s);
    return scene.objects.size() - 1;
  };
  std::size_t target = 0;
  if (positive) target = put(smart_[static_cast<std::size_t>(tf.object)], 0.0, 0.0);
  const int n_dummies = 2;
  for (int i = 0; i < n_dummies; ++i) {
    const auto& dm = dummies_[rng.uniform_int(dummies_.size())];
    put(dm, (i == 0 ? -1 : 1) * rng.uniform(0.45, 1.0), rng.uniform(-0.5, 1.5));
  }
  scene.lighting.brightness = index % 3 == 2 ? 0.3 : 1.0;
  tf.dim = index % 3 == 2;

  const cam::CameraConfig& cfg = config_;
  cam::SimulatedCamera camera(scene, cfg, rng.next_u64());
  const core::ports::CameraIntrinsics k = camera.intrinsics();
  const double T = params_.exposure_ms / 1000.0;
  const double omega = (rng.bernoulli(0.5) ? 1 : -1) * blur_px / (k.fx * T);
  const Time mid = Time::from_seconds(10.0);
  const auto history = cam::constant_twist_history(robot, mid, 0.0, omega);
  cam::Exposure ex;
  ex.duration = Time::from_seconds(T);
  ex.gain = 1.0;
  const cam::CapturedFrame cf = camera.capture(history, mid + Time::from_seconds(T / 2), ex);
  tf.frame = cf.frame;
  if (tf.frame.image.channels() == 4) cv::cvtColor(tf.frame.image, tf.frame.image, cv::COLOR_BGRA2BGR);
  if (positive) tf.outline = project_box(scene.objects[target], cf.camera_pose_mid, k);
  tf.blur_px = blur_px;
  tf.prior = core::vision::blur_prior_from_motion(k, T, omega);
  return tf;
}

}  // namespace smartobj::bench::recognition

#include "sim/camera/simulated_camera.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "core/common/rng.hpp"

namespace smartobj::sim::camera {

using core::common::Pose2D;
using core::common::Time;
using kernel::Cost;
using Scope = kernel::CostMeter::Scope;

namespace {

// Sub-pixel offsets for the sub-frames of one blurred frame: a Halton (2, 3) pattern over the pixel,
// shifted so that its mean is exactly zero (the frame's geometry does not move). The mean of the
// sub-frames then approximates a pixel's area integral instead of point samples: edges are anti-aliased
// and a smear's length is not snapped to whole pixels. A sharp frame (N = 1) is not jittered.
double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index + 1; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

std::pair<double, double> subpixel_jitter(int i, int n) {
  if (n <= 1) return {0.0, 0.0};
  double mx = 0.0, my = 0.0;
  for (int k = 0; k < n; ++k) mx += halton(k, 2), my += halton(k, 3);
  return {halton(i, 2) - mx / n, halton(i, 3) - my / n};
}

}  // namespace

SimulatedCamera::SimulatedCamera(const Scene& scene, const CameraConfig& config, std::uint64_t noise_seed)
    : config_((validate(config), config)),  // validated before anything is built from it
      k_(camera::intrinsics(config)),
      distortion_(k_),
      renderer_(scene, distortion_.render_intrinsics(), config.near_m, config.far_m),
      sensor_(config.sensor),
      noise_seed_(noise_seed) {}

Exposure SimulatedCamera::exposure() const { return choose_exposure(config_, renderer_.brightness()); }

double SimulatedCamera::expected_motion_px(const PoseHistory& history, Time start, Time end) const {
  constexpr int kSamples = 4;  // catches a turn that reverses inside the window
  double motion = 0.0;
  CameraPose3D prev = camera_pose(history(start), config_.mount);
  for (int i = 1; i < kSamples; ++i) {
    const Time t = start + Time::ns((end - start).count_ns() * i / (kSamples - 1));
    const CameraPose3D cur = camera_pose(history(t), config_.mount);
    motion += k_.fx * (std::abs(core::common::wrap_angle(cur.yaw - prev.yaw)) +
                       std::hypot(cur.x - prev.x, cur.y - prev.y) / config_.blur.parallax_depth_m);
    prev = cur;
  }
  return motion;
}

int SimulatedCamera::subframes_for(double motion_px) const {
  const int n = static_cast<int>(std::ceil(motion_px / config_.blur.max_px_per_subframe));
  return std::clamp(n, 1, config_.blur.max_subframes);
}

CapturedFrame SimulatedCamera::capture(const PoseHistory& history, Time exposure_end, const Exposure& exposure) {
  CapturedFrame out = capture_on_demand(history, exposure_end, exposure);
  out.frame.pixels();
  return out;
}

CapturedFrame SimulatedCamera::capture_on_demand(const PoseHistory& history, Time exposure_end, const Exposure& exposure) {
  CapturedFrame out;
  const Time start = exposure_end - exposure.duration;
  out.expected_motion_px = expected_motion_px(history, start, exposure_end);
  out.subframes = subframes_for(out.expected_motion_px);
  out.frame.exposure_start = start;
  out.frame.exposure_end = exposure_end;
  out.frame.gain = exposure.gain;
  out.frame.intrinsics = k_;
  out.frame.develop = [this, history, start, exposure, subframes = out.subframes] {
    return develop(history, start, exposure, subframes);
  };
  out.camera_pose_end = camera_pose(history(exposure_end), config_.mount);
  out.camera_pose_mid = camera_pose(history(start + Time::ns(exposure.duration.count_ns() / 2)), config_.mount);
  return out;
}

cv::Mat SimulatedCamera::develop(const PoseHistory& history, Time start, const Exposure& exposure, int subframes) {
  // Sub-frames at the midpoints of N equal slices of the exposure: each stands for T/N of light.
  sensor_.begin({k_.width, k_.height}, subframes);
  const int fast_from = config_.blur.fast_sampling_from;
  renderer_.set_fast_sampling(fast_from > 0 && subframes >= fast_from);
  const std::int64_t duration_ns = exposure.duration.count_ns();
  for (int i = 0; i < subframes; ++i) {
    const Time t = start + Time::ns((duration_ns * (2 * i + 1)) / (2 * subframes));
    // Not a structured binding: clang 14 (the fuzz build's compiler) cannot capture one in the lambda below.
    const std::pair<double, double> jitter = subpixel_jitter(i, subframes);
    const cv::Mat& subframe = [&]() -> const cv::Mat& {
      const Scope scope(costs_, Cost::kRendering);
      return renderer_.render(camera_pose(history(t), config_.mount), jitter.first, jitter.second);
    }();
    const Scope scope(costs_, Cost::kSensorModel);
    sensor_.add(subframe);
  }
  ++frames_rendered_;
  subframes_rendered_ += static_cast<std::uint64_t>(subframes);
  const Scope scope(costs_, Cost::kSensorModel);
  if (distortion_.enabled()) {
    distortion_.apply(sensor_.accumulator(), distorted_acc_);
    distorted_acc_.copyTo(sensor_.accumulator());
  }
  const double exposure_scale =
      renderer_.brightness() * exposure.duration.milliseconds() / config_.sensor.reference_exposure_ms;
  // The noise is a function of the seed and the exposure's end alone, so a frame developed or not leaves
  // every other frame's pixels as they were.
  std::uint64_t mix = noise_seed_ ^ static_cast<std::uint64_t>((start + exposure.duration).count_ns());
  const std::uint64_t frame_seed = core::common::splitmix64(mix);
  cv::Mat image;
  sensor_.develop(exposure_scale, exposure.gain, frame_seed, image);
  return image;
}

PoseHistory constant_twist_history(const Pose2D& pose, Time at, double v, double omega) {
  return [=](Time t) {
    const double dt = (t - at).seconds();
    const double th = pose.theta + omega * dt;
    if (std::abs(omega) < 1e-9)
      return Pose2D{pose.x + v * dt * std::cos(pose.theta), pose.y + v * dt * std::sin(pose.theta), pose.theta};
    return Pose2D{pose.x + v / omega * (std::sin(th) - std::sin(pose.theta)),
                  pose.y - v / omega * (std::cos(th) - std::cos(pose.theta)), core::common::wrap_angle(th)};
  };
}

CapturedFrame render_one_shot(const Scene& scene, const CameraConfig& config, const Pose2D& pose, double v,
                              double omega, double exposure_ms, std::uint64_t noise_seed) {
  SimulatedCamera cam(scene, config, noise_seed);
  Exposure e = cam.exposure();
  if (exposure_ms > 0.0) {
    e.duration = Time::from_seconds(exposure_ms * 1e-3);
    e.gain = config.exposure.mode == ExposurePolicy::Mode::kFixed ? config.exposure.fixed_gain : 1.0;
  }
  // The frame is stamped at exposure end; the robot is at `pose` half an exposure earlier.
  const Time end = e.duration;
  return cam.capture(constant_twist_history(pose, Time::ns(end.count_ns() / 2), v, omega), end, e);
}

}  // namespace smartobj::sim::camera

#include "sim/camera/camera_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace smartobj::sim::camera {

core::ports::CameraIntrinsics intrinsics(const CameraConfig& c) {
  core::ports::CameraIntrinsics k;
  k.width = c.width;
  k.height = c.height;
  k.fx = k.fy = 0.5 * c.width / std::tan(0.5 * core::common::deg_to_rad(c.hfov_deg));
  k.cx = 0.5 * (c.width - 1);
  k.cy = 0.5 * (c.height - 1);
  k.k1 = c.k1;
  k.k2 = c.k2;
  return k;
}

Exposure choose_exposure(const CameraConfig& c, double scene_brightness) {
  const ExposurePolicy& p = c.exposure;
  if (p.mode == ExposurePolicy::Mode::kFixed) return {core::common::Time::from_seconds(p.fixed_exposure_ms * 1e-3), p.fixed_gain};
  // Exposure x gain that brings the scene to its nominal level; spend it on time first, then on gain.
  const double product_ms = c.sensor.reference_exposure_ms / std::max(scene_brightness, 1e-6);
  const double frame_ms = 1000.0 / c.frame_rate_hz;
  const double longest = std::min(p.max_exposure_ms, frame_ms);
  const double exposure_ms = std::clamp(product_ms, p.min_exposure_ms, longest);
  const double gain = std::clamp(product_ms / exposure_ms, 1.0, p.max_gain);
  return {core::common::Time::from_seconds(exposure_ms * 1e-3), gain};
}

void validate(const CameraConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("camera config: " + what); };
  if (c.width < 16 || c.height < 16 || c.width > 8192 || c.height > 8192) fail("width/height must be in [16, 8192]");
  if (!(c.hfov_deg > 1.0 && c.hfov_deg < 170.0)) fail("hfov_deg must be in (1, 170)");
  if (!(c.frame_rate_hz > 0.0)) fail("frame_rate_hz must be > 0");
  if (!(c.near_m > 0.0 && c.far_m > c.near_m)) fail("need 0 < near_m < far_m");
  if (c.blur.max_subframes < 1 || c.blur.max_subframes > 255) fail("blur.max_subframes must be in [1, 255]");
  if (!(c.blur.max_px_per_subframe > 0.0)) fail("blur.max_px_per_subframe must be > 0");
  if (!(c.blur.parallax_depth_m > 0.0)) fail("blur.parallax_depth_m must be > 0");
  if (!(c.sensor.full_well_e > 0.0) || c.sensor.read_noise_e < 0.0) fail("sensor full_well_e > 0, read_noise_e >= 0");
  if (!(c.sensor.gamma > 0.0) || !(c.sensor.reference_exposure_ms > 0.0)) fail("sensor gamma and reference_exposure_ms > 0");
  const ExposurePolicy& p = c.exposure;
  if (p.mode == ExposurePolicy::Mode::kFixed && (!(p.fixed_exposure_ms > 0.0) || !(p.fixed_gain > 0.0)))
    fail("fixed exposure needs fixed_exposure_ms > 0 and fixed_gain > 0");
  if (p.mode == ExposurePolicy::Mode::kAuto &&
      (!(p.min_exposure_ms > 0.0) || p.max_exposure_ms < p.min_exposure_ms || p.max_gain < 1.0))
    fail("auto exposure needs 0 < min_exposure_ms <= max_exposure_ms and max_gain >= 1");
}

}  // namespace smartobj::sim::camera

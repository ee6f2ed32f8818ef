#pragma once
// Small scenes with flat, unlit colours so a rendered pixel's value says exactly what it sees.
#include <opencv2/core.hpp>

#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"

namespace smartobj::sim::camera::testing {

inline TextureSpec flat(cv::Scalar bgr) { return TextureSpec::from_image(cv::Mat(8, 8, CV_8UC3, bgr)); }

// Black void, full ambient light and no lamps: textures render at their own colour.
inline Scene void_scene() {
  Scene s;
  s.has_floor = false;
  s.background_bgr = {0, 0, 0};
  s.lighting.ambient = 1.0;
  s.lighting.lights.clear();
  return s;
}

inline CameraConfig clean_camera() {
  CameraConfig c;
  c.sensor.noise = false;
  c.exposure.mode = ExposurePolicy::Mode::kFixed;
  c.exposure.fixed_exposure_ms = c.sensor.reference_exposure_ms;
  c.exposure.fixed_gain = 1.0;
  return c;
}

}  // namespace smartobj::sim::camera::testing

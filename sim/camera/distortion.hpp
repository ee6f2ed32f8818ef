#pragma once
// Radial lens distortion (OpenCV's k1, k2 model) applied as a remap: the scene is rendered through an
// ideal pinhole wide enough to cover every distorted pixel, then resampled once per frame.
#include <opencv2/core/mat.hpp>

#include "core/ports/camera.hpp"

namespace smartobj::sim::camera {

class DistortionRemap {
 public:
  explicit DistortionRemap(const core::ports::CameraIntrinsics& k);
  bool enabled() const { return enabled_; }
  // The pinhole to render with (equal to k's when there is no distortion).
  const core::ports::CameraIntrinsics& render_intrinsics() const { return ideal_; }
  // Resamples an ideal image (any type cv::remap takes) into the distorted one.
  void apply(const cv::Mat& ideal, cv::Mat& distorted) const;

 private:
  bool enabled_ = false;
  core::ports::CameraIntrinsics ideal_;
  cv::Mat map_x_, map_y_;
};

// Normalised undistorted coordinates of a distorted normalised point (fixed-point iteration).
void undistort_normalised(double k1, double k2, double xd, double yd, double& xu, double& yu);

}  // namespace smartobj::sim::camera

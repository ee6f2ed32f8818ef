#pragma once
// Camera port: frames with their time and exposure. The true camera pose stays with the host.
#include <functional>

#include <opencv2/core/mat.hpp>

#include "core/common/time.hpp"

namespace smartobj::core::ports {

struct CameraIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  double k1 = 0, k2 = 0;                  // radial distortion (0 = ideal pinhole)
  int width = 0, height = 0;
};

// A frame's pixels may be developed on demand: a host that renders leaves `image` empty and sets `develop`,
// so a frame the core passes over (a heading already described, a turn too fast for the compass) costs no
// rendering. The core reads pixels() only; `develop` is valid only during the handler call delivering it.
struct CameraFrame {
  core::common::Time exposure_start;
  core::common::Time exposure_end;  // the frame's time stamp
  double gain = 1.0;
  mutable cv::Mat image;            // CV_8UC3 (BGR) or CV_8UC1; caches what develop() gave
  CameraIntrinsics intrinsics;
  mutable std::function<cv::Mat()> develop;

  const cv::Mat& pixels() const {
    if (develop) {
      image = develop();
      develop = nullptr;
    }
    return image;
  }
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual void set_frame_handler(std::function<void(const CameraFrame&)> handler) = 0;
  // Frames are delivered at the configured rate while streaming.
  virtual void set_streaming(bool on) = 0;
};

}  // namespace smartobj::core::ports

#include "sim/camera/distortion.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace smartobj::sim::camera {

void undistort_normalised(double k1, double k2, double xd, double yd, double& xu, double& yu) {
  xu = xd;
  yu = yd;
  for (int i = 0; i < 30; ++i) {
    const double r2 = xu * xu + yu * yu;
    const double f = 1.0 + k1 * r2 + k2 * r2 * r2;
    xu = xd / f;
    yu = yd / f;
  }
}

DistortionRemap::DistortionRemap(const core::ports::CameraIntrinsics& k) : ideal_(k) {
  ideal_.k1 = ideal_.k2 = 0.0;
  enabled_ = k.k1 != 0.0 || k.k2 != 0.0;
  if (!enabled_) return;
  cv::Mat xu(k.height, k.width, CV_64F), yu(k.height, k.width, CV_64F);
  double max_x = 0, max_y = 0;
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      undistort_normalised(k.k1, k.k2, (u - k.cx) / k.fx, (v - k.cy) / k.fy, xu.at<double>(v, u), yu.at<double>(v, u));
      max_x = std::max(max_x, std::abs(xu.at<double>(v, u)));
      max_y = std::max(max_y, std::abs(yu.at<double>(v, u)));
    }
  // Barrel distortion sees more than the pinhole does: shrink the ideal focal length until it covers.
  const double scale = std::min({1.0, (k.cx + 0.5) / (k.fx * max_x), (k.cy + 0.5) / (k.fy * max_y)});
  ideal_.fx = k.fx * scale;
  ideal_.fy = k.fy * scale;
  map_x_.create(k.height, k.width, CV_32F);
  map_y_.create(k.height, k.width, CV_32F);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      map_x_.at<float>(v, u) = static_cast<float>(ideal_.fx * xu.at<double>(v, u) + ideal_.cx);
      map_y_.at<float>(v, u) = static_cast<float>(ideal_.fy * yu.at<double>(v, u) + ideal_.cy);
    }
}

void DistortionRemap::apply(const cv::Mat& ideal, cv::Mat& distorted) const {
  cv::remap(ideal, distorted, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace smartobj::sim::camera

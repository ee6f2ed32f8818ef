#pragma once
// Baselines: OpenCV's SIFT, ORB and AKAZE with their library defaults, behind FeatureExtractor.
// SIFT's float descriptor holds integers in [0, 255] (OpenCV scales and saturates it), so storing it
// as uint8 loses nothing and gives the same 128-byte block as MoBIF.
#include "core/vision/features.hpp"

namespace smartobj::core::vision {

class SiftExtractor final : public FeatureExtractor {
 public:
  explicit SiftExtractor(int max_features = 0) : max_features_(max_features) {}
  Method method() const override { return Method::kSift; }

 private:
  FeatureSet extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior* prior) const override;
  int max_features_;
};

class OrbExtractor final : public FeatureExtractor {
 public:
  // 1000 rather than OpenCV's 500: a 640x480 cluttered frame otherwise leaves few features on the object.
  explicit OrbExtractor(int max_features = 1000) : max_features_(max_features) {}
  Method method() const override { return Method::kOrb; }

 private:
  FeatureSet extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior* prior) const override;
  int max_features_;
};

class AkazeExtractor final : public FeatureExtractor {
 public:
  Method method() const override { return Method::kAkaze; }

 private:
  FeatureSet extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior* prior) const override;
};

// SIFT float descriptors (values in [0, 255]) to CV_8U.
cv::Mat sift_descriptors_to_u8(const cv::Mat& float_descriptors);

}  // namespace smartobj::core::vision

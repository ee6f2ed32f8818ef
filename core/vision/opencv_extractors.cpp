#include "core/vision/opencv_extractors.hpp"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/vision/input_check.hpp"
#include "core/vision/mobif.hpp"

namespace smartobj::core::vision {

std::string_view method_name(Method m) {
  switch (m) {
    case Method::kMobif: return "mobif";
    case Method::kSift: return "sift";
    case Method::kOrb: return "orb";
    case Method::kAkaze: return "akaze";
  }
  return "unknown";
}

bool parse_method(std::string_view name, Method& out) {
  for (Method m : {Method::kMobif, Method::kSift, Method::kOrb, Method::kAkaze}) {
    if (method_name(m) == name) {
      out = m;
      return true;
    }
  }
  return false;
}

DescriptorNorm method_norm(Method m) {
  return (m == Method::kOrb || m == Method::kAkaze) ? DescriptorNorm::kHamming : DescriptorNorm::kL2;
}

int method_descriptor_bytes(Method m) {
  switch (m) {
    case Method::kMobif:
    case Method::kSift: return 128;
    case Method::kOrb: return 32;
    case Method::kAkaze: return 61;  // MLDB, full size, 3 channels
  }
  return 0;
}

FeatureSet empty_features(Method m) {
  FeatureSet fs;
  fs.method = m;
  fs.descriptors = cv::Mat(0, method_descriptor_bytes(m), CV_8U);
  return fs;
}

cv::Vec2f BlurPrior::at(int x, int y) const {
  if (!field.empty()) {
    const int cx = std::clamp(x, 0, field.cols - 1);
    const int cy = std::clamp(y, 0, field.rows - 1);
    return field.at<cv::Vec2f>(cy, cx);
  }
  return {static_cast<float>(length_px * std::cos(angle_rad)), static_cast<float>(length_px * std::sin(angle_rad))};
}

cv::Mat to_gray(const cv::Mat& image) { return checked_gray(image, cv::Mat()); }

FeatureSet FeatureExtractor::extract(const cv::Mat& image, const cv::Mat& mask, const BlurPrior* prior) const {
  const cv::Mat gray = checked_gray(image, mask);
  if (too_small_for_features(gray)) return empty_features(method());
  return extract_checked(gray, mask, prior);
}

std::vector<FeatureSet> FeatureExtractor::extract_reference(const cv::Mat& image, const cv::Mat& mask) const {
  const cv::Mat gray = checked_gray(image, mask);
  if (too_small_for_features(gray)) return {empty_features(method())};
  return extract_reference_checked(gray, mask);
}

cv::Mat sift_descriptors_to_u8(const cv::Mat& float_descriptors) {
  cv::Mat out;
  if (float_descriptors.empty()) return cv::Mat(0, 128, CV_8U);
  float_descriptors.convertTo(out, CV_8U);  // rounds and saturates
  return out;
}

FeatureSet SiftExtractor::extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior*) const {
  FeatureSet fs;
  fs.method = Method::kSift;
  cv::Mat desc;
  cv::SIFT::create(max_features_)->detectAndCompute(gray, mask, fs.keypoints, desc);
  fs.descriptors = sift_descriptors_to_u8(desc);
  return fs;
}

FeatureSet OrbExtractor::extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior*) const {
  FeatureSet fs;
  fs.method = Method::kOrb;
  cv::ORB::create(max_features_)->detectAndCompute(gray, mask, fs.keypoints, fs.descriptors);
  if (fs.descriptors.empty()) fs.descriptors = cv::Mat(0, 32, CV_8U);
  return fs;
}

FeatureSet AkazeExtractor::extract_checked(const cv::Mat& gray, const cv::Mat& mask, const BlurPrior*) const {
  FeatureSet fs;
  fs.method = Method::kAkaze;
  cv::AKAZE::create()->detectAndCompute(gray, mask, fs.keypoints, fs.descriptors);
  if (fs.descriptors.empty()) fs.descriptors = cv::Mat(0, 61, CV_8U);
  return fs;
}

std::unique_ptr<FeatureExtractor> make_extractor(Method m) {
  switch (m) {
    case Method::kMobif: return std::make_unique<MobifExtractor>();
    case Method::kSift: return std::make_unique<SiftExtractor>();
    case Method::kOrb: return std::make_unique<OrbExtractor>();
    case Method::kAkaze: return std::make_unique<AkazeExtractor>();
  }
  return nullptr;
}

}  // namespace smartobj::core::vision

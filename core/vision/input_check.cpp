#include "core/vision/input_check.hpp"

#include <opencv2/imgproc.hpp>

namespace smartobj::core::vision {
namespace {

std::string size_text(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

}  // namespace

std::string type_name(int type) {
  static constexpr const char* kDepth[] = {"8U", "8S", "16U", "16S", "32S", "32F", "64F", "16F"};
  return std::string("CV_") + kDepth[CV_MAT_DEPTH(type)] + "C" + std::to_string(CV_MAT_CN(type));
}

cv::Mat checked_gray(const cv::Mat& image, const cv::Mat& mask) {
  const int t = image.type();
  if (t != CV_8UC1 && t != CV_8UC3 && t != CV_8UC4)
    throw InputError("image: expected CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA), got " + type_name(t) +
                     (CV_MAT_DEPTH(t) != CV_8U ? " (convert to 8 bits first: only the caller knows the bits in use)"
                                               : ""));
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != image.size())) {
    std::string got;
    if (mask.type() != CV_8UC1) got = type_name(mask.type());
    if (mask.size() != image.size()) got += (got.empty() ? "" : " of ") + size_text(mask.size());
    throw InputError("mask: expected CV_8UC1 of " + size_text(image.size()) + ", got " + got);
  }
  if (t == CV_8UC1) return image;
  cv::Mat gray;
  if (!image.empty()) cv::cvtColor(image, gray, t == CV_8UC3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
  return gray;
}

bool too_small_for_features(const cv::Mat& image) {
  return image.cols < kMinImageSide || image.rows < kMinImageSide;
}

}  // namespace smartobj::core::vision

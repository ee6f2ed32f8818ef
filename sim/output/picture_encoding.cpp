#include "sim/output/picture_encoding.hpp"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

namespace smartobj::sim::output {

namespace {

constexpr int kDrawingPngLevel = 6;
constexpr int kFrameJpegQuality = 85;

std::vector<std::uint8_t> encode(const char* extension, const cv::Mat& bgr, const std::vector<int>& params) {
  std::vector<std::uint8_t> bytes;
  if (bgr.empty() || !cv::imencode(extension, bgr, bytes, params))
    throw std::runtime_error(std::string("cannot encode a picture as ") + extension);
  return bytes;
}

}  // namespace

std::vector<std::uint8_t> encode_drawing_png(const cv::Mat& bgr) {
  return encode(".png", bgr,
                {cv::IMWRITE_PNG_COMPRESSION, kDrawingPngLevel, cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_DEFAULT});
}

std::vector<std::uint8_t> encode_frame_jpeg(const cv::Mat& bgr) {
  return encode(".jpg", bgr, {cv::IMWRITE_JPEG_QUALITY, kFrameJpegQuality});
}

}  // namespace smartobj::sim::output

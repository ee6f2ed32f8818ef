#include "sim/output/picture_text.hpp"

#include <algorithm>
#include <sstream>

#include <opencv2/imgproc.hpp>

namespace smartobj::sim::output {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kCaptionScale = 0.5;
constexpr double kSmallestCaptionScale = 0.3;
constexpr int kCaptionPad = 6;

}  // namespace

int text_width(const std::string& text, double scale) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, 1, &baseline).width;
}

cv::Rect text_box(const std::string& text, cv::Point origin, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, 1, &baseline);
  // Anti-aliased strokes spread a pixel beyond the nominal box.
  return {origin.x - 1, origin.y - size.height - 1, size.width + 2, size.height + baseline + 2};
}

cv::Rect draw_text_inside(cv::Mat& img, const std::string& text, cv::Point origin, double scale,
                          const cv::Scalar& colour, const cv::Rect& area) {
  cv::Rect box = text_box(text, origin, scale);
  const cv::Point shift(std::clamp(box.x, area.x, std::max(area.x, area.x + area.width - box.width)) - box.x,
                        std::clamp(box.y, area.y, std::max(area.y, area.y + area.height - box.height)) - box.y);
  box += shift;
  cv::putText(img, text, origin + shift, kFont, scale, colour, 1, cv::LINE_AA);
  return box;
}

std::vector<std::string> wrap_text(const std::string& text, int width_px, double scale) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word, line;
  while (words >> word) {
    const std::string longer = line.empty() ? word : line + " " + word;
    if (line.empty() || text_width(longer, scale) <= width_px) line = longer;
    else {
      lines.push_back(line);
      line = word;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

int draw_caption_band(cv::Mat& img, const std::string& caption) {
  const int width = std::max(1, img.cols - 2 * kCaptionPad);
  const std::vector<std::string> lines = wrap_text(caption, width, kCaptionScale);
  // A word too wide for the frame on its own: the whole caption a size smaller, down to the smallest readable.
  double scale = kCaptionScale;
  for (const auto& line : lines)
    if (const int w = text_width(line, kCaptionScale); w > width)
      scale = std::min(scale, std::max(kSmallestCaptionScale, kCaptionScale * width / w));
  const int line_height = static_cast<int>(std::lround(24 * scale / kCaptionScale));
  const int band = std::min(img.rows, line_height * static_cast<int>(std::max<std::size_t>(1, lines.size())));
  cv::rectangle(img, cv::Rect(0, 0, img.cols, band), cv::Scalar(0, 0, 0), cv::FILLED);
  for (std::size_t k = 0; k < lines.size(); ++k)
    cv::putText(img, lines[k], {kCaptionPad, static_cast<int>(k + 1) * line_height - line_height * 7 / 24}, kFont, scale,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return band;
}

}  // namespace smartobj::sim::output

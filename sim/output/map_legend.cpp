#include "sim/output/map_legend.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "sim/output/picture_text.hpp"

namespace smartobj::sim::output {

namespace {

constexpr int kSymbolWidth = 26;
constexpr int kTextGap = 8;
constexpr int kCellGap = 18;
constexpr double kLegendScale = 0.45;

}  // namespace

int legend_entry_width(const std::vector<LegendEntry>& entries) {
  int widest = 0;
  for (const auto& e : entries) widest = std::max(widest, text_box(e.text, {0, 0}, kLegendScale).width);
  return kSymbolWidth + kTextGap + widest + kCellGap;
}

cv::Rect draw_legend_entry(cv::Mat& img, cv::Point cell, const LegendEntry& e) {
  const cv::Point mid = cell + cv::Point(kSymbolWidth / 2, -6);
  const cv::Point left = cell + cv::Point(0, -6), right = cell + cv::Point(kSymbolWidth - 2, -6);
  switch (e.symbol) {
    case LegendSymbol::kLine: cv::line(img, left, right, e.colour, 2, cv::LINE_AA); break;
    case LegendSymbol::kWall: cv::line(img, left, right, e.colour, 4, cv::LINE_AA); break;
    case LegendSymbol::kDisc: cv::circle(img, mid, 5, e.colour, cv::FILLED, cv::LINE_AA); break;
    case LegendSymbol::kBox:
      cv::rectangle(img, mid - cv::Point(9, 6), mid + cv::Point(9, 6), e.colour, cv::FILLED);
      cv::rectangle(img, mid - cv::Point(9, 6), mid + cv::Point(9, 6), e.colour * 0.7, 1);
      break;
    case LegendSymbol::kCross:
      cv::ellipse(img, mid, {11, 6}, 0, 0, 360, e.colour, 1, cv::LINE_AA);
      cv::drawMarker(img, mid, e.colour, cv::MARKER_CROSS, 10, 2);
      break;
    case LegendSymbol::kDiamond: cv::drawMarker(img, mid, e.colour, cv::MARKER_DIAMOND, 12, 2, cv::LINE_AA); break;
    case LegendSymbol::kDots:
      for (const cv::Point d : {cv::Point(-8, -3), cv::Point(-3, 2), cv::Point(2, -4), cv::Point(6, 3), cv::Point(9, -1)})
        cv::circle(img, mid + d, 1, e.colour, cv::FILLED);
      break;
    case LegendSymbol::kArrow: cv::arrowedLine(img, left, right, e.colour, 2, cv::LINE_AA, 0, 0.4); break;
  }
  const cv::Point origin = cell + cv::Point(kSymbolWidth + kTextGap, 0);
  cv::putText(img, e.text, origin, cv::FONT_HERSHEY_SIMPLEX, kLegendScale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return text_box(e.text, origin, kLegendScale);
}

cv::Rect draw_scale_bar(cv::Mat& img, cv::Point cell, const ScaleBar& bar) {
  const cv::Rect pixels(cell.x, cell.y - 8, bar.length_px, 3);
  const cv::Scalar black(0, 0, 0);
  cv::rectangle(img, pixels, black, cv::FILLED);
  cv::line(img, {pixels.x, pixels.y - 4}, {pixels.x, pixels.y + 6}, black, 1);
  cv::line(img, {pixels.x + pixels.width - 1, pixels.y - 4}, {pixels.x + pixels.width - 1, pixels.y + 6}, black, 1);
  cv::putText(img, bar.label, {pixels.x + pixels.width + kTextGap, cell.y}, cv::FONT_HERSHEY_SIMPLEX, kLegendScale, black, 1,
              cv::LINE_AA);
  return pixels;
}

}  // namespace smartobj::sim::output

#include "sim/output/map_layout.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "sim/output/picture_text.hpp"

namespace smartobj::sim::output {

namespace {

constexpr int kPlotMargin = 16;    // around the world's rectangle: a marker or label at its edge stays whole
constexpr int kRightMargin = 12;
constexpr int kAxisHeight = 40;    // tick labels and the axis title below the plot
constexpr int kMinTickSpacingPx = 60;
constexpr double kTickScale = 0.4;

std::string metres_text(double m) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::abs(m) < 1e-9 ? 0.0 : m);
  return text;
}

}  // namespace

double round_length_m(double at_most_m) {
  assert(at_most_m > 0);
  const double decade = std::pow(10.0, std::floor(std::log10(at_most_m)));
  for (const double step : {5.0, 2.0, 1.0})
    if (step * decade <= at_most_m * (1 + 1e-12)) return step * decade;
  return decade;
}

ScaleBar choose_scale_bar(double pixels_per_m, int plot_width_px) {
  ScaleBar bar;
  bar.length_m = round_length_m(std::max(1.0, plot_width_px / 5.0) / pixels_per_m);
  bar.length_px = std::max(1, static_cast<int>(std::lround(bar.length_m * pixels_per_m)));
  bar.label = metres_text(bar.length_m) + " m";
  return bar;
}

MapLayout::MapLayout(const scenario::Bounds& view, double pixels_per_m, int legend_entries, int legend_entry_width_px)
    : view_(view), ppm_(pixels_per_m) {
  assert(pixels_per_m > 0 && view.max.x > view.min.x && view.max.y > view.min.y);
  // Ticks at least kMinTickSpacingPx apart: the next round length up from that spacing.
  const double at_least_m = kMinTickSpacingPx / ppm_;
  tick_step_m_ = round_length_m(at_least_m);
  if (tick_step_m_ < at_least_m * (1 - 1e-12)) {
    const double mantissa = tick_step_m_ / std::pow(10.0, std::floor(std::log10(tick_step_m_)));
    tick_step_m_ *= mantissa < 1.5 ? 2.0 : mantissa < 3.5 ? 2.5 : 2.0;  // 1 -> 2 -> 5 -> 10
  }
  // The left margin holds the widest y tick label.
  int label_width = text_width("y (m)", kTickScale);
  for (double y = std::ceil(view.min.y / tick_step_m_) * tick_step_m_; y <= view.max.y + 1e-9; y += tick_step_m_)
    label_width = std::max(label_width, text_width(metres_text(y), kTickScale));
  const int left = label_width + 12;
  const int plot_w = static_cast<int>(std::ceil((view.max.x - view.min.x) * ppm_)) + 2 * kPlotMargin;
  const int plot_h = static_cast<int>(std::ceil((view.max.y - view.min.y) * ppm_)) + 2 * kPlotMargin;
  plot_ = cv::Rect(left, kTitleHeight, plot_w, plot_h);
  const int width = left + plot_w + kRightMargin;
  column_width_ = std::max(1, legend_entry_width_px);
  columns_ = std::max(1, (width - 2 * kRightMargin) / column_width_);
  const int rows = 1 + (std::max(0, legend_entries) + columns_ - 1) / columns_;
  legend_ = cv::Rect(kRightMargin, plot_.y + plot_h + kAxisHeight, width - 2 * kRightMargin, rows * kLegendRowHeight + 8);
  size_ = cv::Size(width, legend_.y + legend_.height);
}

cv::Point MapLayout::px(double x, double y) const {
  return {plot_.x + kPlotMargin + static_cast<int>(std::lround((x - view_.min.x) * ppm_)),
          plot_.y + kPlotMargin + static_cast<int>(std::lround((view_.max.y - y) * ppm_))};
}

int MapLayout::length(double metres) const { return std::max(1, static_cast<int>(std::lround(metres * ppm_))); }

// Row 0 is the scale bar's; a cell's point is the left end of its text's baseline.
cv::Point MapLayout::scale_bar_cell() const { return {legend_.x, legend_.y + kLegendRowHeight - 4}; }

cv::Point MapLayout::legend_cell(int index) const {
  return {legend_.x + (index % columns_) * column_width_, legend_.y + (2 + index / columns_) * kLegendRowHeight - 4};
}

}  // namespace smartobj::sim::output

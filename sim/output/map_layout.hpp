#pragma once
// Where the parts of a map picture go: the title on top, the world's rectangle with its axes (ticks in
// metres) on the left and below, and the legend, scale bar first, beneath. A margin of pixels around the
// world's rectangle keeps markers drawn at its very edge whole.
#include <string>

#include <opencv2/core.hpp>

#include "core/common/pose2d.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::output {

// The largest of 1, 2 or 5 times a power of ten that is at most `at_most_m` (> 0): a scale bar's or a tick
// step's length.
double round_length_m(double at_most_m);

// A scale bar's length in metres, its label and its length in pixels at the picture's scale.
struct ScaleBar {
  double length_m = 1.0;
  int length_px = 0;
  std::string label;  // "2 m", "0.5 m"
};

// At most a fifth of the plot's width, and never below one pixel.
ScaleBar choose_scale_bar(double pixels_per_m, int plot_width_px);

class MapLayout {
 public:
  // `view` is the world rectangle shown; the legend holds `legend_entries` entries of `legend_entry_width_px`.
  MapLayout(const scenario::Bounds& view, double pixels_per_m, int legend_entries, int legend_entry_width_px);

  // World y grows up; image rows grow down.
  cv::Point px(double x, double y) const;
  cv::Point px(const core::common::Point2D& p) const { return px(p.x, p.y); }
  int length(double metres) const;  // at least one pixel
  double pixels_per_m() const { return ppm_; }
  const scenario::Bounds& view() const { return view_; }

  cv::Size image_size() const { return size_; }
  cv::Rect plot() const { return plot_; }      // the world's rectangle and the margin around it
  cv::Point title_origin() const { return {plot_.x, kTitleHeight - 10}; }
  double tick_step_m() const { return tick_step_m_; }
  cv::Rect legend() const { return legend_; }  // the scale bar's row, then the entries' rows
  int legend_columns() const { return columns_; }
  cv::Point scale_bar_cell() const;
  cv::Point legend_cell(int index) const;      // entry `index`, in rows below the scale bar's
  static constexpr int kLegendRowHeight = 22;

 private:
  static constexpr int kTitleHeight = 30;

  scenario::Bounds view_;
  double ppm_;
  double tick_step_m_;
  cv::Rect plot_;
  cv::Rect legend_;
  int columns_ = 1;
  int column_width_ = 1;
  cv::Size size_;
};

}  // namespace smartobj::sim::output

#pragma once
// The map picture's legend: one entry (a symbol drawn as on the map, and its meaning) per kind of thing drawn,
// and the scale bar.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/output/map_layout.hpp"

namespace smartobj::sim::output {

enum class LegendSymbol { kLine, kWall, kDisc, kBox, kCross, kDiamond, kDots, kArrow };

struct LegendEntry {
  std::string text;
  LegendSymbol symbol = LegendSymbol::kLine;
  cv::Scalar colour;  // BGR
};

// The width of a legend cell that holds the widest of `entries`.
int legend_entry_width(const std::vector<LegendEntry>& entries);

// Draws `entry` in the legend cell whose text baseline starts at `cell` (MapLayout::legend_cell); returns the box its text covers.
cv::Rect draw_legend_entry(cv::Mat& img, cv::Point cell, const LegendEntry& entry);

// Draws the bar, ticked at both ends, in the cell at `cell`, its label after it; returns the bar's pixels
// (from its first to its last column).
cv::Rect draw_scale_bar(cv::Mat& img, cv::Point cell, const ScaleBar& bar);

}  // namespace smartobj::sim::output

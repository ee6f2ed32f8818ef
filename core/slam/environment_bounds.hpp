#pragma once
// Where a mote can be: the axis-aligned box of the environment (from the scenario or the operator), minus
// the discs where it is known not to be (a camera looked there for its object and did not see it;
// RangeOnlySlam::exclude). It is the support of the particle filter's uniform prior and of its recovery
// particles.
#include <vector>

namespace smartobj::core::slam {

struct ExcludedDisc {
  double x = 0.0, y = 0.0, radius_m = 0.0;
  bool contains(double px, double py) const {
    return (px - x) * (px - x) + (py - y) * (py - y) < radius_m * radius_m;
  }
};

// The largest coordinate a box may have, in metres: 1,000 km, beyond any building or campus a robot maps, and
// far below where doubles lose the centimetres the filter works in.
inline constexpr double kMaxBoundsCoordinateM = 1e6;

struct EnvironmentBounds {
  EnvironmentBounds() = default;
  EnvironmentBounds(double min_x_, double min_y_, double max_x_, double max_y_)
      : min_x(min_x_), min_y(min_y_), max_x(max_x_), max_y(max_y_) {}

  double min_x = 0.0;
  double min_y = 0.0;
  double max_x = 20.0;
  double max_y = 20.0;
  std::vector<ExcludedDisc> excluded;

  // In the box widened by `margin` on every side.
  bool in_box(double x, double y, double margin = 0.0) const {
    return x >= min_x - margin && x <= max_x + margin && y >= min_y - margin && y <= max_y + margin;
  }
  bool contains(double x, double y) const {
    if (!in_box(x, y)) return false;
    for (const ExcludedDisc& d : excluded)
      if (d.contains(x, y)) return false;
    return true;
  }
  // Of the box.
  double area() const { return (max_x - min_x) * (max_y - min_y); }
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
  // Of the box minus the excluded discs: the box's area with none, else counted on a 200 x 200 grid of cell
  // centres (discs overlap each other and the box's edge, and the count is only needed once per filter).
  double free_area() const {
    if (excluded.empty()) return area();
    constexpr int kCells = 200;
    int inside = 0;
    for (int j = 0; j < kCells; ++j)
      for (int i = 0; i < kCells; ++i)
        inside += contains(min_x + (i + 0.5) * width() / kCells, min_y + (j + 0.5) * height() / kCells) ? 1 : 0;
    return area() * inside / (kCells * kCells);
  }
};

}  // namespace smartobj::core::slam

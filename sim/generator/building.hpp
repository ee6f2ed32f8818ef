#pragma once
// A generated building as plain geometry: what the generator builds and what its checks read. Everything is
// axis-aligned (furniture and objects unturned), coordinates in metres, rounded to the centimetre the YAML holds.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"

namespace smartobj::sim::generator {

using core::common::Point2D;

struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double depth() const { return y1 - y0; }
  Point2D centre() const { return {(x0 + x1) / 2, (y0 + y1) / 2}; }
  Rect grown(double m) const { return {x0 - m, y0 - m, x1 + m, y1 + m}; }
  bool contains(const Rect& o, double slack = 1e-9) const {
    return o.x0 >= x0 - slack && o.y0 >= y0 - slack && o.x1 <= x1 + slack && o.y1 <= y1 + slack;
  }
  bool contains(Point2D p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
  // Distance between the two rectangles; 0 when they touch or overlap.
  double gap(const Rect& o) const {
    const double gx = std::max({0.0, o.x0 - x1, x0 - o.x1}), gy = std::max({0.0, o.y0 - y1, y0 - o.y1});
    return std::hypot(gx, gy);
  }
  // Interiors overlap (touching edges do not).
  bool overlaps(const Rect& o, double slack = 1e-9) const {
    return x0 < o.x1 - slack && o.x0 < x1 - slack && y0 < o.y1 - slack && o.y0 < y1 - slack;
  }
};

struct WallSegment {
  Point2D a, b;
  double thickness_m = 0.1;
  std::string material = "drywall";
};

// An opening in a wall: along x (a wall at y = at) or along y (a wall at x = at), from..to along the wall.
struct Door {
  bool along_x = true;
  double at = 0, from = 0, to = 0;
};

struct Piece {  // furniture
  std::string name;
  Rect footprint;
  double height_m = 0.75;
  std::string texture = "wood";
};

struct Item {  // a smart (mote_id > 0) or dummy object
  std::string name;
  int mote_id = 0;
  bool cylinder = false;
  Rect footprint;  // a cylinder's bounding square
  double base_z_m = 0;
  double height_m = 0.3;
  std::string texture;
  int texture_variant = 0;  // past the 12 smart designs, a variant of one (scenario key texture_variant)
};

struct Building {
  Rect bounds;
  std::vector<WallSegment> walls;  // the outer wall's four sides first
  std::vector<Rect> rooms;         // between wall centre lines
  std::vector<Door> doors;
  std::vector<Piece> furniture;
  std::vector<Item> objects;
  Point2D start;
  double start_theta = 0;
};

inline double round_cm(double v) { return std::round(v * 100.0) / 100.0; }

}  // namespace smartobj::sim::generator

#pragma once
// Walls as the radio sees them: segments with a penetration loss each. A static Box2D world of edge
// fixtures answers "which walls does the straight line tx -> rx cross" with a broad-phase ray cast, so the
// cost grows with the walls near the ray, not with all walls.
#include <memory>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"

class b2World;

namespace smartobj::sim::radio {

using core::common::Point2D;

struct RadioWall {
  Point2D a;
  Point2D b;
  double loss_db = 0.0;   // 2.4 GHz penetration loss of this wall: drywall ~3-5 dB, concrete 10-15 dB
  std::string material;   // for logs only
};

class WallMap {
 public:
  explicit WallMap(std::vector<RadioWall> walls);  // zero-length walls: std::invalid_argument
  ~WallMap();
  WallMap(const WallMap&) = delete;
  WallMap& operator=(const WallMap&) = delete;

  // Sum of loss_db over every wall the segment from -> to crosses (each crossing counted once).
  double loss_db(Point2D from, Point2D to, int* crossings = nullptr) const;
  std::size_t size() const { return walls_.size(); }

 private:
  std::vector<RadioWall> walls_;
  std::unique_ptr<b2World> world_;
};

}  // namespace smartobj::sim::radio

#pragma once
// The world's static obstacles as plain shapes, derived from the scenario once: the same list feeds the
// Box2D fixtures, the map picture and any geometric query, so what is drawn is exactly what collides.
#include <cstddef>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"
#include "sim/scenario/footprint.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::world {

using core::common::Point2D;
using core::common::Pose2D;

enum class ObstacleKind { kWall, kBoundary, kFurniture, kObject };
enum class ObstacleShape { kBox, kCircle };

// One static obstacle. A box is centred at `pose` with half extents along its own axes; a circle uses
// `radius_m`. `source_index` is the index in the scenario list it came from (walls, furniture,
// objects; for boundaries 0..3 = bottom, right, top, left).
struct Obstacle {
  ObstacleKind kind = ObstacleKind::kWall;
  ObstacleShape shape = ObstacleShape::kBox;
  Pose2D pose;
  double half_x_m = 0.0;
  double half_y_m = 0.0;
  double radius_m = 0.0;
  double height_m = 0.0;
  std::size_t source_index = 0;
  std::string material;  // walls and boundaries only
  std::string name;      // for messages and labels: "wall 2", "bounds (bottom)", or the scenario's name
};

struct StaticGeometryConfig {
  // Objects standing on a surface at or above this height are on a desk or a shelf, above the
  // robot's body, so they are not obstacles for it.
  double obstacle_max_base_z_m = scenario::kObstacleMaxBaseZM;
  // The bounds become four walls of this thickness placed just outside them, so the inner faces lie
  // exactly on the bounds.
  double boundary_thickness_m = 0.2;
  std::string boundary_material = "concrete";
};

// Walls become one box per segment, lengthened by the thickness so that consecutive segments overlap
// at the corners (no gap a body could slip through). Throws std::invalid_argument naming the wall and
// its source location for a degenerate wall (fewer than two points, a zero-length segment, a
// non-positive thickness) or non-positive furniture/object sizes.
std::vector<Obstacle> build_static_geometry(const scenario::Scenario& scenario, const StaticGeometryConfig& options = {});

}  // namespace smartobj::sim::world

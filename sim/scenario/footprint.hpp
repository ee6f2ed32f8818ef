#pragma once
// The outline a solid of the scenario covers on the floor, as the physics builds it (sim/world/static_geometry.hpp):
// walls are one box per segment lengthened by half the thickness at each end, furniture and boxes are boxes,
// cylinders are circles, the robot is its body's box at the start pose. The loader's geometric checks use these
// so that what it refuses is what the run would collide.
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::scenario {

// Objects standing at or above this height are on a desk or a shelf, above the robot's body: no obstacle for it.
inline constexpr double kObstacleMaxBaseZM = 0.5;

struct Footprint {
  Pose2D centre;
  double half_x_m = 0.0;  // box: half sizes along its own axes
  double half_y_m = 0.0;
  double radius_m = -1.0;  // circle (or a point, at 0) when >= 0
  bool is_circle() const { return radius_m >= 0.0; }

  static Footprint box(const Pose2D& centre, double size_x_m, double size_y_m) {
    return {centre, size_x_m / 2, size_y_m / 2, -1.0};
  }
  static Footprint circle(const Point2D& centre, double radius_m) { return {{centre.x, centre.y, 0.0}, 0, 0, radius_m}; }
};

// How far two footprints reach into each other (m): > 0 when they overlap, <= 0 when they touch or are apart.
double overlap_depth(const Footprint& a, const Footprint& b);

// One footprint per segment of the wall, in order.
std::vector<Footprint> wall_footprints(const Wall& wall);
Footprint footprint_of(const Furniture& furniture);
Footprint footprint_of(const SceneObject& object);
Footprint robot_footprint(const Robot& robot);
// The four walls the bounds become, just outside them (bottom, right, top, left).
std::vector<Footprint> boundary_footprints(const Bounds& bounds);

}  // namespace smartobj::sim::scenario

#pragma once
// What the robot may be told of the building: its extent, wall segments and furniture footprints. The
// planner builds its occupancy from this alone, so the core never sees the simulator's world description.
#include <vector>

#include "core/common/pose2d.hpp"

namespace smartobj::core::robot {

struct FloorPlan {
  common::Point2D min{0, 0}, max{10, 8};  // bounds of the environment
  struct Wall {
    common::Point2D a, b;
    double thickness_m = 0.1;
    bool transparent = false;  // glass: blocks the robot, not the camera
  };
  struct Box {
    common::Pose2D centre;
    double size_x_m = 1, size_y_m = 1;  // rotated rectangle (size along its own x/y)
  };
  std::vector<Wall> walls;
  std::vector<Box> boxes;
};

}  // namespace smartobj::core::robot

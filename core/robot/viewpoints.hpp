#pragma once
// Where the camera search for an object looks from. Viewpoints ring the object's radio estimate; each new
// one is the nearest reachable point that sees the estimate past no wall and lies at least 60 degrees
// around from those already tried, at the search radius (else 0.7x, else 1.4x it). In a corner the walls
// leave less than that: then any such point half a metre from those tried, which is still another look (a
// desk that hid the object from the first viewpoint may not hide it from the second).
#include <optional>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/robot/grid_planner.hpp"

namespace smartobj::core::robot {

struct Viewpoint {
  common::Point2D at;
  double bearing_rad = 0.0;           // direction from the estimate to `at`
  std::vector<common::Point2D> path;  // from the robot (the planner's waypoints, or just `at`)
  double cost_m = 0.0;                // path length
};

// `planner` null: no floor plan, the straight line is the path and every point is reachable.
std::optional<Viewpoint> next_viewpoint(const GridPlanner* planner, common::Point2D robot, common::Point2D estimate,
                                        double search_radius_m, const std::vector<Viewpoint>& tried);

}  // namespace smartobj::core::robot

#pragma once
// The exploration route used when a scenario gives none: a lawn-mower sweep of the floor plan's bounds.
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/robot/floor_plan.hpp"
#include "core/robot/grid_planner.hpp"

namespace smartobj::core::robot {

// A boustrophedon (lawn-mower) exploration route over the bounds when the scenario gives none: lanes
// lane_spacing_m apart along the longer side, inset by margin_m; with a planner, lane points that are not
// free are dropped or moved to their nearest free point and consecutive points are joined by planned paths.
// Lanes are centred in the inset bounds and carry points at most lane_spacing_m apart, so a lane cut by a wall is
// still visited on both sides. With a planner, a point that cannot be reached from the previous kept one is
// dropped (while only one point is kept, that one is replaced instead, so a closed-off first point does not
// strand the route).
std::vector<common::Point2D> coverage_route(const FloorPlan& plan, double lane_spacing_m = 2.0, double margin_m = 0.8,
                                            const GridPlanner* planner = nullptr);

}  // namespace smartobj::core::robot

#pragma once
// What the robot learns of the clutter its floor plan does not hold (objects on the floor, a misplaced
// chair): each stall leaves a small square obstacle just ahead of where the body stopped, and paths are
// planned around the plan and everything learned. The route driver uses it to go round what it bumped into
// instead of driving at it again along the same straight line.
#include <optional>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/robot/floor_plan.hpp"
#include "core/robot/grid_planner.hpp"

namespace smartobj::core::robot {

struct LearnedClutterConfig {
  double ahead_m = 0.1;    // a learned obstacle is centred this far beyond the planner's clearance ahead
  double size_m = 0.3;     // side of that square
  // A way round that is longer than the straight line by more than this is not taken: the waypoint is given up
  // (the clutter closes it off, or the way round is a tour of the building better left to the route).
  double max_detour_m = 5.0;
};

class LearnedClutter {
 public:
  LearnedClutter(const FloorPlan& plan, GridPlannerConfig planner, LearnedClutterConfig config = {});

  // The body stalled at `stalled` (the pose the robot steers by): something stands just ahead of it.
  void learn(const common::Pose2D& stalled);
  int learned() const { return learned_; }
  // Whether the straight way from a to b keeps the planner's clearance from the plan and everything learned.
  bool straight_free(common::Point2D a, common::Point2D b) const { return planner_.segment_free(a, b); }
  // The way from `from` to `to` round the plan and the learned clutter: the waypoints after `from`, the last one
  // `to` itself; nullopt when there is none, when `to` lies in clutter, or when it is longer than the straight
  // line by more than max_detour_m.
  std::optional<std::vector<common::Point2D>> way_round(common::Point2D from, common::Point2D to) const;
  const GridPlanner& planner() const { return planner_; }

 private:
  LearnedClutterConfig config_;
  GridPlanner planner_;
  int learned_ = 0;
};

}  // namespace smartobj::core::robot

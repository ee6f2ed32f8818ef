#include "core/robot/learned_clutter.hpp"

#include <cmath>

namespace smartobj::core::robot {

LearnedClutter::LearnedClutter(const FloorPlan& plan, GridPlannerConfig planner, LearnedClutterConfig config)
    : config_(config), planner_(plan, planner) {}

void LearnedClutter::learn(const common::Pose2D& p) {
  const double ahead = planner_.config().clearance_m + config_.ahead_m;
  FloorPlan plan = planner_.floor_plan();
  plan.boxes.push_back({{p.x + ahead * std::cos(p.theta), p.y + ahead * std::sin(p.theta), p.theta}, config_.size_m,
                        config_.size_m});
  planner_ = GridPlanner(plan, planner_.config());
  ++learned_;
}

std::optional<std::vector<common::Point2D>> LearnedClutter::way_round(common::Point2D from, common::Point2D to) const {
  auto path = planner_.plan(from, to);
  if (!path || path->empty()) return std::nullopt;
  // The planner snaps a goal inside an obstacle to a free cell near it: that is not the waypoint.
  if (common::distance(path->back(), to) > planner_.config().resolution_m) return std::nullopt;
  if (GridPlanner::path_length(from, *path) > common::distance(from, to) + config_.max_detour_m) return std::nullopt;
  return path;
}

}  // namespace smartobj::core::robot

// The mission's travel: legs to viewpoints and stand-offs, planned on the floor plan, with stalls learned
// as obstacles or probed as passages (core/robot/passage_probe.hpp).
#include <cmath>
#include <string>

#include "core/robot/mission.hpp"
#include "core/robot/mission_target.hpp"
#include "core/robot/viewpoints.hpp"

namespace smartobj::core::robot {

// The next viewpoint (core/robot/viewpoints.hpp) around the estimate the search started from.
bool Mission::go_to_next_viewpoint() {
  Target& t = *target_;
  if (static_cast<int>(t.viewpoints.size()) >= config_.viewpoints) return false;
  const Pose2D here = pose();
  auto next = next_viewpoint(planner_ ? &*planner_ : nullptr, {here.x, here.y}, t.coarse, config_.search_radius_m,
                             t.viewpoints);
  if (!next) return false;
  t.ring_centre = t.coarse;
  probe_ = {};
  leg_goal_ = next->at;
  emit(Event::kTravel, t.id, "viewpoint " + std::to_string(t.viewpoints.size() + 1) + " at " + xy(next->at));
  start_leg(next->path);
  t.viewpoints.push_back(std::move(*next));
  leg_bumps_ = 0;
  set_phase(MissionPhase::kTravel);
  return true;
}

void Mission::replan_if_recovered() {
  if (!replan_pending_ || recovery_.recovering()) return;
  replan_pending_ = false;
  if (leg_goal_) drive_to(*leg_goal_);
}

bool Mission::drive_to(Point2D goal) {
  leg_goal_ = goal;
  std::vector<Point2D> path{goal};
  if (planner_) {
    const Pose2D here = steering_pose();
    auto planned = planner_->plan({here.x, here.y}, goal);
    if (!planned) return false;
    path = std::move(*planned);
  }
  start_leg(std::move(path));
  return true;
}

// A leg is the exploration route's follower settings on a new, open path.
void Mission::start_leg(std::vector<Point2D> path) {
  WaypointFollowerConfig leg = config_.explore.route;
  const Pose2D here = pose();
  last_leg_allowance_ = drive_allowance(config_.phase_timeout, {here.x, here.y}, path, leg.cruise_speed_mps);
  leg.waypoints = std::move(path);
  leg.loop = false;
  leg_.emplace(std::move(leg));
}

void Mission::drive_leg() {
  WheelSpeeds w = leg_->update(steering_pose());
  const int before = recovery_.recoveries();
  // A stall shows in the odometry (StallRecovery), not necessarily in the SLAM pose the leg steers by.
  const Pose2D odometry = explorer_.driver().odometry_estimate().pose();
  if (const auto r = recovery_.override_command(timer_.now(), odometry, w)) w = *r;
  drive_.set_wheel_speeds(w.left_mps, w.right_mps);
  if (recovery_.recoveries() != before) learn_obstacle();
}

// Bump-and-recover with memory: what stopped the robot (clutter the floor plan does not show, or a wall
// where drift put it) becomes a small obstacle just ahead of where it stalled, and the leg is replanned
// around it once the recovery manoeuvre is over. Without a floor plan there is nothing to learn into: the leg
// is kept, but the stall still counts against max_bumps_per_leg, so a leg into an obstacle ends as blocked
// instead of pushing until the phase times out. With max_learned_detour_m, an obstacle that would close a
// passage the plan shows open is not kept (mission_config.hpp).
void Mission::learn_obstacle() {
  // A lost robot does not know where it stalled: an obstacle learned there would block a place it is not at.
  if (!planner_ || !leg_goal_ || explorer_.slam().robot_lost()) {
    ++leg_bumps_;
    return;
  }
  // In the frame this leg is planned and steered in. A box learned while a passage probe is shifting the
  // steering stays put when the next leg starts unshifted: up to 0.45 m from where the pose says the stall
  // was, which is within the pose's own error here.
  const Pose2D p = steering_pose();
  const double ahead = config_.planner.clearance_m + config_.learned_obstacle_ahead_m;
  FloorPlan plan = planner_->floor_plan();
  plan.boxes.push_back({{p.x + ahead * std::cos(p.theta), p.y + ahead * std::sin(p.theta), p.theta}, config_.learned_obstacle_size_m,
                         config_.learned_obstacle_size_m});
  GridPlanner learned(plan, config_.planner);
  ++leg_bumps_;
  replan_pending_ = true;
  const std::uint16_t id = target_ ? target_->id : 0;
  // At most PassageProbe::kShifts such stalls per target (each new leg starts its shifts again from the
  // first): a pose too far off for them to help (a metre, some seeds) would otherwise spend every viewpoint's
  // stalls on the same opening. Past them, stalls are learned as before.
  if (config_.max_learned_detour_m > 0 && target_probes_ < PassageProbe::kShifts) {
    const double detour = added_path_length(*planner_, learned, {p.x, p.y}, *leg_goal_);
    if (detour > config_.max_learned_detour_m) {
      probe_.on_stall(p, *planner_);
      ++target_probes_;
      emit(Event::kBump, id, "at " + xy({p.x, p.y}) + ", not learned: it would close a passage (" +
                                 (std::isfinite(detour) ? fixed(detour) + " m detour" : std::string("no path")) +
                                 "); steering shifted by " + xy(probe_.offset()));
      return;
    }
  }
  planner_.emplace(std::move(learned));
  emit(Event::kBump, id, "obstacle learned at " + xy({p.x, p.y}));
}

Pose2D Mission::steering_pose() const { return probe_.steering(pose()); }

// A leg that "finished" while the robot was escaping a stall, or before the replan that follows one, ended
// where the manoeuvre (or a new probe shift) put the steering pose, not at its goal.
bool Mission::mid_recovery() const { return replan_pending_ || recovery_.recovering(); }

}  // namespace smartobj::core::robot

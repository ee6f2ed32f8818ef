#include "core/robot/route_driver.hpp"

namespace smartobj::core::robot {

RouteDriver::RouteDriver(ports::Drive& drive, ports::Timer& timer, WaypointFollowerConfig config,
                         common::Pose2D start, common::Time control_period)
    : drive_(drive),
      timer_(timer),
      dead_reckoning_(start),
      follower_(std::move(config)),
      stall_recovery_(StallRecoveryConfig{.wheel_base_m = follower_.config().wheel_base_m}),
      period_(control_period) {}

void RouteDriver::start() { tick(); }

bool RouteDriver::go_round(const common::Pose2D& pose) {
  detour_.reset();
  if (!clutter_ || follower_.finished()) return false;
  const common::Point2D from{pose.x, pose.y};
  const common::Point2D to = follower_.config().waypoints[follower_.target_index()];
  if (clutter_->straight_free(from, to)) return false;
  auto way = clutter_->way_round(from, to);
  // No way round: straight on, as without a floor plan (the stalls give the waypoint up).
  if (!way || way->size() < 2) return false;
  way->pop_back();  // the target itself is the follower's
  WaypointFollowerConfig c = follower_.config();
  c.waypoints = std::move(*way);
  c.loop = false;
  c.slow_down_radius_m = 0;  // the detour's end is not the route's
  detour_.emplace(std::move(c));
  ++detours_;
  return true;
}

WheelSpeeds RouteDriver::steer(const common::Pose2D& pose) {
  if (detour_) {
    const WheelSpeeds s = detour_->update(pose);
    if (!detour_->finished()) return s;
    detour_.reset();
  }
  const std::size_t advances = follower_.reached() + follower_.skipped();
  WheelSpeeds speeds = follower_.update(pose);
  if (follower_.reached() + follower_.skipped() != advances) {
    stalls_on_target_ = 0;
    if (clutter_ && clutter_->learned() > 0 && go_round(pose)) speeds = detour_->update(pose);
  }
  return speeds;
}

void RouteDriver::tick() {
  const common::Pose2D pose = steering_pose();
  WheelSpeeds speeds = steer(pose);
  // Stalls are read from the odometry whatever the steering pose: a blocked base's wheels stop turning,
  // while another estimate may still move (StallRecovery).
  const int recoveries = stall_recovery_.recoveries();
  if (const auto recovery = stall_recovery_.override_command(timer_.now(), dead_reckoning_.pose(), speeds))
    speeds = *recovery;
  if (stall_recovery_.recoveries() != recoveries) {
    if (clutter_) {
      clutter_->learn(pose);
      detour_.reset();
      replan_pending_ = true;
    }
    // A waypoint behind clutter the route was not drawn around is given up, not pushed at for the whole run.
    if (++stalls_on_target_ >= follower_.config().max_stalls_per_waypoint) {
      follower_.skip();
      stalls_on_target_ = 0;
      if (follower_.finished()) speeds = {};  // no tick follows to stop an escape under way
    }
  }
  if (replan_pending_ && !stall_recovery_.recovering()) {
    replan_pending_ = false;
    go_round(pose);
  }
  drive_.set_wheel_speeds(speeds.left_mps, speeds.right_mps);
  tick_timer_ = follower_.finished() ? ports::TimerHandle{} : timer_.call_in(period_, [this] { tick(); });
}

void RouteDriver::stop() {
  timer_.cancel(tick_timer_);
  tick_timer_ = {};
  drive_.set_wheel_speeds(0.0, 0.0);
}

}  // namespace smartobj::core::robot

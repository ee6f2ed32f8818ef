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

void RouteDriver::tick() {
  const std::size_t advances = follower_.reached() + follower_.skipped();
  WheelSpeeds speeds = follower_.update(steering_pose());
  if (follower_.reached() + follower_.skipped() != advances) stalls_on_target_ = 0;
  // Stalls are read from the odometry whatever the steering pose: a blocked base's wheels stop turning,
  // while another estimate may still move (StallRecovery).
  const int recoveries = stall_recovery_.recoveries();
  if (const auto recovery = stall_recovery_.override_command(timer_.now(), dead_reckoning_.pose(), speeds))
    speeds = *recovery;
  // A waypoint behind clutter the route was not drawn around is given up, not pushed at for the whole run.
  if (stall_recovery_.recoveries() != recoveries && ++stalls_on_target_ >= follower_.config().max_stalls_per_waypoint) {
    follower_.skip();
    stalls_on_target_ = 0;
    if (follower_.finished()) speeds = {};  // no tick follows to stop an escape under way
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

#include "core/robot/route_driver.hpp"

namespace smartobj::core::robot {

RouteDriver::RouteDriver(ports::Drive& drive, ports::Timer& timer, WaypointFollowerConfig config,
                         common::Pose2D start, common::Time control_period)
    : drive_(drive), timer_(timer), dead_reckoning_(start), follower_(std::move(config)), period_(control_period) {}

void RouteDriver::start() { tick(); }

void RouteDriver::tick() {
  WheelSpeeds speeds = follower_.update(steering_pose());
  // Stalls are read from the odometry whatever the steering pose: a blocked base's wheels stop turning,
  // while another estimate may still move (StallRecovery).
  if (const auto recovery = stall_recovery_.override_command(timer_.now(), dead_reckoning_.pose(), speeds))
    speeds = *recovery;
  drive_.set_wheel_speeds(speeds.left_mps, speeds.right_mps);
  tick_timer_ = follower_.finished() ? ports::TimerHandle{} : timer_.call_in(period_, [this] { tick(); });
}

void RouteDriver::stop() {
  timer_.cancel(tick_timer_);
  tick_timer_ = {};
  drive_.set_wheel_speeds(0.0, 0.0);
}

}  // namespace smartobj::core::robot

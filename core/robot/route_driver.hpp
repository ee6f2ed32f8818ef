#pragma once
// Drives a route: dead-reckons from the odometry increments it is given and steers the waypoint follower
// at a fixed controller rate, escaping when the base stalls and skipping a waypoint it keeps stalling on.
// It does not subscribe to the Odometry port itself, so the robot application can feed the same increments
// to SLAM as well. It steers by its dead reckoning unless given another pose to steer by (the SLAM pose: Explorer, route.localisation).
#include <functional>

#include "core/ports/drive.hpp"
#include "core/ports/odometry.hpp"
#include "core/ports/timer.hpp"
#include "core/robot/dead_reckoning.hpp"
#include "core/robot/stall_recovery.hpp"
#include "core/robot/waypoint_follower.hpp"

namespace smartobj::core::robot {

class RouteDriver {
 public:
  RouteDriver(ports::Drive& drive, ports::Timer& timer, WaypointFollowerConfig config, common::Pose2D start,
              common::Time control_period);

  void start();
  // Stops steering (the wheels are set to zero); dead reckoning goes on.
  void stop();
  bool running() const { return !tick_timer_.is_null(); }
  void on_odometry(const ports::OdometryIncrement& inc) { dead_reckoning_.apply(inc); }
  // Steer by this pose instead of dead reckoning. Dead reckoning goes on, and stalls are still detected
  // from it.
  void steer_by(std::function<common::Pose2D()> pose) { steer_pose_ = std::move(pose); }
  const DeadReckoning& odometry_estimate() const { return dead_reckoning_; }
  const WaypointFollower& follower() const { return follower_; }
  const StallRecovery& stall_recovery() const { return stall_recovery_; }

 private:
  void tick();
  common::Pose2D steering_pose() const { return steer_pose_ ? steer_pose_() : dead_reckoning_.pose(); }

  ports::Drive& drive_;
  ports::Timer& timer_;
  DeadReckoning dead_reckoning_;
  WaypointFollower follower_;
  StallRecovery stall_recovery_;
  int stalls_on_target_ = 0;  // stalls since the follower's target last changed
  common::Time period_;
  ports::TimerHandle tick_timer_;
  std::function<common::Pose2D()> steer_pose_;
};

}  // namespace smartobj::core::robot

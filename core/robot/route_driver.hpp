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
#include "core/robot/learned_clutter.hpp"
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
  // Learn stalls into this floor plan and plan ways round them (the planner's clearance: the robot's body).
  void plan_round_clutter(const FloorPlan& plan, GridPlannerConfig planner, LearnedClutterConfig config = {}) {
    clutter_.emplace(plan, planner, config);
  }
  const std::optional<LearnedClutter>& clutter() const { return clutter_; }
  // Ways round learned clutter taken so far.
  int detours() const { return detours_; }
  const DeadReckoning& odometry_estimate() const { return dead_reckoning_; }
  const WaypointFollower& follower() const { return follower_; }
  const StallRecovery& stall_recovery() const { return stall_recovery_; }

 private:
  void tick();
  // The wheel speeds towards the detour's next point, or the route's; a new route target after clutter was
  // learned gets a way round when the straight line to it is not free.
  WheelSpeeds steer(const common::Pose2D& pose);
  // Starts a detour to the follower's target when the straight way is blocked and a way round exists.
  bool go_round(const common::Pose2D& pose);
  common::Pose2D steering_pose() const { return steer_pose_ ? steer_pose_() : dead_reckoning_.pose(); }

  ports::Drive& drive_;
  ports::Timer& timer_;
  DeadReckoning dead_reckoning_;
  WaypointFollower follower_;
  StallRecovery stall_recovery_;
  int stalls_on_target_ = 0;  // stalls since the follower's target last changed
  std::optional<LearnedClutter> clutter_;
  std::optional<WaypointFollower> detour_;  // the way round to the follower's target, without the target itself
  bool replan_pending_ = false;             // a stall or a skip: look for a way round once the escape is over
  int detours_ = 0;
  common::Time period_;
  ports::TimerHandle tick_timer_;
  std::function<common::Pose2D()> steer_pose_;
};

}  // namespace smartobj::core::robot

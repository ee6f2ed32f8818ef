#pragma once
// The robot application before the mission exists: it drives the scenario's route while discovering motes
// by HELLO and mapping them with range-only SLAM (PAPER.md steps 1-2). Every odometry increment goes to
// both dead reckoning and the SLAM prediction; every packet's RSSI becomes a SLAM update. The route is
// steered by dead reckoning, or by the SLAM pose (ExplorerConfig::steer_by_slam).
#include <functional>

#include "core/common/rng.hpp"
#include "core/ports/drive.hpp"
#include "core/ports/odometry.hpp"
#include "core/ports/radio.hpp"
#include "core/ports/timer.hpp"
#include "core/robot/discovery.hpp"
#include "core/robot/route_driver.hpp"
#include "core/slam/range_only_slam.hpp"

namespace smartobj::core::robot {

struct ExplorerConfig {
  WaypointFollowerConfig route;
  common::Pose2D start;  // the map frame's origin pose (the robot knows where it starts)
  common::Time control_period = common::Time::ms(50);
  DiscoveryConfig discovery;
  slam::RangeOnlySlamConfig slam;
  // Follow the route by the SLAM pose rather than dead reckoning (which drifts lap after lap, and with it
  // the path actually driven and the walls it runs into).
  bool steer_by_slam = false;
};

class Explorer {
 public:
  Explorer(ExplorerConfig config, ports::Drive& drive, ports::Odometry& odometry, ports::Radio& radio,
           ports::Timer& timer, common::Rng slam_rng);

  void start();
  // Called after every SLAM update (for logging and scoring on the host side).
  void set_observation_listener(std::function<void(const slam::RangeObservation&)> fn) { on_observation_ = std::move(fn); }
  // Called after every SLAM prediction: with the observation listener, the exact input sequence of SLAM.
  void set_odometry_listener(std::function<void(const ports::OdometryIncrement&)> fn) { on_odometry_ = std::move(fn); }

  const RouteDriver& driver() const { return driver_; }
  RouteDriver& driver() { return driver_; }
  const Discovery& discovery() const { return discovery_; }
  Discovery& discovery() { return discovery_; }
  const slam::RangeOnlySlam& slam() const { return slam_; }
  // A camera fix into SLAM (RangeOnlySlam::observe_fix), then the camera-fix listener.
  bool observe_camera_fix(const slam::CameraFix& fix) {
    const bool used = slam_.observe_fix(fix);
    if (on_camera_fix_) on_camera_fix_(fix);
    return used;
  }
  // A heading fix into SLAM (RangeOnlySlam::observe_heading), then the heading-fix listener.
  bool observe_heading_fix(const slam::HeadingFix& fix) {
    const bool used = slam_.observe_heading(fix);
    if (on_heading_fix_) on_heading_fix_(fix);
    return used;
  }
  // A mote exclusion into SLAM (RangeOnlySlam::exclude), then the exclusion listener.
  bool observe_exclusion(const slam::MoteExclusion& e) {
    const bool used = slam_.exclude(e);
    if (on_exclusion_) on_exclusion_(e);
    return used;
  }
  // With the other listeners: SLAM's whole input sequence, camera fixes, headings and exclusions included.
  void set_camera_fix_listener(std::function<void(const slam::CameraFix&)> fn) { on_camera_fix_ = std::move(fn); }
  void set_heading_fix_listener(std::function<void(const slam::HeadingFix&)> fn) { on_heading_fix_ = std::move(fn); }
  void set_exclusion_listener(std::function<void(const slam::MoteExclusion&)> fn) { on_exclusion_ = std::move(fn); }

 private:
  RouteDriver driver_;
  Discovery discovery_;
  slam::RangeOnlySlam slam_;
  std::function<void(const slam::RangeObservation&)> on_observation_;
  std::function<void(const ports::OdometryIncrement&)> on_odometry_;
  std::function<void(const slam::CameraFix&)> on_camera_fix_;
  std::function<void(const slam::HeadingFix&)> on_heading_fix_;
  std::function<void(const slam::MoteExclusion&)> on_exclusion_;
};

}  // namespace smartobj::core::robot

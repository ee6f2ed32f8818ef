#pragma once
// The robot application before the mission exists: it drives the scenario's route while discovering motes
// by HELLO and mapping them with range-only SLAM (PAPER.md steps 1-2). Every odometry increment goes to
// both dead reckoning and the SLAM prediction; every packet's RSSI becomes a SLAM update. The route is
// steered by dead reckoning, or by the SLAM pose (ExplorerConfig::steer_by_slam).
#include "core/common/rng.hpp"
#include "core/common/work_meter.hpp"
#include "core/ports/drive.hpp"
#include "core/ports/odometry.hpp"
#include "core/ports/radio.hpp"
#include "core/ports/timer.hpp"
#include "core/robot/discovery.hpp"
#include "core/robot/robot_observer.hpp"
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
  // Gets every report of the explorer and its Discovery (RobotObserver): SLAM's whole input sequence, camera
  // fixes, headings and exclusions included, discoveries, blocks and transfers. Discovery's RSSI readings
  // arrive as the range observations SLAM took from them. Null: reports nobody.
  void set_observer(RobotObserver* observer) { relay_.set_next(observer); }
  // Told where SLAM's work begins and ends (the host's cost breakdown); null: nobody.
  void set_work_meter(common::WorkMeter* meter) { meter_ = meter; }
  common::WorkMeter* work_meter() const { return meter_; }

  const RouteDriver& driver() const { return driver_; }
  RouteDriver& driver() { return driver_; }
  const Discovery& discovery() const { return discovery_; }
  Discovery& discovery() { return discovery_; }
  const slam::RangeOnlySlam& slam() const { return slam_; }
  // A camera fix into SLAM (RangeOnlySlam::observe_fix), then to the observer.
  bool observe_camera_fix(const slam::CameraFix& fix) {
    bool used = false;
    {
      const common::WorkScope scope(meter_, common::CoreWork::kSlam);
      used = slam_.observe_fix(fix);
    }
    relay_.on_camera_fix(fix);
    return used;
  }
  // A heading fix into SLAM (RangeOnlySlam::observe_heading), then to the observer.
  bool observe_heading_fix(const slam::HeadingFix& fix) {
    bool used = false;
    {
      const common::WorkScope scope(meter_, common::CoreWork::kSlam);
      used = slam_.observe_heading(fix);
    }
    relay_.on_heading_fix(fix);
    return used;
  }
  // A mote exclusion into SLAM (RangeOnlySlam::exclude), then to the observer.
  bool observe_exclusion(const slam::MoteExclusion& e) {
    bool used = false;
    {
      const common::WorkScope scope(meter_, common::CoreWork::kSlam);
      used = slam_.exclude(e);
    }
    relay_.on_exclusion(e);
    return used;
  }

 private:
  // Discovery's observer, through which the explorer's own reports go out too: an RSSI reading becomes a
  // SLAM update here, and everything goes on to the host's observer.
  struct DiscoveryRelay final : ObserverRelay {
    explicit DiscoveryRelay(Explorer& e) : explorer(e) {}
    void on_rssi(const RssiObservation& o) override;
    Explorer& explorer;
  };

  DiscoveryRelay relay_{*this};  // first: it outlives the parts that report through it
  RouteDriver driver_;
  Discovery discovery_;
  slam::RangeOnlySlam slam_;
  common::WorkMeter* meter_ = nullptr;
};

}  // namespace smartobj::core::robot

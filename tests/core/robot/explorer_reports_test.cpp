// The explorer's reports reach its one observer after SLAM has used them: odometry after the prediction, a
// packet's RSSI as the range observation SLAM took from it (never as a bare RSSI), a first HELLO reply as
// a discovery. A replay log built from these reports is SLAM's exact input sequence.
#include "core/robot/explorer.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/protocol/messages.hpp"
#include "tests/core/mote/fake_ports.hpp"

namespace smartobj::core::robot {
namespace {

struct StillDrive final : ports::Drive {
  void set_wheel_speeds(double, double) override {}
};

struct HandOdometry final : ports::Odometry {
  void set_handler(std::function<void(const ports::OdometryIncrement&)> h) override { handler = std::move(h); }
  std::function<void(const ports::OdometryIncrement&)> handler;
};

// The reports in order, with what SLAM held when each arrived.
struct Reports final : RobotObserver {
  void on_odometry(const ports::OdometryIncrement& inc) override {
    log.push_back("odometry " + std::to_string(inc.time.seconds()));
    slam_x_at_odometry = explorer->slam().pose().x;
  }
  void on_range_observation(const slam::RangeObservation& o) override {
    log.push_back("range " + std::to_string(o.mote_id));
  }
  void on_rssi(const RssiObservation&) override { log.push_back("rssi"); }
  void on_mote_discovered(const DiscoveredMote& m) override { log.push_back("discovered " + m.name); }
  const Explorer* explorer = nullptr;
  std::vector<std::string> log;
  double slam_x_at_odometry = 0.0;
};

TEST(Explorer, ReportsSlamInputsToItsObserverAfterSlamUsedThem) {
  StillDrive drive;
  HandOdometry odometry;
  testing::FakeRadio radio(1);
  testing::FakeTimer timer;
  Explorer explorer(ExplorerConfig{}, drive, odometry, radio, timer, common::Rng(7));
  Reports reports;
  reports.explorer = &explorer;
  explorer.set_observer(&reports);

  odometry.handler({common::Time::ms(100), 0.5, 0.0});
  EXPECT_NEAR(reports.slam_x_at_odometry, 0.5, 1e-9);  // predicted before the report
  const auto reply = protocol::encode(protocol::HelloReply{5, 0, 12, "cup"});
  radio.deliver(ports::RadioFrame{5, 1, reply.am_type, reply.payload}, common::Time::ms(120), -30);
  EXPECT_EQ(reports.log, (std::vector<std::string>{"odometry 0.100000", "range 5", "discovered cup"}));
}

}  // namespace
}  // namespace smartobj::core::robot

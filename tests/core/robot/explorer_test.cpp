// The Explorer on fake ports (tests/core/robot/fake_robot_ports.hpp): a kinematic base, scripted motes and a
// timer advanced by hand, so its route following, HELLO discovery, SLAM feeding and stall recovery are
// tested without the simulator.
#include "core/robot/explorer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/core/robot/fake_robot_ports.hpp"

namespace smartobj::core::robot {
namespace {

using common::Point2D;
using common::Pose2D;
using common::Time;
using testing::FakeAir;
using testing::FakeBase;
using testing::FakeTimer;
using testing::Recorder;
using testing::ScriptedMote;

ExplorerConfig config_with_route(std::vector<Point2D> route, Pose2D start = {1, 1, 0}) {
  ExplorerConfig c;
  c.route.waypoints = std::move(route);
  c.start = start;
  c.slam.bounds = {-1, -1, 9, 7};
  return c;
}

// The ports of one robot; the explorer is built on them by each test (its config differs).
struct Rig {
  explicit Rig(FakeBase::Config base_config) : base(timer, std::move(base_config)), air(timer, base) {}
  FakeTimer timer;
  FakeBase base;
  FakeAir air;
};

FakeBase::Config base_at(Pose2D start) {
  FakeBase::Config c;
  c.start = start;
  return c;
}

double distance(const Pose2D& a, Point2D b) { return std::hypot(a.x - b.x, a.y - b.y); }

TEST(Explorer, FollowsItsRouteToTheEndWithAPerfectBase) {
  const std::vector<Point2D> route{{3, 1}, {3, 3}, {1, 3}};
  const ExplorerConfig config = config_with_route(route);
  Rig rig(base_at(config.start));
  Explorer explorer(config, rig.base, rig.base, rig.air, rig.timer, common::Rng(1));
  explorer.start();
  std::vector<double> closest(route.size(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < 600 && !explorer.driver().follower().finished(); ++i) {
    rig.timer.advance(Time::ms(50));
    for (std::size_t k = 0; k < route.size(); ++k) closest[k] = std::min(closest[k], distance(rig.base.pose(), route[k]));
  }
  ASSERT_TRUE(explorer.driver().follower().finished()) << "route not done in 30 s";
  const double tolerance = config.route.goal_tolerance_m;
  for (std::size_t k = 0; k < route.size(); ++k) EXPECT_LE(closest[k], tolerance + 0.02) << "waypoint " << k;
  // A perfect base: dead reckoning is the truth, and no stall was ever suspected.
  const Pose2D dr = explorer.driver().odometry_estimate().pose();
  EXPECT_NEAR(dr.x, rig.base.pose().x, 1e-9);
  EXPECT_NEAR(dr.y, rig.base.pose().y, 1e-9);
  EXPECT_NEAR(common::wrap_angle(dr.theta - rig.base.pose().theta), 0.0, 1e-9);
  EXPECT_EQ(explorer.driver().stall_recovery().recoveries(), 0);
  // At the end the wheels are stopped and stay so.
  EXPECT_EQ(rig.base.left_command(), 0.0);
  EXPECT_EQ(rig.base.right_command(), 0.0);
  const Pose2D end = rig.base.pose();
  rig.timer.advance(Time::s(2));
  EXPECT_EQ(rig.base.pose().x, end.x);
  EXPECT_EQ(rig.base.pose().y, end.y);
  EXPECT_FALSE(explorer.driver().running());
}

TEST(Explorer, BroadcastsHelloAtTheConfiguredPeriod) {
  ExplorerConfig config = config_with_route({{3, 1}});
  config.discovery.hello_period = Time::ms(700);
  Rig rig(base_at(config.start));
  Explorer explorer(config, rig.base, rig.base, rig.air, rig.timer, common::Rng(1));
  explorer.start();
  rig.timer.advance(Time::ms(7050));
  const auto hellos = rig.air.sent_of<protocol::Hello>();
  ASSERT_EQ(hellos.size(), 11U);  // at 0, 0.7, ..., 7.0 s
  for (std::size_t i = 0; i < hellos.size(); ++i) {
    EXPECT_EQ(hellos[i].time, Time::ms(700) * static_cast<std::int64_t>(i));
    EXPECT_EQ(hellos[i].frame.destination, ports::kBroadcastAddress);
    EXPECT_EQ(hellos[i].frame.source, rig.air.address());
    const auto& hello = std::get<protocol::Hello>(hellos[i].message);
    EXPECT_EQ(hello.sequence, i);
    EXPECT_EQ(hello.reply_window_ms, config.discovery.reply_window_ms);
  }
  EXPECT_EQ(explorer.discovery().stats().hellos_sent, hellos.size());
}

TEST(Explorer, EveryReceivedPacketBecomesASlamObservation) {
  const ExplorerConfig config = config_with_route({{4, 1}, {4, 3}});
  Rig rig(base_at(config.start));
  std::vector<std::vector<std::uint8_t>> blocks(3, std::vector<std::uint8_t>(60, 0x5A));
  rig.air.add(ScriptedMote{4, "mug", {2, 4}, blocks});
  rig.air.add(ScriptedMote{9, "kettle", {5, 0}, {}});
  Explorer explorer(config, rig.base, rig.base, rig.air, rig.timer, common::Rng(1));
  Recorder heard(explorer);
  explorer.start();
  rig.timer.advance(Time::ms(3500));
  // Fragments are packets too: ask the mug for its blocks on the way.
  ASSERT_TRUE(explorer.discovery().request_descriptors(4));
  rig.timer.advance(Time::ms(1500));

  ASSERT_GT(rig.air.delivered(), 8);
  EXPECT_EQ(static_cast<int>(heard.observations.size()), rig.air.delivered());
  EXPECT_EQ(explorer.discovery().stats().blocks, 3U) << "the fragments arrived";
  int from_mug = 0, from_kettle = 0;
  for (const auto& o : heard.observations) {
    (o.mote_id == 4 ? from_mug : from_kettle) += 1;
    EXPECT_TRUE(o.mote_id == 4 || o.mote_id == 9) << o.mote_id;
    // RSSI in dBm: the register plus the CC2420's offset, so an integer offset by -45.
    EXPECT_DOUBLE_EQ(o.rssi_dbm - std::round(o.rssi_dbm), 0.0);
    EXPECT_LT(o.rssi_dbm, -30.0);
  }
  EXPECT_GT(from_mug, from_kettle) << "the mug's fragments";
  // SLAM counted the same packets, mote by mote.
  ASSERT_TRUE(explorer.slam().mote(4));
  ASSERT_TRUE(explorer.slam().mote(9));
  EXPECT_EQ(explorer.slam().mote(4)->observations, from_mug);
  EXPECT_EQ(explorer.slam().mote(9)->observations, from_kettle);
  EXPECT_EQ(explorer.discovery().motes().at(4).name, "mug");
  EXPECT_EQ(explorer.discovery().motes().at(9).block_count, 0);
  // And every odometry increment reached the listener after SLAM's prediction.
  EXPECT_EQ(heard.odometry, 500);  // a 10 ms base for 5 s
}

// Bytes that are not a mote's packet are not a range either: a malformed payload, a HELLO reply whose mote id
// is not its sender, another robot's HELLO. None reaches SLAM.
TEST(Explorer, PacketsThatAreNotAMotesAreNoObservation) {
  const ExplorerConfig config = config_with_route({{4, 1}});
  Rig rig(base_at(config.start));
  rig.air.add(ScriptedMote{4, "mug", {2, 4}, {}});
  Explorer explorer(config, rig.base, rig.base, rig.air, rig.timer, common::Rng(1));
  Recorder heard(explorer);
  explorer.start();
  rig.timer.advance(Time::ms(500));
  const std::size_t before = heard.observations.size();
  ASSERT_EQ(before, 1U);
  const auto reply = protocol::encode(protocol::HelloReply{4, 0, 0, "mug"});
  rig.air.inject({4, 0, protocol::kAmHelloReply, {1, 2, 3}});  // too short
  rig.air.inject({7, 0, reply.am_type, reply.payload});         // mote 4's reply sent by mote 7
  const auto hello = protocol::encode(protocol::Hello{3, 100});
  rig.air.inject({9, ports::kBroadcastAddress, hello.am_type, hello.payload});
  EXPECT_EQ(heard.observations.size(), before);
  EXPECT_EQ(explorer.discovery().stats().malformed, 2U);
  EXPECT_FALSE(explorer.slam().mote(7));
  EXPECT_FALSE(explorer.slam().mote(9));
  EXPECT_EQ(explorer.slam().mote(4)->observations, 1);
}

// Three motes whose places the map knows from the start (camera fixes), two of them ahead on the route, and
// odometry that reads 25 % too far: dead reckoning stops short of the route's end, the SLAM pose, held by the
// motes' ranges, much less so. Each
// setting steers by its own pose: at the end that pose is at the goal.
TEST(Explorer, SteersByTheSlamPoseOnlyWhenAskedTo) {
  const Point2D goal{5, 1};
  const std::vector<Point2D> motes{{6.5, 1.5}, {6, 0}, {0, 1}};
  const auto drive = [&](bool steer_by_slam) {
    ExplorerConfig config = config_with_route({goal});
    config.steer_by_slam = steer_by_slam;
    config.discovery.hello_period = Time::ms(250);
    config.slam.sigma_db = 2.0;  // the fake air has no shadowing, only the register's 1 dB steps
    config.slam.motion.d_var_per_m = 0.15 * 0.15;  // a base known to be poorly calibrated
    FakeBase::Config b = base_at(config.start);
    b.odometry_scale = 1.25;
    Rig rig(b);
    for (std::size_t k = 0; k < motes.size(); ++k)
      rig.air.add(ScriptedMote{static_cast<std::uint16_t>(k + 1), "m" + std::to_string(k), motes[k], {}});
    Explorer explorer(config, rig.base, rig.base, rig.air, rig.timer, common::Rng(3));
    explorer.start();
    rig.timer.advance(Time::ms(100));  // every mote heard once
    for (std::size_t k = 0; k < motes.size(); ++k) {
      const Point2D m = motes[k];
      slam::CameraFix fix;
      fix.time = rig.timer.now();
      fix.mote_id = static_cast<std::uint16_t>(k + 1);
      fix.range_m = std::hypot(m.x - config.start.x, m.y - config.start.y);
      fix.bearing_rad = std::atan2(m.y - config.start.y, m.x - config.start.x);
      fix.sigma_range_m = 0.02;
      fix.sigma_bearing_rad = 0.01;
      EXPECT_TRUE(explorer.observe_camera_fix(fix));
    }
    for (int i = 0; i < 600 && !explorer.driver().follower().finished(); ++i) rig.timer.advance(Time::ms(50));
    EXPECT_TRUE(explorer.driver().follower().finished());
    struct End {
      Pose2D truth, dead_reckoning, slam;
    };
    return End{rig.base.pose(), explorer.driver().odometry_estimate().pose(), explorer.slam().pose()};
  };
  const double tolerance = ExplorerConfig{}.route.goal_tolerance_m;
  const auto by_dr = drive(false);
  EXPECT_LE(distance(by_dr.dead_reckoning, goal), tolerance + 0.02);
  EXPECT_NEAR(distance(by_dr.truth, goal), 4 * 0.2, 0.2) << "25 % too far read: 0.8 m short of 4 m";
  // Not steered by, the SLAM pose still tracks the truth better than dead reckoning does.
  EXPECT_LT(distance(by_dr.slam, {by_dr.truth.x, by_dr.truth.y}), 0.4);
  const auto by_slam = drive(true);

  EXPECT_LE(distance(by_slam.slam, goal), tolerance + 0.02);
  EXPECT_GT(distance(by_slam.dead_reckoning, goal), 0.3) << "dead reckoning ran on past the goal";
  EXPECT_LT(distance(by_slam.truth, goal), distance(by_dr.truth, goal) - 0.2) << "the motes held the SLAM pose";
}

TEST(Explorer, RecoversFromAStallWhenTheBaseStopsMoving) {
  const ExplorerConfig config = config_with_route({{5, 1}});
  FakeBase::Config b = base_at(config.start);
  b.blocked = [](const Pose2D& p) { return p.x > 2.0; };  // a wall at x = 2 across the route
  Rig rig(b);
  Explorer explorer(config, rig.base, rig.base, rig.air, rig.timer, common::Rng(1));
  explorer.start();
  // Until the wall: no stall.
  while (rig.base.blocked_steps() == 0 && rig.timer.now() < Time::s(10)) rig.timer.advance(Time::ms(10));
  ASSERT_GT(rig.base.blocked_steps(), 0) << "never reached the wall";
  EXPECT_EQ(explorer.driver().stall_recovery().recoveries(), 0);
  const Time hit = rig.timer.now();
  // About a window (1 s) later the driver notices, and backs off.
  double least_x = rig.base.pose().x;
  bool reversed = false;
  while (rig.timer.now() < hit + Time::ms(2500)) {
    rig.timer.advance(Time::ms(10));
    reversed = reversed || (rig.base.left_command() < 0 && rig.base.right_command() < 0);
    if (explorer.driver().stall_recovery().recoveries() > 0) least_x = std::min(least_x, rig.base.pose().x);
  }
  EXPECT_GE(explorer.driver().stall_recovery().recoveries(), 1);
  EXPECT_TRUE(reversed);
  EXPECT_LT(least_x, 2.0 - 0.1) << "backed off the wall";
  EXPECT_FALSE(explorer.driver().follower().finished());
  // Against a wall that stays, it tries again a few times, then gives the waypoint up (skipped, not reached)
  // instead of pushing at it for the rest of the run.
  rig.timer.advance(Time::s(30));
  EXPECT_EQ(explorer.driver().stall_recovery().recoveries(), config.route.max_stalls_per_waypoint);
  EXPECT_TRUE(explorer.driver().follower().finished());
  EXPECT_EQ(explorer.driver().follower().skipped(), 1u);
  EXPECT_LE(rig.base.pose().x, 2.0);
  EXPECT_EQ(rig.base.left_command(), 0.0) << "the route ended with its wheels still turning";
  EXPECT_EQ(rig.base.right_command(), 0.0);
}

}  // namespace
}  // namespace smartobj::core::robot

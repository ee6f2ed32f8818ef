// The Mission's phases on fake ports (mission_world.hpp): what ends exploration, Discovery Mode, and every way a
// target is given up (a silent mote, undecodable blocks, a scan, travel or transfer cut short), and the order
// targets are visited in.
#include <gtest/gtest.h>

#include "tests/core/robot/mission_world.hpp"

namespace smartobj::core::robot {
namespace {

using namespace mission_world;

TEST(Mission, WithNoMotesHeardEndsExplorationAtTheTimeoutAndCompletesWithNoTargets) {
  MissionConfig config = basic_config();
  config.explore.route.waypoints = {{5, 1}, {5, 4}, {1, 4}, {1, 1}};
  config.explore.route.loop = true;  // never done: only the timeout ends it
  config.explore_timeout = Time::s(3);
  World w(config, {}, blank_scene());
  w.mission->start();
  w.run(Time::s(10));
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto explored = w.heard->first("explored");
  ASSERT_TRUE(explored);
  EXPECT_TRUE(contains(explored->detail, "explore timeout")) << explored->detail;
  EXPECT_TRUE(contains(explored->detail, "0 motes discovered")) << explored->detail;
  // The first control tick after the timeout.
  EXPECT_GT(explored->time, Time::s(3));
  EXPECT_LE(explored->time, Time::s(3) + config.explore.control_period);
  const auto complete = w.heard->first("complete");
  ASSERT_TRUE(complete);
  EXPECT_EQ(complete->detail, "0 objects labelled");
  EXPECT_EQ(w.heard->count("target_chosen"), 0);
  EXPECT_TRUE(w.mission->labels().empty());
  EXPECT_EQ(w.mission->phase(), MissionPhase::kDone);
  // And the robot stands still from then on.
  const Pose2D end = w.base->pose();
  w.timer.advance(Time::s(3));
  EXPECT_EQ(w.base->pose().x, end.x);
  EXPECT_EQ(w.base->pose().y, end.y);
  EXPECT_EQ(w.base->pose().theta, end.theta);
}

// The route done, the nearest mote is the target: the robot goes to a viewpoint of it, and there, in Discovery
// Mode, tells every other mote to SLEEP and asks the target alone for its descriptors. The other mote, holding
// none, is given up for that as soon as it is chosen, and never asked.
TEST(Mission, ADiscoveredMoteBecomesATargetAndDiscoveryModeSleepsTheOthers) {
  const MissionConfig config = basic_config();
  ScriptedMote kettle{6, "kettle", {6, 4}, {}};
  World w(config, {silent(5, "mug", {4, 2}), kettle}, blank_scene());
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto explored = w.heard->first("explored");
  ASSERT_TRUE(explored);
  EXPECT_TRUE(contains(explored->detail, "route done, 2 motes discovered")) << explored->detail;

  const auto chosen = w.heard->of("target_chosen");
  ASSERT_EQ(chosen.size(), 2U) << w.heard->story();
  EXPECT_EQ(chosen[0].mote_id, 5) << "the mug is nearer";
  EXPECT_TRUE(contains(chosen[0].detail, "mug near (")) << chosen[0].detail;
  const Point2D estimate = point_in(chosen[0].detail);
  EXPECT_LT(std::hypot(estimate.x - 4, estimate.y - 2), 0.2) << chosen[0].detail;
  EXPECT_EQ(chosen[1].mote_id, 6);

  // Discovery Mode at the viewpoint: search_radius_m from the mug.
  const auto mode = w.heard->first("discovery_mode");
  ASSERT_TRUE(mode);
  EXPECT_EQ(mode->mote_id, 5);
  EXPECT_TRUE(contains(mode->detail, "SLEEP to 1 motes")) << mode->detail;
  const Pose2D there = *w.heard->pose_at_first("discovery_mode");
  EXPECT_NEAR(distance(there, {4, 2}), config.search_radius_m, config.explore.route.goal_tolerance_m + 0.05);
  EXPECT_LT(distance(w.base->pose_at(mode->time), {there.x, there.y}), 1e-6) << "a perfect base: the pose is the truth";

  const auto sleeps = w.air->sent_of<protocol::Sleep>();
  ASSERT_EQ(sleeps.size(), 2U) << "sleep_repeats to the kettle alone";
  for (const auto& s : sleeps) {
    EXPECT_EQ(s.frame.destination, 6);
    EXPECT_EQ(s.time, mode->time);
    EXPECT_EQ(std::get<protocol::Sleep>(s.message).duration_ms, config.sleep.count_ns() / 1'000'000);
  }
  const auto requests = w.air->sent_of<protocol::DescriptorRequest>();
  ASSERT_FALSE(requests.empty());
  for (const auto& r : requests) {
    EXPECT_EQ(r.frame.destination, 5) << "the kettle is never asked";
    EXPECT_GE(r.time, mode->time);
  }
  EXPECT_TRUE(std::get<protocol::DescriptorRequest>(requests[0].message).all);

  const auto gave_up = w.heard->of("gave_up");
  ASSERT_EQ(gave_up.size(), 2U);
  EXPECT_EQ(gave_up[1].mote_id, 6);
  EXPECT_EQ(gave_up[1].detail, "its mote holds no descriptors");
  EXPECT_EQ(gave_up[1].time, chosen[1].time);
  EXPECT_EQ(w.heard->first("complete")->detail,
            "0 objects labelled; mote 5 given up: " + gave_up[0].detail + "; mote 6 given up: its mote holds no descriptors");
}

// A mote that answers HELLO and then sends no fragment: the request is repeated max_request_rounds times, an
// idle timeout apart, and the target is given up as silent; the mission goes on (here: to its end).
TEST(Mission, ATransferThatNeverArrivesIsGivenUpWhenItsRequestsRunOut) {
  MissionConfig config = basic_config();
  config.explore.discovery.transfer_idle_timeout = Time::ms(500);
  config.explore.discovery.max_request_rounds = 3;
  World w(config, {silent(5, "mug", {4, 2})}, blank_scene());
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto mode = w.heard->first("discovery_mode");
  ASSERT_TRUE(mode);
  const auto requests = w.air->sent_of<protocol::DescriptorRequest>(5);
  ASSERT_EQ(requests.size(), 3U);
  for (std::size_t i = 0; i < requests.size(); ++i) EXPECT_EQ(requests[i].time, mode->time + Time::ms(500) * static_cast<std::int64_t>(i));
  const auto descriptors = w.heard->first("descriptors");
  ASSERT_TRUE(descriptors);
  EXPECT_EQ(descriptors->detail, "0/5 blocks in 3 requests, 0 rejected");
  const auto gave_up = w.heard->first("gave_up");
  ASSERT_TRUE(gave_up);
  EXPECT_EQ(gave_up->mote_id, 5);
  EXPECT_EQ(gave_up->detail, "mote silent: no descriptor arrived");
  EXPECT_EQ(gave_up->time, mode->time + Time::ms(1500));
  EXPECT_EQ(w.heard->count("target_chosen"), 1) << "a silent mote is not tried again";
  EXPECT_EQ(w.heard->count("scan"), 0);
}

// The same silent mote with a phase timeout shorter than its request rounds: the transfer phase ends at the
// timeout, with that reason.
TEST(Mission, ATransferStillWaitingAtThePhaseTimeoutIsGivenUpForIt) {
  MissionConfig config = basic_config();
  config.explore.discovery.transfer_idle_timeout = Time::s(2);
  config.phase_timeout = Time::s(3);
  World w(config, {silent(5, "mug", {4, 2})}, blank_scene());
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto mode = w.heard->first("discovery_mode");
  const auto gave_up = w.heard->first("gave_up");
  ASSERT_TRUE(mode && gave_up);
  EXPECT_EQ(gave_up->detail, "descriptor transfer timed out");
  EXPECT_GT(gave_up->time, mode->time + config.phase_timeout);
  EXPECT_LE(gave_up->time, mode->time + config.phase_timeout + config.explore.control_period);
  EXPECT_EQ(w.heard->count("descriptors"), 0) << "the transfer had not finished";
  EXPECT_EQ(w.air->sent_of<protocol::DescriptorRequest>(5).size(), 2U) << "at 0 and 2 s";
}

// Blocks that arrive but do not decode (bad CRCs): a cloud too small to recognise anything with.
TEST(Mission, DescriptorsThatDoNotDecodeAreGivenUpAsTooFew) {
  MissionConfig config = basic_config();
  std::vector<std::vector<std::uint8_t>> junk(10, std::vector<std::uint8_t>(100, 0xAB));
  World w(config, {ScriptedMote{5, "mug", {4, 2}, junk}}, blank_scene());
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto descriptors = w.heard->first("descriptors");
  ASSERT_TRUE(descriptors);
  EXPECT_EQ(descriptors->detail, "10/10 blocks in 1 requests, 10 rejected");
  EXPECT_EQ(w.heard->first("gave_up")->detail, "too few valid descriptors");
  EXPECT_EQ(w.heard->count("scan"), 0);
}

// A valid cloud, but frames that never show the object: one scan per viewpoint, `viewpoints` of them spread
// around the estimate, then the target is given up. The cloud is asked for once, not at every viewpoint.
TEST(Mission, AScanWhoseFramesNeverShowTheObjectGivesUpAfterItsViewpoints) {
  MissionConfig config = basic_config();
  config.viewpoints = 3;
  config.scan_half_width_rad = 0.6;  // short sweeps: the test is about their number, not their width
  const Point2D mug{4, 3};
  FakeCamera::Config camera;
  camera.intrinsics = intrinsics(160, 120);
  config.targets = {"mug"};  // the kettle is only there to be told to sleep
  World w(config, {ScriptedMote{5, "mug", mug, poster_blocks(20)}, silent(6, "kettle", {7, 6})}, blank_scene(), camera);
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  EXPECT_EQ(w.heard->count("travel"), 3) << w.heard->story();
  EXPECT_EQ(w.heard->count("scan"), 3);
  EXPECT_EQ(w.heard->count("not_seen"), 3);
  EXPECT_EQ(w.heard->count("discovery_mode"), 1);
  EXPECT_EQ(w.heard->count("descriptors"), 1);
  EXPECT_EQ(w.air->sent_of<protocol::DescriptorRequest>().size(), 1U);
  EXPECT_EQ(w.air->sent_of<protocol::Sleep>().size(), 2U) << "the kettle, once";
  const auto gave_up = w.heard->of("gave_up");
  ASSERT_EQ(gave_up.size(), 1U);
  EXPECT_EQ(gave_up[0].detail, "not visible from any viewpoint");
  EXPECT_EQ(w.heard->count("sighted"), 0);
  EXPECT_GT(w.mission->frames_described(), 3);
  EXPECT_EQ(static_cast<int>(w.heard->recognitions.size()), w.mission->frames_described());
  for (const auto& r : w.heard->recognitions) {
    EXPECT_FALSE(r.present);
    EXPECT_EQ(r.target, 5);
  }
  // The viewpoints: each at the search radius from the mug, at least 60 degrees around from the others.
  std::vector<double> bearings;
  for (std::size_t i = 0; i < w.heard->events.size(); ++i) {
    if (w.heard->events[i].type != core::robot::MissionEventType::kScan) continue;
    const Pose2D p = w.heard->poses[i];
    EXPECT_NEAR(distance(p, mug), config.search_radius_m, config.explore.route.goal_tolerance_m + 0.05);
    bearings.push_back(std::atan2(p.y - mug.y, p.x - mug.x));
  }
  for (std::size_t i = 0; i < bearings.size(); ++i)
    for (std::size_t j = i + 1; j < bearings.size(); ++j)
      EXPECT_GE(std::abs(common::wrap_angle(bearings[i] - bearings[j])), std::numbers::pi / 3 - 0.1) << i << " " << j;
  EXPECT_EQ(w.heard->first("complete")->detail, "0 objects labelled; mote 5 given up: not visible from any viewpoint");
}

// A sweep turns no faster than smears a frame by scan_max_blur_px, by the frames' exposure and focal length: a
// longer exposure (dim light) gives a slower sweep, a short one leaves the nominal rate.
TEST(Mission, ASweepTurnsNoFasterThanItsBlurLimitAllowsForTheExposure) {
  const auto fastest_sweep_rate = [](Time exposure) {
    MissionConfig config = basic_config();
    config.viewpoints = 1;
    config.scan_max_blur_px = 0.5;
    FakeCamera::Config camera;
    camera.intrinsics = intrinsics(160, 120);
    camera.exposure = exposure;
    World w(config, {ScriptedMote{5, "mug", {4, 3}, poster_blocks(20)}}, blank_scene(), camera);
    w.start_with_known_motes();
    w.run();
    EXPECT_TRUE(w.mission->done()) << w.heard->story();
    const auto scan = w.heard->first("scan"), not_seen = w.heard->first("not_seen");
    EXPECT_TRUE(scan && not_seen) << w.heard->story();
    if (!scan || !not_seen) return 0.0;
    double fastest = 0;
    const Time step = Time::ms(100);
    for (Time t = scan->time + step; t <= not_seen->time; t += step)
      fastest = std::max(fastest, std::abs(common::wrap_angle(w.base->pose_at(t).theta - w.base->pose_at(t - step).theta)) /
                                      step.seconds());
    return fastest;
  };
  const double fx = intrinsics(160, 120).fx;
  // 20 ms: 0.5 px / (fx * 0.02 s) = 0.19 rad/s, under the nominal 0.70.
  const double limited = fastest_sweep_rate(Time::ms(20));
  EXPECT_LE(limited, 0.5 / (fx * 0.020) * 1.05);
  EXPECT_GT(limited, 0.5 / (fx * 0.020) * 0.8);
  // 2 ms: the limit (1.9 rad/s) is above the nominal rate, which holds.
  const double nominal = MissionConfig{}.scan_turn_rate_rad_s, unlimited = fastest_sweep_rate(Time::ms(2));
  EXPECT_GT(unlimited, 0.8 * nominal);
  EXPECT_LE(unlimited, 1.05 * nominal);
}

// A sweep too slow to finish: the scan ends at the phase timeout, and so does each of the others.
TEST(Mission, AScanIsCutShortAtThePhaseTimeout) {
  MissionConfig config = basic_config();
  config.viewpoints = 2;
  config.phase_timeout = Time::s(8);  // travel to a viewpoint takes less, a sweep at 0.02 rad/s far more
  config.scan_turn_rate_rad_s = 0.02;
  FakeCamera::Config camera;
  camera.intrinsics = intrinsics(160, 120);
  World w(config, {ScriptedMote{5, "mug", {4, 3}, poster_blocks(20)}}, blank_scene(), camera);
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto scans = w.heard->of("scan"), not_seen = w.heard->of("not_seen");
  ASSERT_EQ(scans.size(), 2U) << w.heard->story();
  ASSERT_EQ(not_seen.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(not_seen[i].time, scans[i].time + config.phase_timeout);
    EXPECT_LE(not_seen[i].time, scans[i].time + config.phase_timeout + config.explore.control_period);
  }
  EXPECT_EQ(w.heard->first("gave_up")->detail, "not visible from any viewpoint");
}

// A base that stops moving for good once the exploration is over: every leg to a viewpoint ends at the phase
// timeout, and with the viewpoints spent the target is given up as unreachable.
TEST(Mission, ATravelThatNeverArrivesEndsAtThePhaseTimeoutViewpointByViewpoint) {
  MissionConfig config = basic_config();
  config.viewpoints = 2;
  config.phase_timeout = Time::s(30);  // more than twice the legs (3-4 m) at cruise speed
  config.max_bumps_per_leg = 1000;  // only the timeout ends a leg
  World w(config, {silent(5, "mug", {5, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto travels = w.heard->of("travel"), timeouts = w.heard->of("travel_timeout");
  ASSERT_EQ(travels.size(), 2U) << w.heard->story();
  ASSERT_EQ(timeouts.size(), 2U);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(timeouts[i].time, travels[i].time + config.phase_timeout);
    EXPECT_LE(timeouts[i].time, travels[i].time + config.phase_timeout + config.explore.control_period);
  }
  EXPECT_EQ(w.heard->first("gave_up")->detail, "could not reach a viewpoint");
  EXPECT_EQ(w.heard->count("discovery_mode"), 0);
  EXPECT_NE(w.heard->first("complete")->detail.find("mote 5 given up: could not reach a viewpoint"), std::string::npos);
  EXPECT_TRUE(w.air->sent_of<protocol::DescriptorRequest>().empty());
}

// A leg longer than the phase timeout allows at cruise speed gets twice its path instead: a timeout that suits
// a room must not cut a leg across a large floor short.
TEST(Mission, ALongLegGetsTwiceItsPathAtCruiseSpeedBeforeItTimesOut) {
  MissionConfig config = basic_config();
  config.viewpoints = 1;
  config.phase_timeout = Time::s(1);
  config.max_bumps_per_leg = 1000;
  const Point2D mug{5, 3};
  World w(config, {silent(5, "mug", mug)}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  const auto travel = w.heard->first("travel"), timeout = w.heard->first("travel_timeout");
  const auto at_travel = w.heard->pose_at_first("travel");
  ASSERT_TRUE(travel && timeout && at_travel) << w.heard->story();
  // The path is at least the straight line to the search ring.
  const double shortest_m = distance(*at_travel, mug) - config.search_radius_m;
  ASSERT_GT(shortest_m, 1.0);
  EXPECT_GE((timeout->time - travel->time).seconds(), 2.0 * shortest_m / config.explore.route.cruise_speed_mps);
}

// Three motes, each given up quickly (silent): they are visited nearest first, from wherever the robot is
// when it chooses, not in the order of their ids or of their distance from the start.
TEST(Mission, TargetsAreVisitedNearestFirst) {
  MissionConfig config = basic_config();
  config.explore.discovery.transfer_idle_timeout = Time::ms(200);
  config.explore.discovery.max_request_rounds = 1;
  // From the start (2, 1) after exploring: the cup (3) is nearest, then the kettle (1) 4.1 m and the mug (2)
  // 4.5 m. From the cup's viewpoint (about (3.7, 1)) the mug is nearer than the kettle.
  World w(config, {silent(1, "kettle", {2, 5.1}), silent(2, "mug", {6.5, 2.5}), silent(3, "cup", {5.5, 1})},
          blank_scene());
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  std::vector<std::uint16_t> order;
  std::set<std::uint16_t> left{1, 2, 3};
  for (std::size_t i = 0; i < w.heard->events.size(); ++i) {
    const auto& e = w.heard->events[i];
    if (e.type != core::robot::MissionEventType::kTargetChosen) continue;
    order.push_back(e.mote_id);
    const Pose2D at = w.heard->poses[i];
    for (const std::uint16_t other : left)
      EXPECT_LE(distance(at, w.positions.at(e.mote_id)), distance(at, w.positions.at(other)))
          << e.mote_id << " chosen, " << other << " nearer";
    left.erase(e.mote_id);
  }
  EXPECT_EQ(order, (std::vector<std::uint16_t>{3, 2, 1})) << w.heard->story();
  EXPECT_EQ(w.heard->count("gave_up"), 3);
}

// Wanted names restrict the targets: the other motes are only told to sleep, and a wanted name no mote
// answered with is reported as not found.
TEST(Mission, TheTargetsListRestrictsWhichMotesAreVisited) {
  MissionConfig config = basic_config();
  config.targets = {"mug", "teapot"};
  config.explore.discovery.transfer_idle_timeout = Time::ms(200);
  config.explore.discovery.max_request_rounds = 1;
  World w(config, {silent(1, "kettle", {3, 1.5}), silent(2, "mug", {6, 4}), silent(3, "cup", {2.5, 2})},
          blank_scene());
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto chosen = w.heard->of("target_chosen");
  ASSERT_EQ(chosen.size(), 1U) << w.heard->story();
  EXPECT_EQ(chosen[0].mote_id, 2) << "the mug, though the kettle and the cup are nearer";
  for (const auto& r : w.air->sent_of<protocol::DescriptorRequest>()) EXPECT_EQ(r.frame.destination, 2);
  EXPECT_EQ(w.air->sent_of<protocol::Sleep>(1).size(), 2U);
  EXPECT_EQ(w.air->sent_of<protocol::Sleep>(3).size(), 2U);
  const auto not_found = w.heard->of("not_found");
  ASSERT_EQ(not_found.size(), 2U) << "the mug was given up, the teapot never heard";
  EXPECT_EQ(not_found[0].detail, "mug");
  EXPECT_EQ(not_found[1].detail, "teapot");
}

}  // namespace
}  // namespace smartobj::core::robot

// The Mission on fake ports (tests/core/robot/fake_robot_ports.hpp): a perfect kinematic base, scripted motes
// and a camera whose frames each test chooses, so the state machine's phases, give-ups and target choice are
// tested without the simulator. Where a test needs the map to know where the motes are, it tells SLAM with a
// camera fix of each from the start (seed_map): target choice and viewpoints then work from true positions,
// whatever the particle filters would have made of a short route.
#include "core/robot/mission.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "core/robot/object_sighting.hpp"
#include "core/vision/cloud_block.hpp"
#include "core/vision/opencv_extractors.hpp"
#include "tests/core/robot/fake_robot_ports.hpp"
#include "tests/core/robot/floor_plans.hpp"
#include "tests/core/vision/synthetic_images.hpp"

namespace smartobj::core::robot {
namespace {

using common::Point2D;
using common::Pose2D;
using common::Time;
using testing::FakeAir;
using testing::FakeBase;
using testing::FakeCamera;
using testing::FakeTimer;
using testing::Recorder;
using testing::ScriptedMote;

constexpr Pose2D kStart{1, 1, 0};

// A short exploration (1 m east), SIFT on both sides, and patience enough that only the test's own limits end
// a phase.
MissionConfig basic_config() {
  MissionConfig c;
  c.explore.start = kStart;
  c.explore.route.waypoints = {{2, 1}};
  c.explore.slam.bounds = {-1, -1, 9, 7};
  c.method = vision::Method::kSift;
  c.explore_timeout = Time::s(60);
  c.phase_timeout = Time::s(40);
  return c;
}

ports::CameraIntrinsics intrinsics(int width = 640, int height = 480) {
  ports::CameraIntrinsics k;
  k.fx = k.fy = 525.0 * width / 640;
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  k.width = width;
  k.height = height;
  return k;
}

// Grey frames without a feature: nothing can ever be recognised in them. Small, so they cost nothing.
FakeCamera::Scene blank_scene() {
  return [](const Pose2D&) { return cv::Mat(120, 160, CV_8UC3, cv::Scalar(128, 128, 128)); };
}

// The poster's reference view: this many pixels across at 1 m.
constexpr std::uint64_t kPosterSeed = 21;
const cv::Mat& the_poster() {
  static const cv::Mat p = vision::testing::poster(kPosterSeed, 240);
  return p;
}

// A clutter background with the poster standing at `object` (its centre at the camera's height, facing the
// camera), drawn by a pinhole camera at the mount of a robot at the true pose: 240 px across at 1 m depth.
FakeCamera::Scene poster_scene(Point2D object, CameraMount2D mount) {
  return [object, mount](const Pose2D& truth) {
    const ports::CameraIntrinsics k = intrinsics();
    cv::Mat img = vision::testing::background(5, {k.width, k.height});
    const Pose2D cam = camera_pose(truth, mount);
    const double c = std::cos(cam.theta), s = std::sin(cam.theta);
    const double dx = object.x - cam.x, dy = object.y - cam.y;
    const double ahead = c * dx + s * dy, left = -s * dx + c * dy;
    if (ahead < 0.3) return img;
    const double scale = 1.0 / ahead, u = k.cx - k.fx * left / ahead, h = the_poster().cols / 2.0;
    const cv::Mat H = (cv::Mat_<double>(3, 3) << scale, 0, u - scale * h, 0, scale, k.cy - scale * h, 0, 0, 1);
    vision::testing::paste(img, the_poster(), H);
    return img;
  };
}

// The poster's SIFT cloud as mote blocks, `n` of them.
std::vector<std::vector<std::uint8_t>> poster_blocks(std::size_t n = 60) {
  static const auto all = [] {
    vision::SiftExtractor sift;
    vision::DescriptorCloud cloud = vision::build_cloud({{the_poster(), cv::Mat(), 1.0, 0.0}}, sift);
    vision::apply_budget(cloud, 60 * vision::block_size(vision::Method::kSift));
    std::vector<std::vector<std::uint8_t>> out;
    for (auto& b : vision::cloud_to_blocks(cloud)) out.push_back(std::move(b.data));
    return out;
  }();
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(std::min(n, all.size()))};
}

ScriptedMote silent(std::uint16_t id, std::string name, Point2D at) {
  // Answers HELLO claiming five blocks, then streams none of them.
  return ScriptedMote{id, std::move(name), at, {}, false, 5};
}

// The robot's world and its mission.
struct World {
  // `origin`: the host's clock when the robot boots (a real robot's clock is not zero then).
  World(MissionConfig config, std::vector<ScriptedMote> motes, FakeCamera::Scene scene,
        FakeCamera::Config camera_config = {}, Time origin = Time::zero()) {
    timer.advance_to(origin);
    FakeBase::Config b;
    b.start = config.explore.start;
    base = std::make_unique<FakeBase>(timer, b);
    air = std::make_unique<FakeAir>(timer, *base);
    for (auto& m : motes) {
      positions[m.id] = m.at;
      air->add(std::move(m));
    }
    if (camera_config.intrinsics.width == 0) camera_config.intrinsics = intrinsics();
    camera = std::make_unique<FakeCamera>(timer, *base, camera_config, std::move(scene));
    mission = std::make_unique<Mission>(std::move(config), *base, *base, *air, timer, *camera, common::Rng(7));
    heard = std::make_unique<Recorder>(*mission);
  }

  // Starts the mission and, once every mote has been heard, tells SLAM where each is (a sharp camera fix from
  // the true pose): the map then holds every mote at its true place.
  void start_with_known_motes() {
    mission->start();
    timer.advance(Time::ms(100));
    const Pose2D p = base->pose();
    for (const auto& [id, at] : positions) {
      slam::CameraFix fix;
      fix.time = timer.now();
      fix.mote_id = id;
      fix.range_m = std::hypot(at.x - p.x, at.y - p.y);
      fix.bearing_rad = common::wrap_angle(std::atan2(at.y - p.y, at.x - p.x) - p.theta);
      fix.sigma_range_m = 0.02;
      fix.sigma_bearing_rad = 0.005;
      ASSERT_TRUE(mission->explorer().observe_camera_fix(fix)) << "mote " << id << " not heard yet";
    }
  }

  // Runs until the first event of `type` (true), or the mission is done or `limit` has passed without it.
  bool run_until(const std::string& type, Time limit = Time::s(400)) {
    const Time end = timer.now() + limit;
    while (!heard->first(type) && !mission->done() && timer.now() < end) timer.advance(Time::ms(50));
    return heard->first(type).has_value();
  }

  // Runs until the mission is done or `limit` (simulated) has passed.
  void run(Time limit = Time::s(400)) {
    const Time end = timer.now() + limit;
    while (!mission->done() && timer.now() < end) timer.advance(Time::ms(100));
  }

  FakeTimer timer;
  std::unique_ptr<FakeBase> base;
  std::unique_ptr<FakeAir> air;
  std::unique_ptr<FakeCamera> camera;
  std::unique_ptr<Mission> mission;
  std::unique_ptr<Recorder> heard;
  std::map<std::uint16_t, Point2D> positions;
};

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

double distance(const Pose2D& a, Point2D b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The first "(x, y)" of an event's detail.
Point2D point_in(const std::string& detail) {
  Point2D p{std::nan(""), std::nan("")};
  const auto open = detail.find('(');
  if (open != std::string::npos) std::sscanf(detail.c_str() + open, "(%lf, %lf)", &p.x, &p.y);
  return p;
}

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
  EXPECT_EQ(w.heard->first("complete")->detail, "0 objects labelled");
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
  EXPECT_EQ(w.heard->first("complete")->detail, "0 objects labelled");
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
  config.phase_timeout = Time::s(5);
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
  EXPECT_TRUE(w.air->sent_of<protocol::DescriptorRequest>().empty());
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

// The whole mission on one object the camera can see: its cloud arrives, the scan sights it, the robot stands
// off, refines with still frames and labels the mote near the object's true place.
TEST(Mission, ARecognisedObjectIsLabelledNearWhereItIs) {
  MissionConfig config = basic_config();
  const Point2D object{4.5, 2.5};
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, poster_scene(object, config.camera_mount));
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  for (const char* type : {"discovery_mode", "descriptors", "scan", "sighted", "approach", "labelled"})
    EXPECT_EQ(w.heard->count(type), 1) << type << "\n" << w.heard->story();
  EXPECT_EQ(w.heard->count("gave_up"), 0);
  EXPECT_EQ(w.heard->first("complete")->detail, "1 objects labelled");
  const auto labels = w.mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_EQ(labels[0].mote_id, 5);
  EXPECT_EQ(labels[0].name, "poster");
  EXPECT_TRUE(labels[0].refined);
  EXPECT_EQ(labels[0].detections, config.refine_frames);
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.25);
  // Refined at the stand-off.
  const Pose2D at_label = *w.heard->pose_at_first("labelled");
  EXPECT_NEAR(distance(at_label, object), config.standoff_m, 0.25);
  // The camera streams only while scanning and refining: no frame before the scan or after the label.
  ASSERT_GT(w.camera->frames(), 0);
  EXPECT_GT(w.camera->frame_times().front(), w.heard->first("scan")->time);
  EXPECT_LE(w.camera->frame_times().back(), w.heard->first("labelled")->time);
  EXPECT_FALSE(w.camera->streaming());
  // In open space a perfect base never stalls, so it never backs off.
  EXPECT_EQ(w.base->reversing_steps(), 0) << "first reversal at " << (w.base->reversals().empty() ? -1.0 : w.base->reversals()[0].seconds()) << "\n" << w.heard->story();
}

// With a floor plan, a stall on a leg is learned as an obstacle and counted: past max_bumps_per_leg the leg
// ends as blocked and the next viewpoint is tried, well before the phase timeout.
TEST(Mission, StallsPastMaxBumpsPerLegEndTheLegAsBlocked) {
  MissionConfig config = basic_config();
  config.floor_plan = test::room_with_door();
  config.explore.slam.bounds = {0, 0, 6, 4};
  config.viewpoints = 2;
  config.max_bumps_per_leg = 2;
  World w(config, {silent(5, "mug", {2, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto travels = w.heard->of("travel"), blocked = w.heard->of("travel_blocked");
  ASSERT_EQ(travels.size(), 2U) << w.heard->story();
  ASSERT_EQ(blocked.size(), 2U) << w.heard->story();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(blocked[i].detail, "3 bumps on the way");
    EXPECT_LT(blocked[i].time, travels[i].time + config.phase_timeout);
  }
  EXPECT_EQ(w.heard->count("bump"), 6);
  EXPECT_EQ(w.heard->count("travel_timeout"), 0);
  EXPECT_EQ(w.heard->first("gave_up")->detail, "could not reach a viewpoint");
}

// Without a floor plan there is nothing to learn a stall's obstacle into, but the stall still counts: a leg
// into an unmapped obstacle ends as blocked after max_bumps_per_leg stalls instead of pushing for the whole
// phase_timeout, which is what max_bumps_per_leg exists to prevent ("pushing on only adds drift").
TEST(Mission, WithoutAFloorPlanStallsStillCountAgainstMaxBumpsPerLeg) {
  MissionConfig config = basic_config();
  config.viewpoints = 1;
  config.max_bumps_per_leg = 2;
  World w(config, {silent(5, "mug", {5, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto blocked = w.heard->first("travel_blocked");
  ASSERT_TRUE(blocked) << w.heard->story();
  EXPECT_EQ(blocked->detail, "3 bumps on the way");
  EXPECT_EQ(w.heard->count("travel_timeout"), 0);
}

// An approach that never arrives (the base stops for good after the sighting): at the phase timeout the
// target is labelled from its scan sighting alone.
TEST(Mission, AnApproachThatNeverArrivesIsLabelledFromTheScanSighting) {
  MissionConfig config = basic_config();
  config.phase_timeout = Time::s(8);
  const Point2D object{4.5, 2.5};
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, poster_scene(object, config.camera_mount));
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("approach")) << w.heard->story();
  w.base->set_blocked([](const Pose2D&) { return true; });
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto approach = w.heard->first("approach"), timeout = w.heard->first("approach_timeout");
  ASSERT_TRUE(timeout) << w.heard->story();
  EXPECT_GT(timeout->time, approach->time + config.phase_timeout);
  EXPECT_LE(timeout->time, approach->time + config.phase_timeout + config.explore.control_period);
  const auto labelled = w.heard->first("labelled");
  ASSERT_TRUE(labelled);
  EXPECT_TRUE(contains(labelled->detail, "(scan sighting only)")) << labelled->detail;
  const auto labels = w.mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_FALSE(labels[0].refined);
  EXPECT_EQ(labels[0].detections, 1);
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.4);
}

// The object seen in the scan, then gone from the stand-off's frames: after refine_attempts frames without it
// the target is labelled from the scan sighting.
TEST(Mission, AnObjectLostAtTheStandOffIsLabelledFromItsScanSighting) {
  MissionConfig config = basic_config();
  const Point2D object{4.5, 2.5};
  auto shown = std::make_shared<bool>(true);
  FakeCamera::Scene scene = [shown, seen = poster_scene(object, config.camera_mount)](const Pose2D& p) {
    return *shown ? seen(p) : cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128));
  };
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, scene);
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("sighted")) << w.heard->story();
  *shown = false;
  const std::size_t before = w.heard->recognitions.size();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  EXPECT_EQ(w.heard->recognitions.size() - before, static_cast<std::size_t>(config.refine_attempts));
  const auto labelled = w.heard->first("labelled");
  ASSERT_TRUE(labelled) << w.heard->story();
  EXPECT_TRUE(contains(labelled->detail, "(scan sighting only)")) << labelled->detail;
  EXPECT_EQ(w.heard->count("approach_timeout"), 0);
  ASSERT_EQ(w.mission->labels().size(), 1U);
  EXPECT_FALSE(w.mission->labels()[0].refined);
}

// A target none of whose viewpoints could be reached is tried once more when nothing else is left, if retries
// are on: that failure was the way there, not the search.
TEST(Mission, AnUnreachedTargetIsTriedOnceMoreAtTheEnd) {
  MissionConfig config = basic_config();
  config.viewpoints = 1;
  config.phase_timeout = Time::s(10);
  config.retry_moved_m = 0.5;
  config.explore.discovery.transfer_idle_timeout = Time::ms(200);
  config.explore.discovery.max_request_rounds = 1;
  World w(config, {silent(5, "mug", {5, 3})}, blank_scene());
  w.start_with_known_motes();
  ASSERT_TRUE(w.run_until("explored"));
  w.base->set_blocked([](const Pose2D&) { return true; });
  ASSERT_TRUE(w.run_until("gave_up")) << w.heard->story();
  EXPECT_EQ(w.heard->first("gave_up")->detail, "could not reach a viewpoint");
  w.base->set_blocked(nullptr);
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  const auto retry = w.heard->first("retry");
  ASSERT_TRUE(retry) << w.heard->story();
  EXPECT_EQ(retry->mote_id, 5);
  EXPECT_TRUE(contains(retry->detail, "no viewpoint was reached before")) << retry->detail;
  EXPECT_EQ(w.heard->count("target_chosen"), 2);
  EXPECT_EQ(w.heard->count("discovery_mode"), 1) << "the retry got there\n" << w.heard->story();
  const auto gave_up = w.heard->of("gave_up");
  ASSERT_EQ(gave_up.size(), 2U);
  EXPECT_EQ(gave_up[1].detail, "mote silent: no descriptor arrived");
}

// Failed sweeps from two viewpoints tell SLAM where the mote is not (not_seen_radius_m): around the estimate
// the viewpoints were chosen around, once, when the target is given up.
TEST(Mission, FailedSweepsFromTwoViewpointsExcludeTheSearchedPlace) {
  MissionConfig config = basic_config();
  config.viewpoints = 2;
  config.scan_half_width_rad = 0.6;
  config.not_seen_radius_m = 1.0;
  const Point2D mug{4, 3};
  FakeCamera::Config camera;
  camera.intrinsics = intrinsics(160, 120);
  World w(config, {ScriptedMote{5, "mug", mug, poster_blocks(20)}}, blank_scene(), camera);
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  EXPECT_EQ(w.heard->count("not_seen"), 2);
  ASSERT_EQ(w.heard->count("excluded"), 1) << w.heard->story();
  ASSERT_EQ(w.heard->exclusions.size(), 1U);
  const auto& e = w.heard->exclusions[0];
  EXPECT_EQ(e.mote_id, 5);
  EXPECT_DOUBLE_EQ(e.radius_m, 1.0);
  EXPECT_LT(std::hypot(e.x_m - mug.x, e.y_m - mug.y), 0.2);
  EXPECT_EQ(e.time, w.heard->first("gave_up")->time);
}

// With SLAM localisation and camera fusion the refined fix goes into the map, and the label is the mote's map
// estimate, now and as the map moves on.
TEST(Mission, AFusedLabelIsTheMotesMapEstimate) {
  MissionConfig config = basic_config();
  config.localisation = Localisation::kSlam;
  config.fuse_camera = true;
  const Point2D object{4.5, 2.5};
  World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}}, poster_scene(object, config.camera_mount));
  w.start_with_known_motes();
  w.run();
  ASSERT_TRUE(w.mission->done()) << w.heard->story();
  ASSERT_FALSE(w.heard->camera_fixes.empty());
  const auto& fix = w.heard->camera_fixes.back();
  EXPECT_EQ(fix.mote_id, 5);
  EXPECT_EQ(fix.time, w.heard->first("labelled")->time);
  EXPECT_NEAR(fix.range_m, config.standoff_m, 0.3);
  const auto labels = w.mission->labels();
  ASSERT_EQ(labels.size(), 1U);
  EXPECT_TRUE(labels[0].in_map);
  const auto map = w.mission->explorer().slam().mote(5);
  ASSERT_TRUE(map);
  EXPECT_DOUBLE_EQ(labels[0].position.x, map->mean.x());
  EXPECT_DOUBLE_EQ(labels[0].position.y, map->mean.y());
  EXPECT_LT(std::hypot(labels[0].position.x - object.x, labels[0].position.y - object.y), 0.25);
}

// The core has no clock of its own but the Timer port's: a mission booted at another time of the host's clock
// does the same things, at the same offsets from its start.
TEST(Mission, DoesTheSameWhateverTheClockReadsAtBoot) {
  const MissionConfig config = basic_config();
  const Point2D object{4.5, 2.5};
  const auto story = [&](Time origin) {
    World w(config, {ScriptedMote{5, "poster", object, poster_blocks()}, silent(6, "kettle", {2, 4})},
            poster_scene(object, config.camera_mount), {}, origin);
    w.start_with_known_motes();
    w.run();
    EXPECT_TRUE(w.mission->done()) << w.heard->story();
    std::vector<std::string> out;
    for (const auto& e : w.heard->events)
      out.push_back(std::to_string((e.time - origin).count_ns()) + " " + core::robot::to_string(e.type) + " " + std::to_string(e.mote_id) + " " +
                    e.detail);
    return out;
  };
  const auto at_zero = story(Time::zero());
  EXPECT_EQ(story(Time::s(86'400)), at_zero);
  EXPECT_GE(at_zero.size(), 10U);
}

}  // namespace
}  // namespace smartobj::core::robot

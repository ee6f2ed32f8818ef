#pragma once
// The world of the Mission tests on fake ports (fake_robot_ports.hpp): a perfect kinematic base, scripted motes
// and a camera whose frames each test chooses, with the scenes and clouds the tests share. Where a test needs the
// map to know where the motes are, it tells SLAM with a camera fix of each from the start (seed_map): target
// choice and viewpoints then work from true positions, whatever the particle filters would have made of a
// short route.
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

namespace smartobj::core::robot::mission_world {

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
inline MissionConfig basic_config() {
  MissionConfig c;
  c.explore.start = kStart;
  c.explore.route.waypoints = {{2, 1}};
  c.explore.slam.bounds = {-1, -1, 9, 7};
  c.method = vision::Method::kSift;
  c.explore_timeout = Time::s(60);
  c.phase_timeout = Time::s(40);
  // The mechanisms under test on their own: steered and labelled by dead reckoning (the fake world's odometry
  // is exact), no floor compass or camera fusion, no retries, exclusions or passage probes unless a test asks.
  c.localisation = Localisation::kDeadReckoning;
  c.fuse_camera = false;
  c.floor_compass = false;
  c.search_radius_m = 1.8;
  c.standoff_m = 1.3;
  c.scan_frame_spacing_rad = 0.0;
  c.viewpoints = 3;
  c.retry_moved_m = 0.0;
  c.not_seen_radius_m = 0.0;
  c.max_learned_detour_m = 0.0;
  return c;
}

inline ports::CameraIntrinsics intrinsics(int width = 640, int height = 480) {
  ports::CameraIntrinsics k;
  k.fx = k.fy = 525.0 * width / 640;
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  k.width = width;
  k.height = height;
  return k;
}

// Grey frames without a feature: nothing can ever be recognised in them. Small, so they cost nothing.
inline FakeCamera::Scene blank_scene() {
  return [](const Pose2D&) { return cv::Mat(120, 160, CV_8UC3, cv::Scalar(128, 128, 128)); };
}

// The poster's reference view: this many pixels across at 1 m.
constexpr std::uint64_t kPosterSeed = 21;
inline const cv::Mat& the_poster() {
  static const cv::Mat p = vision::testing::poster(kPosterSeed, 240);
  return p;
}

// A clutter background with the poster standing at `object` (its centre at the camera's height, facing the
// camera), drawn by a pinhole camera at the mount of a robot at the true pose: 240 px across at 1 m depth.
inline FakeCamera::Scene poster_scene(Point2D object, CameraMount2D mount) {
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
inline std::vector<std::vector<std::uint8_t>> poster_blocks(std::size_t n = 60) {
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

inline ScriptedMote silent(std::uint16_t id, std::string name, Point2D at) {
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

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

inline double distance(const Pose2D& a, Point2D b) { return std::hypot(a.x - b.x, a.y - b.y); }

// The first "(x, y)" of an event's detail.
inline Point2D point_in(const std::string& detail) {
  Point2D p{std::nan(""), std::nan("")};
  const auto open = detail.find('(');
  if (open != std::string::npos) std::sscanf(detail.c_str() + open, "(%lf, %lf)", &p.x, &p.y);
  return p;
}

}  // namespace smartobj::core::robot::mission_world

// bench_floor_compass: accuracy and cost of the floor compass (core/vision/floor_compass.hpp) on frames
// rendered from a scenario, for several settings of its cost knobs, all on the same frames.
//
// Frames: the robot stands (or drives at 0.4 m/s, straight, with its motion blur) at each route waypoint and
// at the start, facing every 15 degrees. The true heading is known, so each reading's error is its distance,
// modulo 90 degrees, from the truth. Cost is the CPU time of read_floor_compass alone (the frame's rendering
// is not counted), over all threads of the process.
#include <time.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/vision/floor_compass.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/cosim/scene_setup.hpp"
#include "sim/scenario/load_scenario.hpp"

namespace {

using smartobj::core::common::Pose2D;
using smartobj::core::common::Time;
namespace sv = smartobj::core::vision;
namespace cam = smartobj::sim::camera;

constexpr double kDeg = std::numbers::pi / 180;

double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Frame {
  cv::Mat image;
  smartobj::core::ports::CameraIntrinsics intrinsics;
  double heading_rad;  // true, at mid-exposure
  bool moving;
};

struct Variant {
  std::string name;
  sv::FloorCompassConfig params;
};

struct Tally {
  int frames = 0, readings = 0;
  double sum_err2 = 0, max_err = 0, sum_sigma = 0, sum_nees = 0, cpu = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Floor compass accuracy and cost on rendered frames, for several settings"};
  std::string scenario_path = "scenarios/office.yaml";
  int step_deg = 15;
  int repeats = 1;
  app.add_option("--scenario", scenario_path, "scenario whose floor, camera and route are used")->check(CLI::ExistingFile);
  app.add_option("--step-deg", step_deg, "heading step at each place")->check(CLI::Range(1, 180));
  app.add_option("--repeats", repeats, "times each variant reads every frame (for steadier CPU figures)")
      ->check(CLI::Range(1, 100));
  CLI11_PARSE(app, argc, argv);

  smartobj::sim::scenario::Scenario s;
  try {
    s = smartobj::sim::scenario::load_scenario(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_floor_compass: %s\n", e.what());
    return 2;
  }
  const cam::Scene scene = smartobj::sim::cosim::scene_from_scenario(s);
  const cam::CameraConfig config = smartobj::sim::cosim::camera_config(s);
  const double grid = s.mission ? s.mission->floor_grid_angle_rad : 0.0;
  const auto& mount = s.robot.camera_mount;
  const sv::FloorCamera floor_camera{mount.x_m, mount.y_m, mount.z_m, mount.yaw, mount.pitch};

  std::vector<Pose2D> places{{s.robot.start.x, s.robot.start.y, 0.0}};
  for (const auto& w : s.route.waypoints) places.push_back({w.x, w.y, 0.0});
  std::vector<Frame> frames;
  cam::SimulatedCamera camera(scene, config, 1);
  Time t = Time::s(1);
  for (const bool moving : {false, true})
    for (const auto& place : places)
      for (int h = 0; h < 360; h += step_deg) {
        const Pose2D pose{place.x, place.y, h * kDeg};
        const cam::CapturedFrame c = camera.capture(cam::constant_twist_history(pose, t, moving ? 0.4 : 0.0, 0.0), t);
        frames.push_back({c.frame.image.clone(), c.frame.intrinsics, pose.theta, moving});
        t += Time::ms(250);
      }

  // The first variant is the reference of the cpu_ratio column: the finest Hough step, 0.5 degrees, full resolution.
  std::vector<Variant> variants;
  const auto add = [&](const std::string& name, double step_deg, int downsample) {
    Variant v{name, {}};
    v.params.hough_theta_rad = step_deg * kDeg;
    v.params.downsample = downsample;
    variants.push_back(v);
  };
  const sv::FloorCompassConfig defaults;
  add("Hough step 0.5 deg", 0.5, 1);
  add("Hough step 1 deg", 1.0, 1);
  add("Hough step 1.5 deg", 1.5, 1);
  add("Hough step 2 deg", 2.0, 1);
  add("Hough step 3 deg", 3.0, 1);
  add("half res, Hough step 0.5 deg", 0.5, 2);
  add("half res, Hough step 2 deg", 2.0, 2);
  std::printf("default: Hough step %.2f deg, downsample %d\n", defaults.hough_theta_rad / kDeg, defaults.downsample);

  std::printf("%s: %zu frames (%zu places x %d headings, still and driving at 0.4 m/s), grid %.1f deg\n",
              scenario_path.c_str(), frames.size(), places.size(), 360 / step_deg, grid / kDeg);
  std::printf("variant,motion,frames,readings,rms_err_deg,max_err_deg,mean_sigma_deg,mean_nees,cpu_ms_per_frame,cpu_ratio\n");
  // Frame by frame, every variant in turn: a machine whose speed drifts affects all of them alike.
  std::vector<std::array<Tally, 2>> tallies(variants.size());
  for (const Variant& v : variants) sv::read_floor_compass(frames.front().image, frames.front().intrinsics, floor_camera, v.params);
  for (const Frame& f : frames)
    for (std::size_t vi = 0; vi < variants.size(); ++vi) {
      Tally& a = tallies[vi][f.moving ? 1 : 0];
      std::optional<sv::CompassReading> r;
      const double c0 = cpu_ms();
      for (int i = 0; i < repeats; ++i) r = sv::read_floor_compass(f.image, f.intrinsics, floor_camera, variants[vi].params);
      a.cpu += (cpu_ms() - c0) / repeats;
      ++a.frames;
      if (!r) continue;
      const double err = sv::wrap_quarter_turn(grid - r->grid_in_robot_rad - f.heading_rad);
      ++a.readings;
      a.sum_err2 += err * err;
      a.max_err = std::max(a.max_err, std::abs(err));
      a.sum_sigma += r->sigma_rad;
      a.sum_nees += (err / r->sigma_rad) * (err / r->sigma_rad);
    }
  for (std::size_t vi = 0; vi < variants.size(); ++vi)
    for (int m = 0; m < 2; ++m) {
      const Tally& a = tallies[vi][m];
      const double n = std::max(1, a.readings);
      const double per_frame = a.cpu / std::max(1, a.frames);
      const double baseline = tallies[0][m].cpu / std::max(1, tallies[0][m].frames);
      std::printf("%s,%s,%d,%d,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f\n", variants[vi].name.c_str(), m ? "driving" : "still",
                  a.frames, a.readings, std::sqrt(a.sum_err2 / n) / kDeg, a.max_err / kDeg, a.sum_sigma / n / kDeg,
                  a.sum_nees / n, per_frame, per_frame / baseline);
    }
  return 0;
}

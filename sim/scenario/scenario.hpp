#pragma once
// The typed scenario: what a run *is* (MuJoCo's model, as opposed to a run's state). Built only by
// load_scenario() after full validation; every number here is in SI units, angles in radians.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/robot/discovery.hpp"
#include "core/robot/localisation.hpp"
#include "core/robot/mission_config.hpp"
#include "core/robot/waypoint_follower.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/range_only_slam.hpp"
#include "core/vision/features.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"
#include "sim/radio/radio_config.hpp"
#include "sim/scenario/event_selection.hpp"
#include "sim/scenario/fault_schedule.hpp"
#include "sim/scenario/scenario_warning.hpp"
#include "sim/scenario/source_location.hpp"

namespace smartobj::sim::scenario {

using core::common::Point2D;
using core::common::Pose2D;

struct Bounds {
  Point2D min{0.0, 0.0};
  Point2D max{10.0, 8.0};
};

// A wall is a polyline (or a closed polygon) of straight segments with a thickness, a height for the
// camera and a material for the radio.
struct Wall {
  std::vector<Point2D> points;
  bool closed = false;
  std::string material = "drywall";
  double thickness_m = 0.1;
  double height_m = 2.5;
  SourceLocation where;
};

// Radio attenuation of one wall crossing at 2.4 GHz, by material name.
struct Material {
  double loss_db = 4.0;
};

struct Furniture {
  std::string name;
  Pose2D pose;              // centre of the footprint
  double size_x_m = 1.0;    // along the furniture's own x axis
  double size_y_m = 0.6;
  double height_m = 0.75;
  std::string texture = "wood";  // a built-in texture name, or empty when texture_file is set
  std::string texture_file;      // absolute path, resolved against the scenario's folder
  int texture_variant = 0;       // the built-in texture's seed: another variant of the same design
  SourceLocation where;
};

enum class Shape { kBox, kCylinder };

struct SceneObject {
  std::string name;
  std::optional<std::uint16_t> mote_id;  // smart objects carry a mote; dummies do not
  Pose2D pose;
  double base_z_m = 0.0;  // height of the surface it stands on (0 = floor, else a desk or shelf)
  Shape shape = Shape::kBox;
  double size_x_m = 0.2;  // box: footprint; cylinder: diameter = size_x_m
  double size_y_m = 0.2;
  double height_m = 0.3;
  std::string texture;       // a built-in texture name, or empty when texture_file is set
  std::string texture_file;  // absolute path, resolved against the scenario's folder
  // The built-in texture's seed: another variant of the same design (different glyphs and blobs), so a
  // building can hold more distinguishable smart objects than there are designs. Only with `texture`.
  int texture_variant = 0;
  // A smart object whose manufacturer described it with another method than mission.descriptors.method
  // (the robot then extracts that method's features for this target only). Absent: the mission's method.
  std::optional<core::vision::Method> descriptor_method;
  SourceLocation where;
  bool is_smart() const { return mote_id.has_value(); }
};

struct Mount {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double yaw = 0.0, pitch = 0.0;
};

// Odometry error of a real base: systematic (each wheel's radius and the wheel base are not what the
// software believes) plus random error growing with the square root of the distance each wheel rolls.
struct OdometryError {
  double left_radius_scale = 1.0;   // true radius / nominal radius
  double right_radius_scale = 1.0;
  double wheel_base_scale = 1.0;    // true base / nominal base
  double wheel_sigma_per_sqrt_m = 0.0;  // std dev [m] of a wheel's travel after 1 m of rolling
};

struct Robot {
  Pose2D start;
  double wheel_base_m = 0.33;     // Pioneer 2 DX
  double wheel_radius_m = 0.0825;
  double body_length_m = 0.44;
  double body_width_m = 0.38;
  double mass_kg = 9.0;
  double max_wheel_speed_mps = 0.75;
  double max_wheel_accel_mps2 = 1.0;
  int encoder_ticks_per_rev = 500;
  OdometryError odometry_error;
  Mount camera_mount{0.15, 0.0, 1.0, 0.0, -0.17453292519943295};  // on a mast, 10 degrees down
  Mount mote_mount{0.0, 0.0, 0.40, 0.0, 0.0};
  SourceLocation where;  // of robot.start, for errors found later
};

// The route the robot explores by: its waypoints and how it follows them (core/robot/waypoint_follower.hpp).
struct Route : core::robot::WaypointFollowerConfig {
  // The pose the robot follows the route by (core/robot/explorer.hpp).
  core::robot::Localisation localisation = core::robot::Localisation::kSlam;
  SourceLocation where;
  std::vector<SourceLocation> waypoint_where;  // of each waypoint, for errors found later

  static constexpr const char* kDefinedIn = "sim/scenario/scenario.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    v.base(core::config::as_base<core::robot::WaypointFollowerConfig>(c));
    v.field(c.localisation, {"localisation", "", {}, "the pose the route is followed by: dead_reckoning or slam"});
  }
};

// The run directory's optional files (README.md's "A run directory").
struct Outputs {
  bool map_png = true;
  EventSelection events = EventSelection::standard();
  EventCompression events_compression = EventCompression::kNone;
  bool frames = false;  // PNG dump of camera frames
  bool video = false;   // camera.mp4 (or .avi) of every frame the mission's camera took
  // A top-down video of the map over the run (sim/cosim/map_animation.hpp).
  bool map_video = false;
  double map_video_period_s = 1.0;
  SourceLocation where;  // of run.outputs, for errors found later

  static constexpr const char* kDefinedIn = "sim/scenario/scenario.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    v.field(c.map_png, {"map_png", "", {}, "map.png: the floor plan with the paths and the map"});
    v.field(c.events, {"events", "", {}, "what events.jsonl logs (sim/output/EVENTS.md); `none`: no file"});
    v.field(c.events_compression, {"events_compression", "", {}, "gzip: the log is written as events.jsonl.gz"});
    v.field(c.frames, {"frames", "", {}, "frames/: every camera frame the mission took, as PNG"});
    v.field(c.video, {"video", "", {}, "camera.mp4 (or .avi): every camera frame the mission took"});
    v.field(c.map_video, {"map_video", "", {},
                          "map.mp4 beside map.png: the map over the run, a frame every map_video_period_s, 10 a second"});
    v.field(c.map_video_period_s, {"map_video_period_s", "s", core::config::Range::between(0.1, 3600.0),
                                   "simulated time between the map video's frames (taken at the 100 ms trajectory samples)"});
  }
};

// What run.duration_s and run.seed accept, in the file and as --duration / --seed. A seed is an integer a YAML
// file holds exactly (YAML integers are signed; 0 .. 9e15 is plenty); a duration is an int64 count of ns.
inline constexpr core::config::Range kDurationRange = core::config::Range::between(0.001, 1e7);
inline constexpr core::config::Range kSeedRange = core::config::Range::between(0, 9.0e15);

struct Run {
  // A cap: a run ends when its mission is done (or its route, without one). Not given, with a mission: long
  // enough for that mission in that building (mission_duration_s).
  double duration_s = 3600.0;
  double physics_step_s = 0.01;
  double odometry_rate_hz = 50.0;
  double controller_rate_hz = 20.0;
  std::uint64_t seed = 1;
  Outputs outputs;
};

// The `slam:` section: the robot's range-only SLAM settings (core/slam/range_only_slam.hpp) and what the
// filter is told of the building, from which the host derives the rest (sim/cosim/robot_setup.cpp).
struct Slam : core::slam::RangeOnlySlamConfig {
  // The filter knows the walls and their materials' losses (core/ranging/wall_loss_model.hpp): the building's
  // plan, as a floor plan is given to the mission's planner. False: the paper's free-space model.
  bool wall_losses = true;
  std::string calibration_file;  // distance_m,sigma_m CSV (absolute); empty = analytic from sigma_db
  SourceLocation where;

  // A building's filter expects shadowing correlated over the default channel's 2 m (radio.channel) and tracks
  // it per link; on the office, against packets assumed independent: coarse error -0.26 m over 20 paired seeds.
  Slam() {
    shadowing_decorrelation_m = 2.0;
    track_shadowing = true;
  }

  static constexpr const char* kDefinedIn = "sim/scenario/scenario.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    v.base(core::config::as_base<core::slam::RangeOnlySlamConfig>(c));
    v.field(c.wall_losses, {"wall_losses", "", {}, "the filter is told the walls and their materials' radio losses"});
    v.field(c.calibration_file, {"calibration_file", "", {}, "distance_m,sigma_m CSV of the range sigma, relative to the scenario; absent: analytic from sigma_db"});
  }
};

// How each smart object's manufacturer built the descriptor cloud stored in its mote (PAPER.md 4.2).
struct DescriptorConfig {
  core::vision::Method method = core::vision::Method::kMobif;
  std::vector<double> distances_m{1.0, 1.4, 2.0};
  double step_rad = 0.5235987755982988;  // 30 degrees between reference views
  std::size_t budget_bytes = 96 * 1024;  // of a 1 MB flash: the transfer time, not the flash, is the limit

  static constexpr const char* kDefinedIn = "sim/scenario/scenario.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    using core::config::Range;
    v.field(c.method, {"method", "", {}, "descriptor method of the clouds in the motes (and of the robot's frames)"});
    v.field(c.distances_m, {"distances_m", "m", Range::between(0.3, 20), "distances of the reference views"});
    v.field(c.step_rad, {"step", "rad", Range::between(0.087, 3.1416), "angle between reference views"});
    v.field(c.budget_bytes, {"budget_bytes", "bytes", Range::between(1024, 1024 * 1024), "a cloud's size in the mote's flash"});
  }
};

// The end-to-end mission (PAPER.md section 5): present = the robot runs it after exploring. The robot's
// settings (core/robot/mission_config.hpp) plus what the host derives the rest from.
struct Mission : core::robot::MissionConfig {
  bool floor_plan = true;  // the robot is given the walls and furniture (grid A*); else bump-and-recover
  DescriptorConfig descriptors;
  SourceLocation where;

  static constexpr const char* kDefinedIn = "sim/scenario/scenario.hpp";
  template <class Self, class V>
  static void fields(Self& c, V& v) {
    v.base(core::config::as_base<core::robot::MissionConfig>(c));
    v.field(c.floor_plan, {"floor_plan", "", {}, "the robot is given the walls and furniture (grid A*); false: bump and recover"});
    v.section("descriptors", c.descriptors);
  }
};

struct Scenario {
  std::string name;
  std::string source_file;  // as given on the command line
  Bounds bounds;
  std::map<std::string, Material> materials;  // always holds at least the built-in materials
  std::vector<Wall> walls;
  std::vector<Furniture> furniture;
  std::vector<SceneObject> objects;
  camera::Lighting lighting;  // world.lighting; empty lights = ceiling lights placed over the bounds
  Robot robot;
  Route route;
  Run run;
  radio::RadioConfig radio;
  core::robot::DiscoveryConfig discovery;  // rssi_offset_dbm and payload_bytes are radio.phy's
  Slam slam;
  camera::CameraConfig camera;  // the mount is robot.camera_mount
  std::optional<Mission> mission;  // absent: the robot only explores (drives the route and maps the motes)
  std::vector<Fault> faults;       // the fault schedule (sim/scenario/fault_schedule.hpp); empty: none
  std::vector<ScenarioWarning> warnings;  // what loads but the model treats unexpectedly (check_geometry.cpp)
};

// The default cap of a run with a mission: exploring the floor (about 3 s per square metre of the bounds),
// about a minute per smart object and a 240 s margin, in whole minutes.
double mission_duration_s(const Scenario& s);

}  // namespace smartobj::sim::scenario

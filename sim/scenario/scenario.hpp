#pragma once
// The typed scenario: what a run *is* (MuJoCo's model, as opposed to a run's state). Built only by
// load_scenario() after full validation; every number here is in SI units, angles in radians.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/robot/localisation.hpp"
#include "core/slam/measurement_model.hpp"
#include "core/slam/range_only_slam.hpp"
#include "core/vision/features.hpp"
#include "sim/camera/camera_config.hpp"
#include "sim/camera/scene.hpp"
#include "sim/radio/radio_config.hpp"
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
  Mount camera_mount{0.15, 0.0, 0.45, 0.0, 0.0};
  Mount mote_mount{0.0, 0.0, 0.40, 0.0, 0.0};
  SourceLocation where;  // of robot.start, for errors found later
};

struct Route {
  std::vector<Point2D> waypoints;
  bool loop = false;
  double cruise_speed_mps = 0.4;
  double goal_tolerance_m = 0.15;
  // The pose the robot follows the route by (core/robot/explorer.hpp).
  core::robot::Localisation localisation = core::robot::Localisation::kDeadReckoning;
  SourceLocation where;
};

struct Outputs {
  bool map_png = true;
  bool events = true;
  bool frames = false;  // PNG dump of camera frames
  bool video = false;   // camera.mp4 (or .avi) of every frame the mission's camera took
  SourceLocation where;  // of run.outputs, for errors found later
};

struct Run {
  double duration_s = 600.0;
  double physics_step_s = 0.01;
  double odometry_rate_hz = 50.0;
  double controller_rate_hz = 20.0;
  std::uint64_t seed = 1;
  Outputs outputs;
};

// The robot's discovery and range-only SLAM settings (core/robot/discovery.hpp, core/slam): what the
// robot's software is configured with, not properties of the world.
struct Slam {
  core::slam::InitMethod init = core::slam::InitMethod::kParticleFilter;
  core::slam::MeasurementDomain domain = core::slam::MeasurementDomain::kDb;
  double sigma_db = 4.0;            // the shadowing sigma the filter assumes
  int median_window = 1;            // RSSI median pre-filter length (1 = none)
  double gate_nis = 9.0;            // Mahalanobis gate on the innovation (<= 0 disables)
  int particles = 1000;             // per initialising mote
  std::string calibration_file;     // distance_m,sigma_m CSV (absolute); empty = analytic from sigma_db
  double hello_period_s = 1.0;      // HELLO broadcast period while exploring
  // The filter knows the walls and their materials' losses (core/ranging/wall_loss_model.hpp): the
  // building's plan, as a floor plan is given to the mission's planner. False: the paper's free-space model.
  bool wall_losses = false;
  // Shadowing decorrelation distance the filter assumes (RangeOnlySlamConfig::shadowing_decorrelation_m);
  // 0: packets independent (the paper).
  double shadowing_decorrelation_m = 0.0;
  // Track each mote's shadowing as a state, with independent_noise_db of per-packet noise on top
  // (RangeOnlySlamConfig::track_shadowing). False: packets' variances inflated by their correlation.
  bool track_shadowing = false;
  double independent_noise_db = 2.0;
  // A particle filter does not converge while another place explains the packets within this
  // log-likelihood margin (RingParticleFilterConfig::ambiguity_margin); 0: the paper's cluster test alone.
  double ambiguity_margin = 3.0;
  // A mote whose innovations stay biased leaves the EKF and is initialised again
  // (RangeOnlySlamConfig::reinitialisation). False: once joined, a mote stays (the paper).
  bool reinitialise = true;
  // With reinitialise: a mote is initialised again too when its packets, all of them, are explained better
  // by a place away from its estimate than by any near it, by more than this log-likelihood margin
  // (RangeOnlySlamConfig::rival_margin); 0: that test off.
  double rival_margin = 6.0;
  // A mote still initialising is reported and targeted at its likelihood grid's posterior mode, not its
  // particles' dominant cluster (RangeOnlySlamConfig::pending_estimate_from_grid). False: the cloud's.
  bool pending_from_grid = true;
  // Prior sigmas of the odometry bias states the filter estimates (core/slam/odometry_bias.hpp): the
  // heading drift per metre driven (b, rad/m) and the turn scale error (s). 0: not estimated (the paper).
  double curvature_bias_sigma_rad_per_m = 0.0;
  double turn_scale_bias_sigma = 0.0;
  SourceLocation where;
};

// How each smart object's manufacturer built the descriptor cloud stored in its mote (PAPER.md 4.2).
struct DescriptorSettings {
  core::vision::Method method = core::vision::Method::kMobif;
  std::vector<double> distances_m{1.0, 3.0, 5.0};
  double step_rad = 0.5235987755982988;  // 30 degrees between reference views
  std::size_t budget_bytes = 32 * 1024;  // of a 1 MB flash: the transfer time, not the flash, is the limit
};

// The end-to-end mission (PAPER.md section 5): present = the robot runs it after exploring.
struct Mission {
  std::vector<std::string> targets;  // wanted object names; empty = every smart object discovered
  bool floor_plan = true;            // the robot is given the walls and furniture (grid A*); else bump-and-recover
  double explore_timeout_s = 400.0;
  double search_radius_m = 1.8;      // where to stand, from the mote's radio estimate, to scan
  double standoff_m = 1.3;           // final distance to the recognised object
  double scan_turn_rate_rad_s = 0.6981317007977318;  // 40 deg/s
  double scan_half_width_rad = 1.9198621771937625;   // sweep +-110 degrees around the radio estimate
  double scan_frame_spacing_rad = 0.0;  // a scan frame within this of a heading already described is not; 0 = all
  int viewpoints = 3;                // scan positions tried per target before giving up
  double retry_moved_m = 0.0;        // search a failed target once more if its estimate moved this far; 0 = never
  double not_seen_radius_m = 0.0;    // after a failed search, the mote is not this near where it looked; 0 = off
  double max_learned_detour_m = 0.0; // a stall's obstacle that would lengthen the path more than this is not learned; 0 = always
  double phase_timeout_s = 90.0;     // travel, transfer, scan and approach each
  double sleep_s = 15.0;             // SLEEP sent to the other motes in Discovery Mode (covers the transfer)
  int refine_frames = 3;             // still frames averaged for the refined position
  // The pose the mission steers by and labels from: dead reckoning (default) or the SLAM estimate.
  core::robot::Localisation localisation = core::robot::Localisation::kDeadReckoning;
  bool fuse_camera = false;          // with localisation slam: camera fixes into the SLAM map, labels from it
  // The floor compass: the heading read from the floor's grid of lines (core/vision/floor_compass.hpp), which
  // runs at floor_grid_angle_rad in the map frame (0: along the x axis, as the simulated tiles do).
  bool floor_compass = false;
  double floor_grid_angle_rad = 0.0;
  double compass_period_s = 1.0;     // a compass frame this often outside scanning and refining (each is rendered)
  DescriptorSettings descriptors;
  SourceLocation where;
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
  Slam slam;
  camera::CameraConfig camera;  // the mount is robot.camera_mount
  std::optional<Mission> mission;  // absent: the robot only explores (drives the route and maps the motes)
};

}  // namespace smartobj::sim::scenario

// The resolved scenario written to a run directory: deterministic text that loads back to the same
// structs, field by field (exact doubles, not "near").
#include "sim/scenario/write_scenario.hpp"

#include <gtest/gtest.h>

#include <map>

#include "core/common/config_text.hpp"

#include <string>

#include "sim/scenario/load_scenario.hpp"

namespace smartobj::sim::scenario {
namespace {

// Every setting of a field list, compared as its exact text (core/common/config_text.hpp).
template <class C>
void expect_same_fields(const C& a, const C& b, const std::string& prefix) {
  std::map<std::string, std::string> first;
  core::config::for_each_field(a, [&](const std::string& k, const auto& v, const core::config::Field&, const char*) {
    first[k] = core::config::to_text(v);
  });
  core::config::for_each_field(b, [&](const std::string& k, const auto& v, const core::config::Field&, const char*) {
    EXPECT_EQ(first[k], core::config::to_text(v)) << prefix << k;
  });
}

void expect_same_point(const Point2D& a, const Point2D& b, const std::string& what) {
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
}
void expect_same_pose(const Pose2D& a, const Pose2D& b, const std::string& what) {
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.theta, b.theta) << what;
}
void expect_same_mount(const Mount& a, const Mount& b, const std::string& what) {
  EXPECT_EQ(a.x_m, b.x_m) << what;
  EXPECT_EQ(a.y_m, b.y_m) << what;
  EXPECT_EQ(a.z_m, b.z_m) << what;
  EXPECT_EQ(a.yaw, b.yaw) << what;
  EXPECT_EQ(a.pitch, b.pitch) << what;
}

// Every field but source_file and the SourceLocations, which say where the text was, not what it means.
void expect_same(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  expect_same_point(a.bounds.min, b.bounds.min, "bounds.min");
  expect_same_point(a.bounds.max, b.bounds.max, "bounds.max");
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (const auto& [name, m] : a.materials) {
    ASSERT_TRUE(b.materials.count(name)) << name;
    EXPECT_EQ(m.loss_db, b.materials.at(name).loss_db) << name;
  }
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    const Wall &x = a.walls[i], &y = b.walls[i];
    const std::string what = "walls[" + std::to_string(i) + "]";
    ASSERT_EQ(x.points.size(), y.points.size()) << what;
    for (std::size_t k = 0; k < x.points.size(); ++k) expect_same_point(x.points[k], y.points[k], what);
    EXPECT_EQ(x.closed, y.closed) << what;
    EXPECT_EQ(x.material, y.material) << what;
    EXPECT_EQ(x.thickness_m, y.thickness_m) << what;
    EXPECT_EQ(x.height_m, y.height_m) << what;
  }
  ASSERT_EQ(a.furniture.size(), b.furniture.size());
  for (std::size_t i = 0; i < a.furniture.size(); ++i) {
    const Furniture &x = a.furniture[i], &y = b.furniture[i];
    const std::string what = "furniture[" + std::to_string(i) + "]";
    EXPECT_EQ(x.name, y.name) << what;
    expect_same_pose(x.pose, y.pose, what);
    EXPECT_EQ(x.size_x_m, y.size_x_m) << what;
    EXPECT_EQ(x.size_y_m, y.size_y_m) << what;
    EXPECT_EQ(x.height_m, y.height_m) << what;
    EXPECT_EQ(x.texture, y.texture) << what;
    EXPECT_EQ(x.texture_variant, y.texture_variant) << what;
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject &x = a.objects[i], &y = b.objects[i];
    const std::string what = "objects[" + std::to_string(i) + "]";
    EXPECT_EQ(x.name, y.name) << what;
    EXPECT_EQ(x.mote_id, y.mote_id) << what;
    expect_same_pose(x.pose, y.pose, what);
    EXPECT_EQ(x.base_z_m, y.base_z_m) << what;
    EXPECT_EQ(x.shape, y.shape) << what;
    EXPECT_EQ(x.size_x_m, y.size_x_m) << what;
    EXPECT_EQ(x.size_y_m, y.size_y_m) << what;
    EXPECT_EQ(x.height_m, y.height_m) << what;
    EXPECT_EQ(x.texture, y.texture) << what;
    EXPECT_EQ(x.texture_file, y.texture_file) << what;
    EXPECT_EQ(x.texture_variant, y.texture_variant) << what;
    EXPECT_EQ(x.descriptor_method, y.descriptor_method) << what;
  }
  const Robot &r = a.robot, &q = b.robot;
  expect_same_pose(r.start, q.start, "robot.start");
  EXPECT_EQ(r.wheel_base_m, q.wheel_base_m);
  EXPECT_EQ(r.wheel_radius_m, q.wheel_radius_m);
  EXPECT_EQ(r.body_length_m, q.body_length_m);
  EXPECT_EQ(r.body_width_m, q.body_width_m);
  EXPECT_EQ(r.mass_kg, q.mass_kg);
  EXPECT_EQ(r.max_wheel_speed_mps, q.max_wheel_speed_mps);
  EXPECT_EQ(r.max_wheel_accel_mps2, q.max_wheel_accel_mps2);
  EXPECT_EQ(r.encoder_ticks_per_rev, q.encoder_ticks_per_rev);
  EXPECT_EQ(r.odometry_error.left_radius_scale, q.odometry_error.left_radius_scale);
  EXPECT_EQ(r.odometry_error.right_radius_scale, q.odometry_error.right_radius_scale);
  EXPECT_EQ(r.odometry_error.wheel_base_scale, q.odometry_error.wheel_base_scale);
  EXPECT_EQ(r.odometry_error.wheel_sigma_per_sqrt_m, q.odometry_error.wheel_sigma_per_sqrt_m);
  expect_same_mount(r.camera_mount, q.camera_mount, "camera_mount");
  expect_same_mount(r.mote_mount, q.mote_mount, "mote_mount");
  ASSERT_EQ(a.route.waypoints.size(), b.route.waypoints.size());
  for (std::size_t i = 0; i < a.route.waypoints.size(); ++i)
    expect_same_point(a.route.waypoints[i], b.route.waypoints[i], "route.waypoints");
  expect_same_fields(a.route, b.route, "route.");
  expect_same_fields(a.slam, b.slam, "slam.");
  expect_same_fields(a.discovery, b.discovery, "discovery.");
  EXPECT_EQ(a.run.duration_s, b.run.duration_s);
  EXPECT_EQ(a.run.physics_step_s, b.run.physics_step_s);
  EXPECT_EQ(a.run.odometry_rate_hz, b.run.odometry_rate_hz);
  EXPECT_EQ(a.run.controller_rate_hz, b.run.controller_rate_hz);
  EXPECT_EQ(a.run.seed, b.run.seed);
  EXPECT_EQ(a.run.outputs.map_png, b.run.outputs.map_png);
  EXPECT_EQ(a.run.outputs.events, b.run.outputs.events);
  EXPECT_EQ(a.run.outputs.frames, b.run.outputs.frames);
  EXPECT_EQ(a.run.outputs.video, b.run.outputs.video);
  expect_same_fields(a.run.outputs, b.run.outputs, "run.outputs.");
  const radio::RadioConfig &x = a.radio, &y = b.radio;
  EXPECT_EQ(x.channel.reference_power_dbm, y.channel.reference_power_dbm);
  EXPECT_EQ(x.channel.reference_distance_m, y.channel.reference_distance_m);
  EXPECT_EQ(x.channel.path_loss_exponent, y.channel.path_loss_exponent);
  EXPECT_EQ(x.channel.min_distance_m, y.channel.min_distance_m);
  EXPECT_EQ(x.channel.shadowing_sigma_db, y.channel.shadowing_sigma_db);
  EXPECT_EQ(x.channel.decorrelation_distance_m, y.channel.decorrelation_distance_m);
  EXPECT_EQ(x.channel.fading_enabled, y.channel.fading_enabled);
  EXPECT_EQ(x.channel.fading_rayleigh, y.channel.fading_rayleigh);
  EXPECT_EQ(x.channel.fading_k_db, y.channel.fading_k_db);
  EXPECT_EQ(x.channel.device_gain_sigma_db, y.channel.device_gain_sigma_db);
  EXPECT_EQ(x.ranging.enabled, y.ranging.enabled);
  EXPECT_EQ(x.ranging.sigma_m, y.ranging.sigma_m);
  EXPECT_EQ(x.ranging.sigma_per_m, y.ranging.sigma_per_m);
  EXPECT_EQ(x.ranging.outlier_probability, y.ranging.outlier_probability);
  EXPECT_EQ(x.ranging.outlier_max_m, y.ranging.outlier_max_m);
  EXPECT_EQ(x.ranging.scale, y.ranging.scale);
  EXPECT_EQ(x.ranging.scale_sigma, y.ranging.scale_sigma);
  EXPECT_EQ(x.ranging.bias_m, y.ranging.bias_m);
  EXPECT_EQ(x.ranging.bias_sigma_m, y.ranging.bias_sigma_m);
  EXPECT_EQ(x.ranging.min_range_m, y.ranging.min_range_m);
  EXPECT_EQ(x.phy.noise_floor_dbm, y.phy.noise_floor_dbm);
  EXPECT_EQ(x.phy.sensitivity_dbm, y.phy.sensitivity_dbm);
  EXPECT_EQ(x.phy.cca_threshold_dbm, y.phy.cca_threshold_dbm);
  EXPECT_EQ(x.phy.tx_power_dbm, y.phy.tx_power_dbm);
  EXPECT_EQ(x.phy.rssi_offset_dbm, y.phy.rssi_offset_dbm);
  EXPECT_EQ(x.phy.rssi_register_min, y.phy.rssi_register_min);
  EXPECT_EQ(x.phy.rssi_register_max, y.phy.rssi_register_max);
  EXPECT_EQ(x.phy.payload_bytes, y.phy.payload_bytes);
  EXPECT_EQ(x.mac.min_be, y.mac.min_be);
  EXPECT_EQ(x.mac.max_be, y.mac.max_be);
  EXPECT_EQ(x.mac.max_csma_backoffs, y.mac.max_csma_backoffs);
  EXPECT_EQ(x.mac.tx_queue_capacity, y.mac.tx_queue_capacity);
  EXPECT_EQ(x.energy.supply_v, y.energy.supply_v);
  EXPECT_EQ(x.energy.rx_ma, y.energy.rx_ma);
  EXPECT_EQ(x.energy.idle_ma, y.energy.idle_ma);
  EXPECT_EQ(x.energy.sleep_ma, y.energy.sleep_ma);
  const camera::CameraConfig &c = a.camera, &d = b.camera;
  EXPECT_EQ(c.width, d.width);
  EXPECT_EQ(c.height, d.height);
  EXPECT_EQ(c.hfov_deg, d.hfov_deg);
  EXPECT_EQ(c.k1, d.k1);
  EXPECT_EQ(c.k2, d.k2);
  EXPECT_EQ(c.frame_rate_hz, d.frame_rate_hz);
  EXPECT_EQ(c.exposure.mode, d.exposure.mode);
  EXPECT_EQ(c.exposure.fixed_exposure_ms, d.exposure.fixed_exposure_ms);
  EXPECT_EQ(c.exposure.fixed_gain, d.exposure.fixed_gain);
  EXPECT_EQ(c.exposure.max_exposure_ms, d.exposure.max_exposure_ms);
  EXPECT_EQ(c.exposure.max_gain, d.exposure.max_gain);
  EXPECT_EQ(c.sensor.full_well_e, d.sensor.full_well_e);
  EXPECT_EQ(c.sensor.read_noise_e, d.sensor.read_noise_e);
  EXPECT_EQ(c.sensor.gamma, d.sensor.gamma);
  EXPECT_EQ(c.sensor.noise, d.sensor.noise);
  EXPECT_EQ(c.blur.max_subframes, d.blur.max_subframes);
  EXPECT_EQ(c.blur.max_px_per_subframe, d.blur.max_px_per_subframe);
  ASSERT_EQ(a.mission.has_value(), b.mission.has_value());
  if (!a.mission) return;
  expect_same_fields(*a.mission, *b.mission, "mission.");
}

// load -> write -> load -> write: the two texts are identical and the structs match.
void check_round_trip(const std::string& path) {
  SCOPED_TRACE(path);
  const Scenario first = load_scenario(path);
  const WriteInfo info{"smartobj 0.1.0", first.run.seed};
  const std::string text = write_scenario_yaml(first, info);
  const Scenario second = load_scenario_from_string(text, "run/scenario.yaml");
  EXPECT_EQ(write_scenario_yaml(second, info), text);
  expect_same(first, second);
}

TEST(WriteScenario, OfficeRoundTripsExactly) { check_round_trip("scenarios/office.yaml"); }
TEST(WriteScenario, MinimalRoundTripsExactly) { check_round_trip("tests/sim/scenario/valid/minimal.yaml"); }
TEST(WriteScenario, TexturedRoundTripsExactly) { check_round_trip("tests/sim/scenario/valid/textured.yaml"); }
TEST(WriteScenario, MissionAndCameraRoundTripExactly) { check_round_trip("tests/sim/scenario/valid/mission.yaml"); }
// A generator: section is written out as the building it expanded to: the resolved file needs no generator.
TEST(WriteScenario, GeneratedBuildingRoundTripsExactly) { check_round_trip("scenarios/generated.yaml"); }

TEST(WriteScenario, IsDeterministicAndCarriesProvenanceInAComment) {
  const Scenario s = load_scenario("scenarios/office.yaml");
  const std::string a = write_scenario_yaml(s, {"smartobj 0.1.0", 77});
  EXPECT_EQ(a, write_scenario_yaml(load_scenario("scenarios/office.yaml"), {"smartobj 0.1.0", 77}));
  EXPECT_EQ(a.rfind("# Resolved scenario", 0), 0u);
  EXPECT_NE(a.find("\n# program: smartobj 0.1.0\n"), std::string::npos);
  EXPECT_NE(a.find("\n# seed: 77\n"), std::string::npos);
  EXPECT_EQ(a.find("provenance"), std::string::npos);  // no extra key: the file is a plain scenario
  // The seed the run used wins over the file's, so running the written file reproduces the run.
  EXPECT_EQ(load_scenario_from_string(a, "run/scenario.yaml").run.seed, 77u);
  EXPECT_NE(a, write_scenario_yaml(s, {"smartobj 0.1.0", 78}));
  EXPECT_NE(a, write_scenario_yaml(s, {"smartobj 0.2.0", 77}));
}

TEST(WriteScenario, WritesDefaultsAndRadians) {
  const std::string text =
      write_scenario_yaml(load_scenario("tests/sim/scenario/valid/minimal.yaml"), {"smartobj test", 1});
  // Defaults are spelled out, not left implicit.
  EXPECT_NE(text.find("wheel_base_m: 0.33\n"), std::string::npos) << text;
  EXPECT_NE(text.find("physics_step_s: 0.01\n"), std::string::npos) << text;
  EXPECT_NE(text.find("camera_mount: {x_m: 0.15, y_m: 0, z_m: 1, yaw: 0, pitch: -0.17453292519943295}"), std::string::npos) << text;
  EXPECT_NE(text.find("\"drywall\": {loss_db: 4}"), std::string::npos) << text;
  // No route was given, so none is written (the loader wants at least one waypoint in a route).
  EXPECT_EQ(text.find("route:"), std::string::npos) << text;

  // Poses and mounts are written in radians, whatever the input used; the camera's field of view is
  // the one key whose unit is degrees by name (hfov_deg), so it is the only "_deg" allowed.
  const auto degree_keys = [](const std::string& text) {
    std::size_t count = 0;
    for (auto at = text.find("_deg"); at != std::string::npos; at = text.find("_deg", at + 1))
      count += text.compare(at - 4, 8, "hfov_deg") != 0;
    return count;
  };
  const std::string office =
      write_scenario_yaml(load_scenario("scenarios/office.yaml"), {"smartobj test", 1});
  EXPECT_EQ(degree_keys(office), 0u);
  const std::string textured =
      write_scenario_yaml(load_scenario("tests/sim/scenario/valid/textured.yaml"), {"smartobj test", 1});
  EXPECT_EQ(degree_keys(textured), 0u);
  EXPECT_NE(textured.find("start: {x: -3, y: -3, theta: -0.7853981633974483}"), std::string::npos) << textured;
}

TEST(WriteScenario, DoublesUseTheShortestExactForm) {
  const Scenario s = load_scenario("tests/sim/scenario/valid/textured.yaml");
  const std::string text = write_scenario_yaml(s, {"smartobj test", s.run.seed});
  EXPECT_NE(text.find("cruise_speed_mps: 0.30000000000000004\n"), std::string::npos) << text;
  EXPECT_NE(text.find("duration_s: 12.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("diameter_m: 0.066,"), std::string::npos) << text;
}

TEST(WriteScenario, QuotesNamesThatWouldReadAsOtherTypes) {
  Scenario s = load_scenario("tests/sim/scenario/valid/minimal.yaml");
  s.name = "null";
  SceneObject o;
  o.name = "true";
  o.pose = {2.0, 2.0, 0.0};
  o.texture = "1e3";
  s.objects.push_back(o);
  const Scenario back = load_scenario_from_string(write_scenario_yaml(s, {"t", 1}), "run/scenario.yaml");
  EXPECT_EQ(back.name, "null");
  ASSERT_EQ(back.objects.size(), 1u);
  EXPECT_EQ(back.objects[0].name, "true");
  EXPECT_EQ(back.objects[0].texture, "1e3");
}

}  // namespace
}  // namespace smartobj::sim::scenario

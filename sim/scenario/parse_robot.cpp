#include "sim/scenario/parse_helpers.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

Mount parse_mount(const YAML::Node& node, const std::string& what, const ParseContext& ctx, Mount m) {
  MapReader map(node, what, ctx.file);
  m.x_m = map.number("x_m", m.x_m, Range::between(-2.0, 2.0));
  m.y_m = map.number("y_m", m.y_m, Range::between(-2.0, 2.0));
  m.z_m = map.number("z_m", m.z_m, Range::between(0.0, 3.0));
  m.yaw = read_angle(map, "yaw", m.yaw);
  m.pitch = read_angle(map, "pitch", m.pitch);
  map.finish();
  return m;
}

}  // namespace

void parse_robot(const YAML::Node& node, const ParseContext& ctx, Robot& r) {
  MapReader map(node, "robot", ctx.file);
  r.where = location_of(map.required_child("start"), ctx.file);
  r.start = parse_pose(map.child("start"), "robot.start", ctx.file);
  r.wheel_base_m = map.number("wheel_base_m", r.wheel_base_m, Range{0.05, 2.0});
  r.wheel_radius_m = map.number("wheel_radius_m", r.wheel_radius_m, Range{0.01, 0.5});
  r.body_length_m = map.number("body_length_m", r.body_length_m, Range{0.05, 2.0});
  r.body_width_m = map.number("body_width_m", r.body_width_m, Range{0.05, 2.0});
  r.mass_kg = map.number("mass_kg", r.mass_kg, Range{0.1, 500.0});
  r.max_wheel_speed_mps = map.number("max_wheel_speed_mps", r.max_wheel_speed_mps, Range{0.01, 5.0});
  r.max_wheel_accel_mps2 = map.number("max_wheel_accel_mps2", r.max_wheel_accel_mps2, Range{0.01, 20.0});
  r.encoder_ticks_per_rev =
      static_cast<int>(map.integer("encoder_ticks_per_rev", r.encoder_ticks_per_rev, Range{1, 1'000'000}));
  if (const YAML::Node e = map.child("odometry_error")) {
    MapReader err(e, "robot.odometry_error", ctx.file);
    OdometryError& o = r.odometry_error;
    o.left_radius_scale = err.number("left_radius_scale", o.left_radius_scale, Range{0.8, 1.2});
    o.right_radius_scale = err.number("right_radius_scale", o.right_radius_scale, Range{0.8, 1.2});
    o.wheel_base_scale = err.number("wheel_base_scale", o.wheel_base_scale, Range{0.8, 1.2});
    o.wheel_sigma_per_sqrt_m = err.number("wheel_sigma_per_sqrt_m", o.wheel_sigma_per_sqrt_m, Range{0.0, 0.5});
    err.finish();
  }
  if (const YAML::Node m = map.child("camera_mount")) r.camera_mount = parse_mount(m, "robot.camera_mount", ctx, r.camera_mount);
  if (const YAML::Node m = map.child("mote_mount")) r.mote_mount = parse_mount(m, "robot.mote_mount", ctx, r.mote_mount);
  map.finish();
  if (r.wheel_base_m > r.body_width_m + 0.1)
    throw ScenarioError(map.location_of("wheel_base_m"), "robot.wheel_base_m: the wheels (" +
                                                             std::to_string(r.wheel_base_m) +
                                                             " m apart) must fit the body width");
}

}  // namespace smartobj::sim::scenario

#include "sim/cosim/mission_setup.hpp"

#include <cmath>
#include <numbers>

#include "sim/cosim/robot_setup.hpp"

namespace smartobj::sim::cosim {

core::robot::FloorPlan floor_plan(const scenario::Scenario& s) {
  core::robot::FloorPlan plan;
  plan.min = s.bounds.min;
  plan.max = s.bounds.max;
  for (const auto& w : s.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      plan.walls.push_back({w.points[k], w.points[(k + 1) % w.points.size()], w.thickness_m});
  }
  for (const auto& f : s.furniture) plan.boxes.push_back({f.pose, f.size_x_m, f.size_y_m});
  return plan;
}

core::robot::MissionConfig mission_config(const scenario::Scenario& s) {
  const scenario::Mission& m = *s.mission;
  core::robot::MissionConfig c;
  c.explore = explorer_config(s);
  c.targets = m.targets;
  if (m.floor_plan) c.floor_plan = floor_plan(s);
  // The planner keeps the body's half diagonal plus a margin for dead-reckoning drift off the walls.
  c.planner.clearance_m = std::hypot(s.robot.body_length_m, s.robot.body_width_m) / 2 + 0.03;
  c.planner.preferred_clearance_m = c.planner.clearance_m + 0.35;
  c.camera_mount = {s.robot.camera_mount.x_m, s.robot.camera_mount.y_m, s.robot.camera_mount.yaw,
                    s.robot.camera_mount.pitch, s.robot.camera_mount.z_m};
  c.explore_timeout = core::common::Time::from_seconds(m.explore_timeout_s);
  c.phase_timeout = core::common::Time::from_seconds(m.phase_timeout_s);
  c.sleep_duration = core::common::Time::from_seconds(m.sleep_s);
  c.search_radius_m = m.search_radius_m;
  c.standoff_m = m.standoff_m;
  c.scan_turn_rate_rad_s = m.scan_turn_rate_rad_s;
  c.scan_half_width_rad = m.scan_half_width_rad;
  c.scan_frame_spacing_rad = m.scan_frame_spacing_rad;
  c.viewpoints = m.viewpoints;
  c.retry_moved_m = m.retry_moved_m;
  c.not_seen_radius_m = m.not_seen_radius_m;
  c.max_learned_detour_m = m.max_learned_detour_m;
  c.refine_frames = m.refine_frames;
  c.localisation = m.localisation;
  c.fuse_camera_fixes = m.fuse_camera;
  c.floor_compass = m.floor_compass;
  c.floor_grid_angle_rad = m.floor_grid_angle_rad;
  c.compass_period = core::common::Time::from_seconds(m.compass_period_s);
  c.method = m.descriptors.method;
  return c;
}

}  // namespace smartobj::sim::cosim

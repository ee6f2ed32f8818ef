#include "sim/cosim/mission_setup.hpp"

#include <cmath>
#include <numbers>

#include "core/protocol/messages.hpp"
#include "sim/cosim/robot_setup.hpp"

namespace smartobj::sim::cosim {

core::robot::FloorPlan floor_plan(const scenario::Scenario& s) {
  core::robot::FloorPlan plan;
  plan.min = s.bounds.min;
  plan.max = s.bounds.max;
  for (const auto& w : s.walls) {
    const std::size_t n = w.closed ? w.points.size() : w.points.size() - 1;
    for (std::size_t k = 0; k < n; ++k)
      plan.walls.push_back({w.points[k], w.points[(k + 1) % w.points.size()], w.thickness_m, w.material == "glass"});
  }
  for (const auto& f : s.furniture) plan.boxes.push_back({f.pose, f.size_x_m, f.size_y_m});
  return plan;
}

core::robot::MissionConfig mission_config(const scenario::Scenario& s) {
  const scenario::Mission& m = *s.mission;
  // The robot's settings as given; what it knows of the world and of itself is derived here.
  core::robot::MissionConfig c = m;
  c.explore = explorer_config(s);
  if (m.floor_plan) c.floor_plan = floor_plan(s);
  // The planner keeps the body's half diagonal plus a margin for the pose's error off the walls.
  c.planner.clearance_m = std::hypot(s.robot.body_length_m, s.robot.body_width_m) / 2 + m.clearance_margin_m;
  c.planner.preferred_clearance_m = c.planner.clearance_m + 0.35;
  c.camera_mount = {s.robot.camera_mount.x_m, s.robot.camera_mount.y_m, s.robot.camera_mount.yaw,
                    s.robot.camera_mount.pitch, s.robot.camera_mount.z_m};
  c.method = m.descriptors.method;
  // The robot knows its targets by the names their motes reply with.
  for (std::string& t : c.targets) t = core::protocol::hello_name(t);
  return c;
}

}  // namespace smartobj::sim::cosim

#pragma once
// Scenarios built in code for the world tests (the YAML loader is tested on its own).
#include <cmath>

#include "core/ports/odometry.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::world::testing {

// A 20 m x 20 m empty room, the robot at (5, 5) facing +x, no odometry error.
inline scenario::Scenario open_floor() {
  scenario::Scenario s;
  s.name = "open floor";
  s.bounds = {{0.0, 0.0}, {20.0, 20.0}};
  s.robot.start = {5.0, 5.0, 0.0};
  return s;
}

// Runs `seconds` of physics at the scenario's step with fixed wheel commands.
inline void drive(World& w, double left, double right, double seconds, double dt = 0.01) {
  w.set_wheel_speeds(left, right);
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < steps; ++i) w.step(dt);
}

// Dead reckoning from odometry increments (midpoint heading), as the core's integrator does.
struct DeadReckoning {
  Pose2D pose;
  void add(const core::ports::OdometryIncrement& inc) {
    const double mid = pose.theta + inc.delta_theta_rad / 2.0;
    pose.x += inc.delta_distance_m * std::cos(mid);
    pose.y += inc.delta_distance_m * std::sin(mid);
    pose.theta = core::common::wrap_angle(pose.theta + inc.delta_theta_rad);
  }
};

}  // namespace smartobj::sim::world::testing

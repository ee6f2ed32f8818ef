#pragma once
// The camera's true pose in the world (sim side only, for scoring and rendering).
#include <cmath>

#include "core/common/pose2d.hpp"
#include "sim/camera/camera_config.hpp"

namespace smartobj::sim::camera {

struct CameraPose3D {
  double x = 0, y = 0, z = 0;  // optical centre, metres (z up from the floor)
  double yaw = 0;              // heading of the optical axis, radians from world x
  double pitch = 0;            // elevation of the optical axis, radians (positive up)
};

inline CameraPose3D camera_pose(const core::common::Pose2D& robot, const MountPose& mount) {
  const core::common::Point2D p = robot.transform({mount.x, mount.y});
  return {p.x, p.y, mount.height, core::common::wrap_angle(robot.theta + mount.yaw), mount.pitch};
}

}  // namespace smartobj::sim::camera

#pragma once
// A recognition in a camera frame turned into a position on the floor: the camera's place on the robot,
// the bearing of the object's centre and its estimated distance put the object in the map frame.
#include "core/common/pose2d.hpp"
#include "core/robot/mission_config.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::robot {

// Where the camera is, in the map frame, for a robot at `pose`.
inline common::Pose2D camera_pose(const common::Pose2D& pose, const CameraMount2D& mount) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * mount.x_m - s * mount.y_m, pose.y + s * mount.x_m + c * mount.y_m,
          common::wrap_angle(pose.theta + mount.yaw_rad)};
}

// The object's floor position seen from a robot at `pose`: along the bearing (positive to the left)
// at the recogniser's distance, which is measured to the object's axis.
inline common::Point2D sighted_position(const common::Pose2D& pose, const CameraMount2D& mount,
                                        const vision::Recognition& r) {
  const common::Pose2D cam = camera_pose(pose, mount);
  const double heading = cam.theta + r.bearing_rad;
  return {cam.x + r.distance_m * std::cos(heading), cam.y + r.distance_m * std::sin(heading)};
}

}  // namespace smartobj::core::robot

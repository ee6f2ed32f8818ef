#pragma once
// A recognition in a camera frame turned into a position on the floor: the camera's place and tilt on the
// robot, the pixel of the object's centre and its estimated depth put the object in the map frame.
#include <cmath>

#include "core/common/pose2d.hpp"
#include "core/robot/grid_planner.hpp"
#include "core/robot/mission_config.hpp"
#include "core/vision/recogniser.hpp"

namespace smartobj::core::robot {

// Where the camera is, in the map frame, for a robot at `pose`.
inline common::Pose2D camera_pose(const common::Pose2D& pose, const CameraMount2D& mount) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * mount.x_m - s * mount.y_m, pose.y + s * mount.x_m + c * mount.y_m,
          common::wrap_angle(pose.theta + mount.yaw_rad)};
}

// The object's floor position seen from a robot at `pose`. The recogniser measures the depth z of the
// object's centre along the optical axis; with the centre's undistorted pinhole coordinates (x, y) the
// centre is z (forward + x right + y down) in the camera, and for a camera pitched by p (negative down)
// its floor offset from the camera is z (cos p + y sin p) ahead and z x to the right. Reading the depth as
// the range along the bearing, as before, put objects 10-20 % too near once they were 20-40 degrees
// off-axis (bench_office_views --max-offset-deg 42). Without intrinsics: along the bearing at that distance.
inline common::Point2D sighted_position(const common::Pose2D& pose, const CameraMount2D& mount,
                                        const vision::Recognition& r, const ports::CameraIntrinsics& k) {
  const common::Pose2D cam = camera_pose(pose, mount);
  const cv::Point2d n = vision::normalised_from_pixel(k, r.centre.x, r.centre.y);
  if (!std::isfinite(n.x) || !std::isfinite(n.y)) {
    const double heading = cam.theta + r.bearing_rad;
    return {cam.x + r.distance_m * std::cos(heading), cam.y + r.distance_m * std::sin(heading)};
  }
  const double ahead = r.distance_m * (std::cos(mount.pitch_rad) + n.y * std::sin(mount.pitch_rad));
  const double left = -r.distance_m * n.x;
  const double c = std::cos(cam.theta), s = std::sin(cam.theta);
  return {cam.x + c * ahead - s * left, cam.y + s * ahead + c * left};
}

// The nearest horizontal distance from the camera at which the object recognised as `r`, seen from
// `distance` (horizontal, camera to object), still fits in the frame when the camera faces it: its box's top
// and bottom within the rows `margin` (a fraction of the height) inside the frame's edges, and its width at most
// `max_width` of the frame's. Why: a box on the floor seen from 1.5 m leaves the bottom of a level camera's
// frame from 0.7 m, and a look from nearer then sees less of it, not more. An estimate: the rows are taken as
// undistorted and the box as straight ahead (a box seen off-axis reads a little taller, so nearer stops sooner).
inline double nearest_framed_distance(const vision::Recognition& r, const ports::CameraIntrinsics& k,
                                      const CameraMount2D& mount, double distance, double margin,
                                      double max_width) {
  if (!(k.fy > 0 && k.height > 0 && k.width > 0 && r.box.height > 0)) return distance;
  double nearest = r.box.width * distance / (max_width * k.width);
  const double lowest = mount.pitch_rad - std::atan((k.height * (1.0 - margin) - k.cy) / k.fy);
  const double highest = mount.pitch_rad + std::atan((k.cy - k.height * margin) / k.fy);
  // Elevation above the horizontal of the box's bottom and top rows, and the height of each below or above
  // the camera, which does not change as the camera comes nearer.
  const double bottom = mount.pitch_rad - std::atan((r.box.y + r.box.height - k.cy) / k.fy);
  const double top = mount.pitch_rad - std::atan((r.box.y - k.cy) / k.fy);
  if (bottom < 0) nearest = std::max(nearest, lowest < 0 ? distance * std::tan(bottom) / std::tan(lowest) : distance);
  if (top > 0) nearest = std::max(nearest, highest > 0 ? distance * std::tan(top) / std::tan(highest) : distance);
  return nearest;
}

// A recognition the mission may act on. The geometric check can pass on a handful of scattered matches
// that agree by chance on a huge, close object (seen in the office: 5 inliers across the whole frame,
// "0.24 m away"). A real sighting is of plausible size and distance, and its inliers lie on the object.
inline bool plausible_sighting(const vision::Recognition& r, const ports::CameraIntrinsics& k) {
  if (!r.present || !(r.distance_m >= 0.3 && r.distance_m <= 6.0)) return false;
  if (k.width > 0 && r.box.width > 0.6 * k.width) return false;
  if (k.height > 0 && r.box.height > 0.9 * k.height) return false;
  const double mx = 0.25 * r.box.width, my = 0.25 * r.box.height;
  for (const auto& p : r.inlier_points)
    if (p.x < r.box.x - mx || p.x > r.box.x + r.box.width + mx || p.y < r.box.y - my || p.y > r.box.y + r.box.height + my)
      return false;
  return true;
}

// Whether the floor plan lets the camera at `camera`, on a robot at `robot`, see an object at `seen`: the
// point brought `slack` of its range nearer the camera (MissionConfig::sighting_depth_slack) lies inside the
// plan's bounds, with no opaque wall between (glass lets the camera through). A robot pose estimate off the
// free space (through a wall, outside) cannot judge that: every sighting is then allowed.
inline bool in_sight_on_plan(const GridPlanner& planner, const common::Pose2D& robot, const common::Pose2D& camera,
                             common::Point2D seen, double slack) {
  if (!planner.free({robot.x, robot.y})) return true;
  const double keep = 1.0 - slack;
  const common::Point2D nearer{camera.x + (seen.x - camera.x) * keep, camera.y + (seen.y - camera.y) * keep};
  return planner.inside(nearer) && planner.sight_clear({camera.x, camera.y}, nearer);
}

}  // namespace smartobj::core::robot

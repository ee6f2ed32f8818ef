#pragma once
// A visual compass from the building's floor grid. Office floors are laid in tiles (or boards, or carpet
// squares) along the walls, so the floor's straight lines run in two perpendicular directions fixed in the
// map frame. Their direction in the robot's frame, read from one camera frame, gives the robot's heading
// modulo 90 degrees, with no drift: range-only SLAM observes the heading only weakly, and its error grows
// with the odometry's (0.2 % wheel mismatch: about 0.35 degrees per metre driven).
//
// Method. Edges (Canny) and straight segments (probabilistic Hough) in the part of the image that shows
// the floor within `max_range_m`; each segment's end points back-projected onto the floor plane through the
// camera's known height and pitch (a pinhole model with the frame's radial distortion removed) give its
// direction on the floor. Two kinds of segment are not floor lines and are dropped: those whose floor
// direction points at the camera's foot (a vertical edge of a wall, a desk or an object projects onto such
// a radial line, and a floor line through the foot cannot be told from one), and short ones. The grid's
// direction is the length-weighted circular mean of the directions with their angles quadrupled (two
// perpendicular families, either way along a line: a period of 90 degrees), refined over the segments within
// `inlier_rad` of it. A reading needs `min_segments` such segments adding up to `min_support_m` and at least
// half of the whole length: a frame of clutter, a wall or a blurred sweep gives none.
#include <optional>

#include <opencv2/core.hpp>

#include "core/ports/camera.hpp"

namespace smartobj::core::vision {

// The camera on the robot (robot frame: x forward, y left, z up from the floor).
struct FloorCamera {
  double x_m = 0.0, y_m = 0.0, height_m = 1.0;
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;  // negative: looking down
};

struct FloorCompassConfig {
  double min_range_m = 0.5, max_range_m = 4.0;  // floor points used (from the camera's foot)
  double min_segment_m = 0.2;                   // shorter floor segments are too noisy in direction
  double radial_exclusion_rad = 0.15;           // a segment this close to radial is not used
  double inlier_rad = 0.04;                     // around the grid direction (mod 90 degrees)
  int min_segments = 5;
  double min_support_m = 1.5;                   // total inlier length on the floor
  double min_sigma_rad = 0.009;                 // floor on the stated standard deviation: 0.5 deg, the rms error
                                                // of the readings in an office run against the true heading
  // Cost knobs (bench/compass): the Hough transform's angular step, and a factor the floor part of the
  // image is shrunk by before edges are found (1 = full resolution). The segments' directions come from
  // their end points, not from the Hough bin, so a coarser step mainly changes which segments are found.
  double hough_theta_rad = 0.03490658503988659;  // 2 degrees; not positive: no reading
  int downsample = 1;
};

struct CompassReading {
  // Direction of the grid's lines in the robot frame, modulo 90 degrees, in [-pi/4, pi/4): a robot at
  // heading theta in a building whose grid runs at g sees theta = g - grid_in_robot_rad (mod 90 degrees).
  double grid_in_robot_rad = 0.0;
  double sigma_rad = 0.0;     // from the inliers' spread, at least min_sigma_rad
  int segments = 0;           // inliers
  double support_m = 0.0;     // their total length on the floor
};

// a modulo 90 degrees, in [-pi/4, pi/4).
double wrap_quarter_turn(double a);

// The floor point seen at normalised pinhole coordinates (x right, y down), in the robot frame; nothing
// when that ray does not reach the floor (at or above the horizon).
std::optional<cv::Point2d> floor_point(const FloorCamera& camera, const cv::Point2d& normalised);

std::optional<CompassReading> read_floor_compass(const cv::Mat& image, const ports::CameraIntrinsics& intrinsics,
                                                 const FloorCamera& camera, const FloorCompassConfig& params = {});

}  // namespace smartobj::core::vision

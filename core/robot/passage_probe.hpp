#pragma once
// Getting through a passage the floor plan shows open (a door, the gap between two desks) when the pose is
// off by a few decimetres across it. The robot stalls against a jamb that, by its pose, is still 0.3 m away;
// learning an obstacle there would close the passage in the plan (Mission, max_learned_detour_m). Instead
// the leg steers by the pose shifted across the passage: steering by pose + d moves the robot's true path
// by -d. The first shift moves the true path away from the side whose obstacle the plan puts nearer (what
// the front most likely touched), the next ones to the other side and farther, so that over a few stalls
// the true path sweeps across the opening.
#include "core/common/pose2d.hpp"
#include "core/robot/grid_planner.hpp"

namespace smartobj::core::robot {

class PassageProbe {
 public:
  static constexpr int kShifts = 4;  // after these, the sweep starts over

  // A stall at `at` (the pose steered by) in a passage of `plan`: the next shift.
  void on_stall(const common::Pose2D& at, const GridPlanner& plan);
  // The pose to steer by: `pose` shifted by the current shift.
  common::Pose2D steering(const common::Pose2D& pose) const {
    return {pose.x + offset_.x, pose.y + offset_.y, pose.theta};
  }
  common::Point2D offset() const { return offset_; }
  int stalls() const { return stalls_; }

 private:
  common::Point2D offset_{0, 0};
  common::Point2D across_{0, 0};  // unit vector, fixed at the first stall: the first shift's direction
  int stalls_ = 0;
};

}  // namespace smartobj::core::robot

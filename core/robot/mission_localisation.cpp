// The mission's watch on SLAM's own verdict of the robot pose (RangeOnlySlam::robot_lost): lost, then found again.
// While lost the robot wanders (mission_config.hpp, lost_wander_speed_mps): standing still would give the pose
// search nothing new (a packet heard from where the last one was is not used), and a leg planned from the wrong
// pose presses it against a wall. Its phase is held: no scan, leg or approach fails and no object is sighted
// while lost; it learns no obstacle (it does not know where it stalled, mission_travel.cpp). Once found,
// whatever was planned from the old pose is planned again.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/robot/mission.hpp"
#include "core/robot/mission_target.hpp"

namespace smartobj::core::robot {

void Mission::watch_localisation() {
  const slam::RangeOnlySlam& slam = explorer_.slam();
  const std::uint16_t id = target_ ? target_->id : 0;
  if (slam.times_lost() > times_lost_seen_) {
    times_lost_seen_ = slam.times_lost();
    const Pose2D p = pose();
    emit(Event::kRobotLost, id, "the mapped motes disagree with the pose " + xy({p.x, p.y}) + "; searching from them");
  }
  if (slam.relocalisations() > relocalisations_seen_) {
    relocalisations_seen_ = slam.relocalisations();
    const Pose2D p = pose();
    emit(Event::kRelocalised, id, "pose found at " + xy({p.x, p.y}) + ", heading " + fixed(common::rad_to_deg(p.theta), 0) +
                                      " deg; replanning from it");
    resume_from_found_pose();
  }
}

bool Mission::wandering() const {
  if (!(config_.lost_wander_speed_mps > 0.0) || !explorer_.slam().robot_lost()) return false;
  switch (phase_) {
    case MissionPhase::kTravel:
    case MissionPhase::kScan:
    case MissionPhase::kApproach:
    case MissionPhase::kRefine:
      return true;
    case MissionPhase::kExplore:   // the explorer drives its route
    case MissionPhase::kTransfer:  // radio only: the transfer goes on
    case MissionPhase::kDone:
      break;
  }
  return false;
}

// Straight on; a stall is escaped by the stall recovery (back along the path come by), then a turn on the spot
// by the odometry's heading, whose increments are right even when its origin is not.
void Mission::wander() {
  const Pose2D odometry = explorer_.driver().odometry_estimate().pose();
  if (wander_heading_) {
    const double error = common::wrap_angle(*wander_heading_ - odometry.theta);
    if (std::abs(error) > config_.scan_heading_tolerance_rad) {
      const double rate = config_.scan_turn_rate_rad_s;
      command(0, std::clamp(config_.scan_turn_gain * error, -rate, rate));
      return;
    }
    wander_heading_.reset();
  }
  const double v = config_.lost_wander_speed_mps;
  WheelSpeeds w{v, v};
  if (const auto r = recovery_.override_command(timer_.now(), odometry, w)) {
    wander_escaping_ = true;
    w = *r;
  } else if (wander_escaping_) {
    wander_escaping_ = false;
    wander_heading_ = common::wrap_angle(odometry.theta + wander_side_ * config_.lost_wander_turn_rad);
    wander_side_ = -wander_side_;
    command(0, 0);
    return;
  }
  drive_.set_wheel_speeds(w.left_mps, w.right_mps);
}

// A leg planned from the old pose leads somewhere else from the new one; a scan or a stand-off reached by it
// is not where the mission thinks: the leg to the same goal is planned again from the pose found, and a scan
// or refine goes back to its travel or approach. The target's radio estimate is the map's, which being lost
// did not move.
void Mission::resume_from_found_pose() {
  wander_heading_.reset();
  wander_escaping_ = false;
  probe_ = {};
  replan_pending_ = false;
  recovery_.cancel();
  switch (phase_) {
    case MissionPhase::kTravel:
    case MissionPhase::kScan:
      if (leg_goal_ && drive_to(*leg_goal_)) {
        set_phase(MissionPhase::kTravel);
        leg_allowance_ = last_leg_allowance_;
      } else if (!go_to_next_viewpoint()) {
        search_ended("could not reach a viewpoint");
      }
      break;
    case MissionPhase::kApproach:
    case MissionPhase::kRefine:
      if (leg_goal_ && drive_to(*leg_goal_)) {
        target_->refined.clear();
        target_->refined_relative.clear();
        set_phase(MissionPhase::kApproach);
      } else {
        // No way to the stand-off from the found pose: what was seen from the wrong one is not kept, and the
        // sighting is confirmed elsewhere or is the label at the end (end_refine), with no look from nearer.
        target_->refined.clear();
        target_->refined_relative.clear();
        target_->looked_closer = true;
        end_refine();
      }
      break;
    case MissionPhase::kExplore:   // the route is followed by the pose it steers by, now the found one
    case MissionPhase::kTransfer:  // radio only
    case MissionPhase::kDone:
      break;
  }
}

}  // namespace smartobj::core::robot

// The mission's watch on SLAM's own verdict of the robot pose (RangeOnlySlam::robot_lost): lost, then found again.
// While lost the robot goes on with what it was doing (the legs follow the odometry, whose increments are right;
// only their origin is wrong), because standing still would give the pose search nothing new: a packet heard
// from where the last one was is not used. What it does not do while lost is learn obstacles (it does not know
// where it stalled, mission_travel.cpp). Once found, whatever was planned from the old pose is planned again.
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

// A leg planned from the old pose leads somewhere else from the new one; a scan or a stand-off reached by it
// is not where the mission thinks: the leg to the same goal is planned again from the pose found, and a scan
// or refine goes back to its travel or approach. The target's radio estimate is the map's, which being lost
// did not move.
void Mission::resume_from_found_pose() {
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
        give_up("could not reach a viewpoint", true);
      }
      break;
    case MissionPhase::kApproach:
    case MissionPhase::kRefine:
      if (leg_goal_ && drive_to(*leg_goal_)) {
        target_->refined.clear();
        target_->refined_relative.clear();
        set_phase(MissionPhase::kApproach);
      } else {
        label(false);
      }
      break;
    case MissionPhase::kExplore:   // the route is followed by the pose it steers by, now the found one
    case MissionPhase::kTransfer:  // radio only
    case MissionPhase::kDone:
      break;
  }
}

}  // namespace smartobj::core::robot

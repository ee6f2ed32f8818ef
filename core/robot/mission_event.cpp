#include "core/robot/mission_event.hpp"

namespace smartobj::core::robot {

const char* to_string(MissionEventType t) {
  switch (t) {
    case MissionEventType::kExplore: return "explore";
    case MissionEventType::kExplored: return "explored";
    case MissionEventType::kTargetChosen: return "target_chosen";
    case MissionEventType::kRetry: return "retry";
    case MissionEventType::kTravel: return "travel";
    case MissionEventType::kTravelTimeout: return "travel_timeout";
    case MissionEventType::kTravelBlocked: return "travel_blocked";
    case MissionEventType::kBump: return "bump";
    case MissionEventType::kDiscoveryMode: return "discovery_mode";
    case MissionEventType::kDescriptors: return "descriptors";
    case MissionEventType::kDescriptorMethod: return "descriptor_method";
    case MissionEventType::kScan: return "scan";
    case MissionEventType::kImplausible: return "implausible";
    case MissionEventType::kNotSeen: return "not_seen";
    case MissionEventType::kCameraSilent: return "camera_silent";
    case MissionEventType::kExcluded: return "excluded";
    case MissionEventType::kSighted: return "sighted";
    case MissionEventType::kApproach: return "approach";
    case MissionEventType::kApproachTimeout: return "approach_timeout";
    case MissionEventType::kCloserLook: return "closer_look";
    case MissionEventType::kUnconfirmed: return "unconfirmed";
    case MissionEventType::kLabelled: return "labelled";
    case MissionEventType::kGaveUp: return "gave_up";
    case MissionEventType::kNotFound: return "not_found";
    case MissionEventType::kRobotLost: return "robot_lost";
    case MissionEventType::kRelocalised: return "relocalised";
    case MissionEventType::kComplete: return "complete";
  }
  return "?";
}

}  // namespace smartobj::core::robot

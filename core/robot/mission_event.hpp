#pragma once
// What the mission tells its host as it goes: one typed event per step taken or given up, with the target
// mote (0: none) and a line of detail for the event log.
#include <cstdint>
#include <string>

#include "core/common/time.hpp"

namespace smartobj::core::robot {

enum class MissionEventType {
  kExplore,           // exploration started (detail: the route's size)
  kExplored,          // exploration ended (why, motes discovered)
  kTargetChosen,
  kRetry,             // a target searched (or not reached) before is tried again
  kTravel,            // to the next viewpoint
  kTravelTimeout,
  kTravelBlocked,     // too many stalls on the way
  kBump,              // a stall: its obstacle learned, or a passage probed
  kDiscoveryMode,     // SLEEP to the others, DESCRIPTOR_REQUEST to the target
  kDescriptors,       // the transfer ended
  kDescriptorMethod,  // the target's cloud is of another method than the robot's own
  kScan,
  kImplausible,       // a recognition rejected by plausible_sighting
  kNotSeen,           // a sweep ended without the object
  kCameraSilent,      // a sweep ended without a single camera frame
  kExcluded,          // SLAM told where the mote is not
  kSighted,
  kApproach,
  kApproachTimeout,
  kCloserLook,        // the stand-off frames missed the object: it is looked at again from nearer
  kUnconfirmed,       // no still frame confirmed the sweep's sighting
  kLabelled,
  kGaveUp,
  kNotFound,          // a wanted name no mote answered to
  kRobotLost,         // SLAM declared the robot lost (many mapped motes disagree with its pose at once)
  kRelocalised,       // SLAM found the robot again from its map: the plan is made anew from the new pose
  kComplete,          // last (tests go through every type up to it)
};
// The name the event log gives it (after "mission_").
const char* to_string(MissionEventType t);

struct MissionEvent {
  common::Time time;
  MissionEventType type = MissionEventType::kExplore;
  std::uint16_t mote_id = 0;
  std::string detail;
};

}  // namespace smartobj::core::robot

#pragma once
// What became of each smart object in a mission, in one word, so a benchmark over many buildings can say why an
// object was missed: the radio (never discovered, estimate too far off), the planner (no viewpoint reached), the
// camera (not recognised although searched for), the association (another object labelled) or the clock.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/robot/mission.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

// A radio estimate this far from the object is searched for in the wrong place: its viewpoints
// (mission.search_radius_m around it) do not look at the object.
inline constexpr double kRadioOffM = 2.0;

enum class ObjectOutcome {
  kFound,            // labelled: the right object recognised and placed on it
  kMisplaced,        // the right object recognised, the label placed on another (the map drifted)
  kWrongObject,      // another object recognised and labelled as this one
  kNeverDiscovered,  // its mote never replied to a HELLO
  kRadioOff,         // given up, and the estimate searched around was more than kRadioOffM off
  kUnreachable,      // given up: no viewpoint of its estimate could be reached
  kNotRecognised,    // given up: searched from its viewpoints, not recognised
  kNoDescriptors,    // given up: its descriptors could not be had
  kTimedOut,         // discovered, but the run ended before the mission labelled it or gave it up
  kNotATarget,       // not among mission.targets: the mission was not after it
};
const char* to_string(ObjectOutcome o);
inline constexpr ObjectOutcome kAllOutcomes[] = {
    ObjectOutcome::kFound,         ObjectOutcome::kMisplaced,     ObjectOutcome::kWrongObject,
    ObjectOutcome::kNeverDiscovered, ObjectOutcome::kRadioOff,    ObjectOutcome::kUnreachable,
    ObjectOutcome::kNotRecognised, ObjectOutcome::kNoDescriptors, ObjectOutcome::kTimedOut,
    ObjectOutcome::kNotATarget};

struct ObjectFacts {
  bool targeted = true;     // mission.targets is empty or names it
  bool discovered = false;  // its mote replied
  bool labelled = false;
  bool correct = false;       // LabelVerdict::correct
  bool placed_right = false;  // LabelVerdict::placed_right
  std::optional<core::robot::GiveUp> given_up;
};
ObjectOutcome object_outcome(const scenario::SceneObject& object, const ObjectFacts& facts);

}  // namespace smartobj::sim::cosim

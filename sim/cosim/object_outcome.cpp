#include "sim/cosim/object_outcome.hpp"

#include <cmath>

namespace smartobj::sim::cosim {

const char* to_string(ObjectOutcome o) {
  switch (o) {
    case ObjectOutcome::kFound: return "found";
    case ObjectOutcome::kMisplaced: return "misplaced";
    case ObjectOutcome::kWrongObject: return "wrong_object";
    case ObjectOutcome::kNeverDiscovered: return "never_discovered";
    case ObjectOutcome::kRadioOff: return "radio_off";
    case ObjectOutcome::kUnreachable: return "unreachable";
    case ObjectOutcome::kNotRecognised: return "not_recognised";
    case ObjectOutcome::kNoDescriptors: return "no_descriptors";
    case ObjectOutcome::kTimedOut: return "timed_out";
    case ObjectOutcome::kNotATarget: return "not_a_target";
  }
  return "?";
}

ObjectOutcome object_outcome(const scenario::SceneObject& object, const ObjectFacts& facts) {
  if (facts.labelled) {
    if (!facts.correct) return ObjectOutcome::kWrongObject;
    return facts.placed_right ? ObjectOutcome::kFound : ObjectOutcome::kMisplaced;
  }
  if (!facts.targeted) return ObjectOutcome::kNotATarget;
  if (!facts.discovered) return ObjectOutcome::kNeverDiscovered;
  if (!facts.given_up) return ObjectOutcome::kTimedOut;
  const auto& g = *facts.given_up;
  if (g.kind == core::robot::GiveUpKind::kTransfer) return ObjectOutcome::kNoDescriptors;
  if (g.kind == core::robot::GiveUpKind::kCamera) return ObjectOutcome::kNotRecognised;  // looked, saw nothing
  if (std::hypot(g.coarse.x - object.pose.x, g.coarse.y - object.pose.y) > kRadioOffM) return ObjectOutcome::kRadioOff;
  return g.kind == core::robot::GiveUpKind::kUnreachable ? ObjectOutcome::kUnreachable : ObjectOutcome::kNotRecognised;
}

}  // namespace smartobj::sim::cosim

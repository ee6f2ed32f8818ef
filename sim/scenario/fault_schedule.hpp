#pragma once
// The scenario's `faults:` list: timed events of a real building the robot meets (a mote dying, a burst of
// interference, a kidnapping, ...). Each kind is declared once in kFaultKinds with the keys it takes and what it
// means; the parser, the resolved scenario and the schema docs read that table. sim/faults turns the list into
// kernel events, each fault drawing from its own named random stream (fault_stream_names).
#include <array>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/common/config_fields.hpp"
#include "core/common/pose2d.hpp"
#include "sim/scenario/source_location.hpp"

namespace smartobj::sim::scenario {

enum class FaultKind {
  kMoteOff,         // the mote's power fails; with an end it reboots (its firmware starts afresh)
  kTxPower,         // the mote's transmit power drops to a CC2420 level
  kInterference,    // frames received inside an area are lost at a rate
  kCameraOutage,    // the camera delivers no frame
  kKidnap,          // the robot is carried to another pose; its odometry does not notice
  kSlipperyFloor,   // inside an area the wheels slip: the body moves less than the encoders count
  kBlockedPassage,  // a box obstacle (a person, a closed door) stands over an area
  kObjectMoved,     // an object (with its mote) is put somewhere else
  kBattery,         // the mote's battery holds capacity_j from at_s on; when its radio has spent it, it stops
  kCount,
};

// An axis-aligned rectangle of the floor.
struct FaultArea {
  core::common::Point2D min;
  core::common::Point2D max;
  bool contains(core::common::Point2D p) const { return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y; }
};

struct Fault {
  FaultKind kind = FaultKind::kMoteOff;
  std::string name;                         // optional, unique in the list: names the fault's random stream
  double at_s = 0.0;
  std::optional<double> until_s;            // the fault's end; absent: it lasts to the end of the run
  std::string mote;                         // mote kinds: the smart object whose mote it hits
  std::string object;                       // object_moved: the object moved
  double tx_power_dbm = 0.0;                // tx_power
  double loss_rate = 0.0;                   // interference: probability a frame received inside the area is lost
  std::optional<FaultArea> area;            // interference (absent: the whole building), slippery_floor, blocked_passage
  core::common::Pose2D to;                  // kidnap, object_moved: the new pose
  double slip = 0.0;                        // slippery_floor: fraction of the wheels' rolling the body does not move
  double capacity_j = 0.0;                  // battery
  SourceLocation where;                               // of the entry
  std::map<std::string, SourceLocation> key_where;    // of each key given, for errors found later
  const SourceLocation& where_of(const std::string& key) const {
    const auto it = key_where.find(key);
    return it == key_where.end() ? where : it->second;
  }
};

// The keys a kind takes besides `kind` and `at_s` (and `until_s` / `duration_s` where it has an end).
enum class FaultKey { kMote, kObject, kTxPowerDbm, kLossRate, kArea, kTo, kSlip, kCapacityJ };
struct FaultKindInfo {
  FaultKind kind;
  const char* name;
  bool has_end;                          // takes until_s or duration_s
  std::vector<FaultKey> required;        // besides at_s
  std::vector<FaultKey> optional;
  const char* doc;
};
const std::vector<FaultKindInfo>& fault_kinds();
const FaultKindInfo& fault_kind_info(FaultKind kind);
const char* fault_key_name(FaultKey key);
const char* fault_key_doc(FaultKey key);

// The fault's content as text: its kind and every key it takes with its exact value (not its name, its place in
// the list or where it was written). Two faults with the same content key do the same thing.
std::string fault_content_key(const Fault& f);
// Each fault's own random stream, by a key that inserting, removing or reordering other faults does not change:
// "fault.named.<name>" for a named fault, else "fault.<content key>", with "#<k>" appended for the k-th (k >= 2)
// fault of identical content (in list order). So adding a fault never changes another fault's numbers.
std::vector<std::string> fault_stream_names(const std::vector<Fault>& faults);

}  // namespace smartobj::sim::scenario

#include "sim/scenario/fault_schedule.hpp"

#include <stdexcept>

#include "core/common/config_text.hpp"

namespace smartobj::sim::scenario {

const std::vector<FaultKindInfo>& fault_kinds() {
  using K = FaultKey;
  static const std::vector<FaultKindInfo> kinds{
      {FaultKind::kMoteOff, "mote_off", true, {K::kMote}, {},
       "the mote's power fails at at_s (its radio and firmware stop); at the end it reboots with empty state"},
      {FaultKind::kTxPower, "tx_power", true, {K::kMote, K::kTxPowerDbm}, {},
       "the mote transmits at tx_power_dbm from at_s (a weak battery, a bad antenna); at the end, at its power again"},
      {FaultKind::kInterference, "interference", true, {K::kLossRate}, {K::kArea},
       "a burst of interference: each frame a node inside the area would receive is lost with probability loss_rate "
       "(its own stream), logged as radio loss reason `interference`"},
      {FaultKind::kCameraOutage, "camera_outage", true, {}, {},
       "the camera delivers no frame (exposures end on time, nothing arrives)"},
      {FaultKind::kKidnap, "kidnap", false, {K::kTo}, {},
       "the robot is carried to `to` at at_s, at rest; its encoders count nothing of it"},
      {FaultKind::kSlipperyFloor, "slippery_floor", true, {K::kArea, K::kSlip}, {},
       "inside the area the wheels slip: the body moves (1 - slip) of what the wheels roll, the encoders count it all"},
      {FaultKind::kBlockedPassage, "blocked_passage", true, {K::kArea}, {},
       "a solid box over the area (a person, a closed door) appears at at_s and goes at the end; the robot is not told"},
      {FaultKind::kObjectMoved, "object_moved", false, {K::kObject, K::kTo}, {},
       "the object (with its mote) is put at `to` at at_s, while the robot may be away"},
      {FaultKind::kBattery, "battery", false, {K::kMote, K::kCapacityJ}, {},
       "from at_s the mote's battery holds capacity_j; when its radio has spent that much energy the mote stops"},
  };
  return kinds;
}

const FaultKindInfo& fault_kind_info(FaultKind kind) {
  for (const auto& k : fault_kinds())
    if (k.kind == kind) return k;
  throw std::logic_error("fault kind without an entry in fault_kinds()");
}

const char* fault_key_name(FaultKey key) {
  switch (key) {
    case FaultKey::kMote: return "mote";
    case FaultKey::kObject: return "object";
    case FaultKey::kTxPowerDbm: return "tx_power_dbm";
    case FaultKey::kLossRate: return "loss_rate";
    case FaultKey::kArea: return "area";
    case FaultKey::kTo: return "to";
    case FaultKey::kSlip: return "slip";
    case FaultKey::kCapacityJ: return "capacity_j";
  }
  return "?";
}

const char* fault_key_doc(FaultKey key) {
  switch (key) {
    case FaultKey::kMote: return "name of a smart object: its mote";
    case FaultKey::kObject: return "name of an object (smart or dummy)";
    case FaultKey::kTxPowerDbm: return "dBm, a CC2420 level: 0, -1, -3, -5, -7, -10, -15, -25";
    case FaultKey::kLossRate: return "probability in [0, 1]";
    case FaultKey::kArea: return "`{min: [x, y], max: [x, y]}` inside world.bounds";
    case FaultKey::kTo: return "pose `{x, y, theta}` (or `theta_deg`) inside world.bounds, clear of solids";
    case FaultKey::kSlip: return "fraction in [0.05, 0.9]";
    case FaultKey::kCapacityJ: return "J, > 0";
  }
  return "?";
}

std::string fault_content_key(const Fault& f) {
  using core::config::exact_number;
  const FaultKindInfo& info = fault_kind_info(f.kind);
  const auto point = [&](core::common::Point2D p) { return exact_number(p.x) + "," + exact_number(p.y); };
  std::string key = std::string(info.name) + ".at_s=" + exact_number(f.at_s);
  if (f.until_s) key += ".until_s=" + exact_number(*f.until_s);
  auto keys = info.required;
  keys.insert(keys.end(), info.optional.begin(), info.optional.end());
  for (FaultKey k : keys) {
    std::string value;
    switch (k) {
      case FaultKey::kMote: value = f.mote; break;
      case FaultKey::kObject: value = f.object; break;
      case FaultKey::kTxPowerDbm: value = exact_number(f.tx_power_dbm); break;
      case FaultKey::kLossRate: value = exact_number(f.loss_rate); break;
      case FaultKey::kArea:
        if (!f.area) continue;
        value = point(f.area->min) + ":" + point(f.area->max);
        break;
      case FaultKey::kTo: value = point({f.to.x, f.to.y}) + "," + exact_number(f.to.theta); break;
      case FaultKey::kSlip: value = exact_number(f.slip); break;
      case FaultKey::kCapacityJ: value = exact_number(f.capacity_j); break;
    }
    key += std::string(".") + fault_key_name(k) + "=" + value;
  }
  return key;
}

std::vector<std::string> fault_stream_names(const std::vector<Fault>& faults) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;  // content key -> faults of that content so far
  for (const Fault& f : faults) {
    if (!f.name.empty()) {
      names.push_back("fault.named." + f.name);
      continue;
    }
    const std::string key = fault_content_key(f);
    const int k = ++seen[key];
    names.push_back("fault." + key + (k > 1 ? "#" + std::to_string(k) : ""));
  }
  return names;
}

}  // namespace smartobj::sim::scenario

// The `faults:` list (sim/scenario/fault_schedule.hpp): each entry's kind, its times and the keys its kind takes,
// read in one pass; what needs the rest of the scenario (names, bounds, the run's length) is check_faults.
#include <algorithm>

#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"
#include "sim/radio/phy.hpp"
#include "sim/scenario/parse_helpers.hpp"
#include "sim/scenario/section_parsers.hpp"

namespace smartobj::sim::scenario {

namespace {

constexpr Range kTimeRange = Range::between(0.0, 1e7);

FaultArea parse_area(const YAML::Node& node, const std::string& what, const std::string& file) {
  MapReader map(node, what, file);
  FaultArea a;
  a.min = parse_point(map.required_child("min"), what + ".min", file);
  a.max = parse_point(map.required_child("max"), what + ".max", file);
  map.finish();
  if (!(a.max.x > a.min.x) || !(a.max.y > a.min.y))
    fail_at(node, file, what + ": max must exceed min in x and in y");
  return a;
}

void read_key(MapReader& map, FaultKey key, Fault& f, const std::string& what, const std::string& file) {
  const char* name = fault_key_name(key);
  switch (key) {
    case FaultKey::kMote: f.mote = map.required_string(name); break;
    case FaultKey::kObject: f.object = map.required_string(name); break;
    case FaultKey::kTxPowerDbm: {
      f.tx_power_dbm = map.required_number(name, Range::between(-25.0, 0.0));
      if (!radio::cc2420_tx_current_ma(f.tx_power_dbm))
        throw ScenarioError(map.location_of(name), map.path_of(name) +
                                                       ": not a CC2420 power level (0, -1, -3, -5, -7, -10, -15, -25)");
      break;
    }
    case FaultKey::kLossRate: f.loss_rate = map.required_number(name, Range::between(0.0, 1.0)); break;
    case FaultKey::kArea: f.area = parse_area(map.required_child(name), what + ".area", file); break;
    case FaultKey::kTo: f.to = parse_pose(map.required_child(name), what + ".to", file); break;
    case FaultKey::kSlip: f.slip = map.required_number(name, Range::between(0.05, 0.9)); break;
    case FaultKey::kCapacityJ: f.capacity_j = map.required_number(name, Range::positive()); break;
  }
}

Fault parse_fault(const YAML::Node& node, const std::string& what, const std::string& file) {
  MapReader map(node, what, file);
  Fault f;
  f.where = map.location();
  const std::string kind = map.required_string("kind");
  std::vector<std::string> names;
  const FaultKindInfo* info = nullptr;
  for (const auto& k : fault_kinds()) {
    names.push_back(k.name);
    if (kind == k.name) info = &k;
  }
  if (!info) {
    std::string message = what + ".kind: unknown fault kind " + core::common::quoted_value(kind);
    if (const auto m = core::common::closest_match(kind, names)) message += " (did you mean '" + *m + "'?)";
    message += "; expected one of:";
    for (const auto& n : names) message += " " + n;
    throw ScenarioError(map.location_of("kind"), message);
  }
  f.kind = info->kind;
  if (map.has("name")) {
    f.name = map.required_string("name");
    if (f.name.empty()) throw ScenarioError(map.location_of("name"), what + ".name: must not be empty (or leave it out)");
  }
  map.child("name");  // a key of every kind, for the unknown-key message
  f.at_s = map.required_number("at_s", kTimeRange);
  if (info->has_end) {
    if (map.has("until_s") && map.has("duration_s"))
      throw ScenarioError(map.location_of("duration_s"), what + ": give either until_s or duration_s, not both");
    if (map.has("until_s")) {
      f.until_s = map.number("until_s", 0.0, kTimeRange);
      if (!(*f.until_s > f.at_s))
        throw ScenarioError(map.location_of("until_s"), what + ".until_s: must be later than at_s (" +
                                                            std::to_string(f.at_s) + " s)");
    } else if (map.has("duration_s")) {
      f.until_s = f.at_s + map.number("duration_s", 0.0, Range::between(1e-3, 1e7));
    }
    map.child("until_s");  // keys of this kind whether given or not, for the unknown-key message
    map.child("duration_s");
  }
  for (FaultKey k : info->required) read_key(map, k, f, what, file);
  for (FaultKey k : info->optional)
    if (map.has(fault_key_name(k))) read_key(map, k, f, what, file);
  map.finish();
  for (const auto& key : {"name", "at_s", "until_s", "duration_s", "mote", "object", "area", "to"})
    if (map.has(key)) f.key_where[key] = map.location_of(key);
  return f;
}

}  // namespace

void parse_faults(const YAML::Node& node, const ParseContext& ctx, Scenario& out) {
  expect_sequence(node, "faults", ctx.file);
  for (std::size_t i = 0; i < node.size(); ++i) {
    Fault f = parse_fault(node[i], "faults[" + std::to_string(i) + "]", ctx.file);
    // A name is the key of the fault's random stream: two faults of one name would share it.
    for (std::size_t j = 0; j < out.faults.size(); ++j)
      if (!f.name.empty() && out.faults[j].name == f.name)
        throw ScenarioError(f.where_of("name"), "faults[" + std::to_string(i) + "].name: " +
                                                    core::common::quoted_value(f.name) + " is already the name of faults[" +
                                                    std::to_string(j) + "]; fault names must be unique");
    out.faults.push_back(std::move(f));
  }
}

}  // namespace smartobj::sim::scenario

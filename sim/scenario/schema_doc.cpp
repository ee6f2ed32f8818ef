#include "sim/scenario/schema_doc.hpp"

#include <stdexcept>
#include <string_view>

#include "core/common/config_text.hpp"
#include "core/slam/range_only_slam.hpp"
#include "sim/generator/generator_config.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::scenario {

namespace {

// "in [0.1, 30]", "integer in [1, 31]", "> 0": the range without its article and noun for plain numbers.
std::string range_text(const core::config::Field& f, bool integral) {
  if (f.range.describe() == "a number") return "";
  if (integral) return f.range.describe_integer().substr(std::string("an ").size());
  return f.range.describe().substr(std::string("a number ").size());
}

template <class T>
constexpr bool is_integral_setting = std::is_same_v<T, int> || std::is_same_v<T, std::size_t> || std::is_same_v<T, std::uint16_t>;

template <class C>
std::string table(const std::string& section, const C& defaults) {
  std::string out = "| key | default | unit | accepted | meaning | declared in |\n|---|---|---|---|---|---|\n";
  core::config::for_each_field(defaults, [&](const std::string& key, const auto& value, const core::config::Field& f,
                                             const char* defined_in) {
    using T = std::remove_cvref_t<decltype(value)>;
    std::string shown = "`" + core::config::to_text(value) + "`";
    if (shown == "``") shown = "(none)";
    std::string unit = f.unit;
    if (f.is_angle()) unit += " (or `" + std::string(f.key) + "_deg`)";
    std::string accepted = range_text(f, is_integral_setting<T>);
    if constexpr (std::is_same_v<T, bool>) accepted = "true, false";
    if constexpr (core::config::NamedEnum<T>) accepted = core::config::enum_choices<T>();
    if constexpr (core::config::TextSetting<T>) accepted = T::accepted();
    out += "| `" + section + key + "` | " + shown + " | " + unit + " | " + accepted + " | " + f.doc + " | [" +
           defined_in + "](../" + defined_in + ") |\n";
  });
  return out;
}

// One row per fault kind (fault_schedule.hpp's table) and one per key a kind can take.
std::string fault_table() {
  std::string out = "| kind | keys (besides `kind`, `at_s`) | meaning |\n|---|---|---|\n";
  for (const auto& k : fault_kinds()) {
    std::string keys;
    for (FaultKey r : k.required) keys += (keys.empty() ? "`" : ", `") + std::string(fault_key_name(r)) + "`";
    for (FaultKey o : k.optional) keys += (keys.empty() ? "" : ", ") + std::string("`") + fault_key_name(o) + "` (optional)";
    if (k.has_end) keys += (keys.empty() ? "" : ", ") + std::string("`until_s` or `duration_s` (optional)");
    out += "| `" + std::string(k.name) + "` | " + (keys.empty() ? "(none)" : keys) + " | " + k.doc + " |\n";
  }
  out += "\n| key | accepted |\n|---|---|\n"
         "| `name` | optional, any kind: a text unique in the list, the key of the fault's random stream (absent: the "
         "fault's content is; see scenarios/faults/README.md) |\n"
         "| `at_s` | s, in [0, run.duration_s) |\n"
         "| `until_s` | s, after `at_s`, at most run.duration_s; absent: to the end of the run |\n"
         "| `duration_s` | s, > 0: `until_s` = `at_s` + `duration_s` |\n";
  for (int k = 0; k <= static_cast<int>(FaultKey::kCapacityJ); ++k) {
    const auto key = static_cast<FaultKey>(k);
    out += "| `" + std::string(fault_key_name(key)) + "` | " + fault_key_doc(key) + " |\n";
  }
  return out;
}

}  // namespace

std::string scenario_keys_markdown() {
  std::string out;
  const Route route;
  const core::robot::DiscoveryConfig discovery;
  const Slam slam;
  const Mission mission;
  const Outputs outputs;
  out += "\n### `route:` (besides `waypoints`)\n\n" + table("route.", route);
  out += "\n### `discovery:`\n\n" + table("discovery.", discovery);
  out += "\n### `radio.ranging:`\n\n" + table("radio.ranging.", radio::RangingConfig{});
  out += "\n### `slam:`\n\n" + table("slam.", slam);
  out += "\n### `mission:`\n\n" + table("mission.", mission);
  out += "\n### `run.outputs:`\n\n" + table("run.outputs.", outputs);
  const generator::GeneratorConfig generator;
  out += "\n### `generator:`\n\n" + table("generator.", generator);
  out += "\n### `faults:` (a list; declared in [sim/scenario/fault_schedule.cpp](../sim/scenario/fault_schedule.cpp))\n\n" +
         fault_table();
  return out + "\n";
}

std::string replay_meta_keys_markdown() {
  std::string out = "\n| key | default | meaning |\n|---|---|---|\n";
  const core::slam::RangeOnlySlamConfig defaults;
  core::config::for_each_field(defaults, [&](const std::string& key, const auto& value,
                                                                      const core::config::Field& f, const char*) {
    out += "| `" + key + "` | `" + core::config::to_text(value) + "` | " + f.doc + " |\n";
  });
  return out + "\n";
}

std::string generated_block(const std::string& document) {
  const auto b = document.find(kGeneratedBegin);
  const auto e = document.find(kGeneratedEnd);
  if (b == std::string::npos || e == std::string::npos || e < b) return "";
  const auto start = b + std::string_view(kGeneratedBegin).size();
  return document.substr(start, e - start);
}

std::string replace_generated_block(const std::string& document, const std::string& block) {
  const auto b = document.find(kGeneratedBegin);
  const auto e = document.find(kGeneratedEnd);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw std::runtime_error(std::string("no generated block: expected the lines '") + kGeneratedBegin + "' and '" +
                             kGeneratedEnd + "'");
  const auto start = b + std::string_view(kGeneratedBegin).size();
  return document.substr(0, start) + block + document.substr(e);
}

}  // namespace smartobj::sim::scenario

#pragma once
// What the event log holds (run.outputs.events): a set of event categories, named in a scenario by a level
// (`none`, `default`, `all`), by categories, or by a list of either (their union). The categories and the
// types of each are documented in sim/output/EVENTS.md.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "core/common/config_fields.hpp"

namespace smartobj::sim::scenario {

enum class EventCategory : std::uint8_t {
  kRun,        // the run's start and end
  kRobot,      // waypoints reached or skipped, collisions
  kDiscovery,  // motes answering HELLO
  kSlam,       // every range observation SLAM takes (replay.csv has them too)
  kRadio,      // every radio transmission, reception and loss: most of the log's size
  kMission,    // the mission's steps, searches and labels
  kFault,      // the scenario's faults beginning and ending (sim/faults)
  kCount,
};

class EventSelection {
 public:
  static constexpr EventSelection none() { return EventSelection(0); }
  static constexpr EventSelection all() { return EventSelection((1u << static_cast<unsigned>(EventCategory::kCount)) - 1); }
  // The run's chronicle, sized for batches: not the radio's packets (90 % of a mission's 50 MB with `all`),
  // nor the range observations, which replay.csv holds too as SLAM's input.
  static constexpr EventSelection standard() { return all().without(EventCategory::kRadio).without(EventCategory::kSlam); }

  constexpr bool has(EventCategory c) const { return (bits_ & bit(c)) != 0; }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr EventSelection with(EventCategory c) const { return EventSelection(bits_ | bit(c)); }
  constexpr EventSelection without(EventCategory c) const { return EventSelection(bits_ & ~bit(c)); }
  constexpr bool operator==(const EventSelection&) const = default;

  // "none", "default", "all", or the categories in their declaration order: "robot, mission".
  std::string text() const;
  // A level or a category, or a comma-separated list of them (the union); `true` is `default` and `false`
  // `none`. On failure returns what was expected and leaves `out` untouched.
  static std::optional<std::string> parse(std::string_view text, EventSelection& out);
  static std::string accepted();

 private:
  constexpr explicit EventSelection(std::uint32_t bits) : bits_(bits) {}
  static constexpr std::uint32_t bit(EventCategory c) { return 1u << static_cast<unsigned>(c); }
  std::uint32_t bits_;
};

// How the event log is stored: events.jsonl, or events.jsonl.gz.
enum class EventCompression { kNone, kGzip };

}  // namespace smartobj::sim::scenario

template <>
struct smartobj::core::config::EnumNames<smartobj::sim::scenario::EventCategory> {
  using C = smartobj::sim::scenario::EventCategory;
  static constexpr std::array<std::pair<C, const char*>, 7> values{{{C::kRun, "run"},
                                                                    {C::kRobot, "robot"},
                                                                    {C::kDiscovery, "discovery"},
                                                                    {C::kSlam, "slam"},
                                                                    {C::kRadio, "radio"},
                                                                    {C::kMission, "mission"},
                                                                    {C::kFault, "fault"}}};
};

template <>
struct smartobj::core::config::EnumNames<smartobj::sim::scenario::EventCompression> {
  using C = smartobj::sim::scenario::EventCompression;
  static constexpr std::array<std::pair<C, const char*>, 2> values{{{C::kNone, "none"}, {C::kGzip, "gzip"}}};
};

#include "sim/scenario/event_selection.hpp"

#include <array>
#include <utility>
#include <vector>

#include "core/common/did_you_mean.hpp"
#include "core/common/quoted_value.hpp"

namespace smartobj::sim::scenario {

namespace {

struct Level {
  const char* name;
  EventSelection selection;
};
// `true` and `false` keep boolean files loading: the default level, and nothing.
constexpr std::array<Level, 5> kLevels{{{"none", EventSelection::none()},
                                        {"default", EventSelection::standard()},
                                        {"all", EventSelection::all()},
                                        {"true", EventSelection::standard()},
                                        {"false", EventSelection::none()}}};

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::optional<EventSelection> named(std::string_view name) {
  for (const Level& level : kLevels)
    if (name == level.name) return level.selection;
  if (const auto c = core::config::enum_from_name<EventCategory>(name)) return EventSelection::none().with(*c);
  return std::nullopt;
}

std::vector<std::string> every_name() {
  std::vector<std::string> names;
  for (const Level& level : kLevels) names.emplace_back(level.name);
  for (const auto& [c, name] : core::config::EnumNames<EventCategory>::values) names.emplace_back(name);
  return names;
}

}  // namespace

std::string EventSelection::text() const {
  for (const Level& level : kLevels)
    if (*this == level.selection) return level.name;
  std::string out;
  for (const auto& [c, name] : core::config::EnumNames<EventCategory>::values)
    if (has(c)) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

std::string EventSelection::accepted() {
  return "'none', 'default', 'all', or categories: " + core::config::enum_choices<EventCategory>() +
         " (a list: their union)";
}

std::optional<std::string> EventSelection::parse(std::string_view text, EventSelection& out) {
  EventSelection union_of = none();
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view name = trimmed(rest.substr(0, comma));
    const std::optional<EventSelection> selection = named(name);
    if (!selection) {
      std::string error = "expected " + accepted() + ", got " + core::common::quoted_value(name);
      if (const auto guess = core::common::closest_match(name, every_name())) error += " (did you mean '" + *guess + "'?)";
      return error;
    }
    union_of = EventSelection(union_of.bits_ | selection->bits_);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  out = union_of;
  return std::nullopt;
}

}  // namespace smartobj::sim::scenario

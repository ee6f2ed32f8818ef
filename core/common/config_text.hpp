#pragma once
// A setting's value as one line of text (replay meta rows, `--set KEY=VALUE`): numbers in their shortest exact
// form, so text -> value -> text is lossless; booleans `true`/`false` (`1`/`0` read too); times in seconds;
// lists comma-separated.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/config_fields.hpp"
#include "core/common/quoted_value.hpp"
#include "core/common/time.hpp"

namespace smartobj::core::config {

std::string shortest(double v);
// A number as a message prints it: the shortest digits that read back as `v` (so 10.00001 never shows as the
// limit 10 it breaks), without an exponent for magnitudes from 1e-4 to 1e15 (100000 s, not 1e+05 s).
std::string exact_number(double v);

std::string to_text(double v);
std::string to_text(int v);
std::string to_text(bool v);
std::string to_text(std::size_t v);
std::string to_text(std::uint16_t v);
std::string to_text(common::Time v);
std::string to_text(const std::string& v);
std::string to_text(const std::vector<std::string>& v);
std::string to_text(const std::vector<double>& v);
template <NamedEnum E>
std::string to_text(E v) {
  return enum_name(v);
}
template <TextSetting T>
std::string to_text(const T& v) {
  return v.text();
}

// Each parses `text` into `out` and checks `f.range`; on failure returns what was expected ("a number in
// [0.1, 30], got 'x'") and leaves `out` untouched.
std::optional<std::string> from_text(std::string_view text, const Field& f, double& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, int& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, bool& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, std::size_t& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, std::uint16_t& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, common::Time& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, std::string& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, std::vector<std::string>& out);
std::optional<std::string> from_text(std::string_view text, const Field& f, std::vector<double>& out);
template <NamedEnum E>
std::optional<std::string> from_text(std::string_view text, const Field&, E& out) {
  if (const auto v = enum_from_name<E>(text)) {
    out = *v;
    return std::nullopt;
  }
  return "expected " + enum_choices<E>() + ", got " + core::common::quoted_value(text);
}
template <TextSetting T>
std::optional<std::string> from_text(std::string_view text, const Field&, T& out) {
  return T::parse(text, out);
}

// Sets the setting named `key` (dotted below sections, as in the replay meta rows) of `config` from `text`:
// KEY=VALUE overrides of the benchmarks and of the replay meta reader. `found` says whether the key exists;
// the result is what was wrong with the value, if anything.
template <Configurable C>
std::optional<std::string> set_field(C& config, std::string_view key, std::string_view text, bool& found) {
  found = false;
  std::optional<std::string> error;
  for_each_field(config, [&](const std::string& k, auto& member, const Field& f, const char*) {
    if (found || k != key) return;
    found = true;
    error = from_text(text, f, member);
  });
  return error;
}

// Every dotted key of `config`'s field list, in declaration order.
template <Configurable C>
std::vector<std::string> field_keys(const C& config) {
  std::vector<std::string> keys;
  for_each_field(config, [&](const std::string& k, const auto&, const Field&, const char*) { keys.push_back(k); });
  return keys;
}

}  // namespace smartobj::core::config

#pragma once
// A bad value as an error message echoes it: in quotes, and cut short when long, so a 5 MB value gives a line a
// reader can read (and a terminal can take) that still says how long the value was.
#include <cstddef>
#include <string>
#include <string_view>

#include "core/common/utf8.hpp"

namespace smartobj::core::common {

inline constexpr std::size_t kQuotedValueMaxBytes = 80;

// "'text'", or "'first 80 bytes...' (N bytes)" for a longer one; never splits a UTF-8 character.
inline std::string quoted_value(std::string_view text) {
  if (text.size() <= kQuotedValueMaxBytes) return "'" + std::string(text) + "'";
  return "'" + utf8_prefix(text, kQuotedValueMaxBytes) + "...' (" + std::to_string(text.size()) + " bytes)";
}

}  // namespace smartobj::core::common

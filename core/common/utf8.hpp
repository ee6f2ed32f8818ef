#pragma once
// UTF-8 text cut to a byte budget without splitting a character: a name cut mid-character is invalid text
// that a JSON writer (and any reader) refuses.
#include <cstddef>
#include <string>
#include <string_view>

namespace smartobj::core::common {

// The longest prefix of `text` of at most `max_bytes` bytes that ends on a character boundary.
inline std::string utf8_prefix(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return std::string(text);
  std::size_t cut = max_bytes;
  // A continuation byte (10xxxxxx) at the cut means the cut is inside a character: back off to its start.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut));
}

}  // namespace smartobj::core::common

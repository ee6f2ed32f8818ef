#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace smartobj::core::common {

// The closest candidate to `word` by edit distance, if it is close enough to be a plausible typo
// (at most a third of the word's length, at least 1 edit; none for words under 3 letters).
std::optional<std::string> closest_match(std::string_view word, const std::vector<std::string>& candidates);

std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace smartobj::core::common

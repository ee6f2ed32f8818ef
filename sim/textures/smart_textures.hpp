#pragma once
// Textures of the smart-object types and their look-alikes (same colours, another pattern): the hard
// negatives a recogniser must reject.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/textures/texture_painter.hpp"

namespace smartobj::sim::textures {

inline constexpr int kSmartTextureSize = 512;

const std::vector<std::string>& smart_texture_types();  // "mug", "book", ...
// Empty Mat if `type` is not a smart type.
cv::Mat make_smart_texture(const std::string& type, Rng& rng);
cv::Mat make_lookalike_texture(const std::string& type, Rng& rng);

}  // namespace smartobj::sim::textures

#pragma once
// Plausible, low-feature textures of plain materials: dummy objects, furniture, floors and walls.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/textures/texture_painter.hpp"

namespace smartobj::sim::textures {

inline constexpr int kMaterialTextureSize = 256;

const std::vector<std::string>& material_texture_names();  // "cardboard", "wood", ..., "floor_tiles", ...
// Empty Mat if `name` is not a material.
cv::Mat make_material_texture(const std::string& name, Rng& rng);

}  // namespace smartobj::sim::textures

#pragma once
// The texture catalogue: every built-in texture by name, and user image files. A built-in texture is a
// pure function of (name, seed): the same name gives identical bytes on every run.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace smartobj::sim::textures {

// Thrown for an unknown texture name or a missing/unreadable image file; the message names it.
class TextureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class TextureKind { kSmart, kLookalike, kMaterial };

struct TextureInfo {
  std::string name;
  TextureKind kind;
};

// Sorted by kind, then name: 12 smart types, their "<type>_lookalike" variants, and materials
// (dummy objects, furniture, floor_*, wall_*).
const std::vector<TextureInfo>& builtin_textures();
std::vector<std::string> builtin_texture_names();
bool is_builtin_texture(const std::string& name);

// BGR CV_8UC3. Throws TextureError for an unknown name (listing the known ones).
cv::Mat make_texture(const std::string& name, std::uint64_t seed = 0);

// A user's own image (any format cv::imread reads) as BGR CV_8UC3. Throws TextureError naming the
// path if the file is missing or cannot be decoded.
cv::Mat load_texture_image(const std::string& path);

}  // namespace smartobj::sim::textures

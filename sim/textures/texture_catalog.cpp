#include "sim/textures/texture_catalog.hpp"

#include <algorithm>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/textures/material_textures.hpp"
#include "sim/textures/smart_textures.hpp"

namespace smartobj::sim::textures {
namespace {
constexpr const char* kLookalikeSuffix = "_lookalike";

std::string strip_lookalike(const std::string& name) {
  const std::string suffix = kLookalikeSuffix;
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    return name.substr(0, name.size() - suffix.size());
  return {};
}
}  // namespace

const std::vector<TextureInfo>& builtin_textures() {
  static const std::vector<TextureInfo> kAll = [] {
    std::vector<TextureInfo> v;
    for (const auto& t : smart_texture_types()) v.push_back({t, TextureKind::kSmart});
    for (const auto& t : smart_texture_types()) v.push_back({t + kLookalikeSuffix, TextureKind::kLookalike});
    for (const auto& t : material_texture_names()) v.push_back({t, TextureKind::kMaterial});
    return v;
  }();
  return kAll;
}

std::vector<std::string> builtin_texture_names() {
  std::vector<std::string> names;
  for (const auto& t : builtin_textures()) names.push_back(t.name);
  return names;
}

bool is_builtin_texture(const std::string& name) {
  const auto& all = builtin_textures();
  return std::any_of(all.begin(), all.end(), [&](const TextureInfo& t) { return t.name == name; });
}

cv::Mat make_texture(const std::string& name, std::uint64_t seed) {
  // The stream depends on the name, so textures never share random numbers.
  Rng rng = Rng::stream(seed, "texture/" + name);
  cv::Mat m = make_smart_texture(name, rng);
  if (m.empty()) {
    const std::string base = strip_lookalike(name);
    if (!base.empty()) m = make_lookalike_texture(base, rng);
  }
  if (m.empty()) m = make_material_texture(name, rng);
  if (m.empty()) {
    std::string known;
    for (const auto& n : builtin_texture_names()) known += (known.empty() ? "" : ", ") + n;
    throw TextureError("unknown texture '" + name + "'; built-in textures are: " + known);
  }
  return m;
}

cv::Mat load_texture_image(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw TextureError("texture image file '" + path + "' does not exist or is not a regular file");
  cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
  if (img.empty())
    throw TextureError("texture image file '" + path + "' could not be decoded as an image (PNG, JPEG, ...)");
  return img;
}

}  // namespace smartobj::sim::textures

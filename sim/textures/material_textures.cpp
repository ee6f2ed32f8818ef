#include "sim/textures/material_textures.hpp"

#include <cmath>
#include <map>

#include <opencv2/imgproc.hpp>

namespace smartobj::sim::textures {
namespace {

constexpr int kSize = kMaterialTextureSize;
cv::Mat fill(const cv::Scalar& c) { return cv::Mat(kSize, kSize, CV_8UC3, c); }

cv::Mat cardboard(Rng& rng) {
  cv::Mat m = fill(bgr(185, 145, 95));
  add_mottle(m, rng, 6, 0.08);
  draw_scribbles(m, rng, {0, 0, kSize, kSize}, 40, 60, bgr(165, 125, 80));
  draw_stripes(m, {0, kSize / 2 - 4, kSize, 8}, kSize, 8, bgr(200, 180, 130), false);  // packing tape
  add_grain(m, rng, 6.0);
  return m;
}

cv::Mat wood(Rng& rng) {
  cv::Mat m = fill(bgr(150, 100, 55));
  // Grain: wavy darker lines along x.
  for (int i = 0; i < 28; ++i) {
    const double y0 = rng.uniform(0.0, kSize), amp = rng.uniform(2.0, 8.0), freq = rng.uniform(0.01, 0.04);
    std::vector<cv::Point> line;
    for (int x = 0; x <= kSize; x += 8)
      line.emplace_back(x, static_cast<int>(std::lround(y0 + amp * std::sin(freq * x + i))));
    cv::polylines(m, line, false, bgr(115, 72, 38), 1 + static_cast<int>(rng.uniform_int(2)), cv::LINE_AA);
  }
  add_mottle(m, rng, 4, 0.06);
  add_grain(m, rng, 4.0);
  return m;
}

cv::Mat plain_plastic(Rng& rng) {
  const cv::Scalar colours[] = {bgr(60, 110, 190), bgr(200, 200, 195), bgr(210, 60, 50), bgr(70, 150, 80)};
  cv::Mat m = fill(colours[rng.uniform_int(4)]);
  add_mottle(m, rng, 3, 0.05);
  add_grain(m, rng, 2.0);
  return m;
}

cv::Mat fabric(Rng& rng) {
  cv::Mat m = fill(bgr(90, 95, 120));
  draw_stripes(m, {0, 0, kSize, kSize}, 4, 1, bgr(75, 80, 105), true);  // weave
  draw_stripes(m, {0, 0, kSize, kSize}, 4, 1, bgr(105, 110, 135), false);
  add_mottle(m, rng, 5, 0.07);
  add_grain(m, rng, 5.0);
  return m;
}

cv::Mat paper_stack(Rng& rng) {
  cv::Mat m = fill(bgr(238, 236, 228));
  for (int y = 2; y < kSize; y += 3 + static_cast<int>(rng.uniform_int(3)))  // sheet edges
    cv::line(m, {0, y}, {kSize, y + static_cast<int>(rng.uniform_int(3)) - 1}, bgr(200, 198, 190), 1, cv::LINE_AA);
  add_grain(m, rng, 3.0);
  return m;
}

cv::Mat metal(Rng& rng) {
  cv::Mat m = fill(bgr(165, 170, 175));
  draw_scribbles(m, rng, {0, 0, kSize, kSize}, 300, 40, bgr(185, 190, 195));  // brushing
  add_mottle(m, rng, 3, 0.05);
  add_grain(m, rng, 3.0);
  return m;
}

cv::Mat floor_carpet(Rng& rng) {
  cv::Mat m = fill(bgr(95, 100, 105));
  add_mottle(m, rng, 16, 0.12);
  add_grain(m, rng, 10.0);
  return m;
}

cv::Mat floor_wood(Rng& rng) {
  cv::Mat m = wood(rng);
  for (int y = 0; y < kSize; y += kSize / 4) cv::line(m, {0, y}, {kSize, y}, bgr(70, 45, 25), 2);  // planks
  for (int r = 0; r < 4; ++r) {
    const int x = static_cast<int>(rng.uniform_int(kSize));
    cv::line(m, {x, r * kSize / 4}, {x, (r + 1) * kSize / 4}, bgr(70, 45, 25), 2);
  }
  return m;
}

cv::Mat floor_tiles(Rng& rng) {
  cv::Mat m = fill(bgr(200, 200, 195));
  draw_checker(m, {0, 0, kSize, kSize}, kSize / 4, bgr(175, 172, 165), bgr(205, 203, 198));
  add_mottle(m, rng, 8, 0.05);
  draw_stripes(m, {0, 0, kSize, kSize}, kSize / 4, 2, bgr(120, 120, 115), true);  // grout
  draw_stripes(m, {0, 0, kSize, kSize}, kSize / 4, 2, bgr(120, 120, 115), false);
  add_grain(m, rng, 3.0);
  return m;
}

cv::Mat wall_paint(Rng& rng) {
  cv::Mat m = fill(bgr(225, 222, 210));
  add_mottle(m, rng, 6, 0.04);
  add_grain(m, rng, 3.0);
  return m;
}

cv::Mat wall_brick(Rng& rng) {
  cv::Mat m = fill(bgr(200, 195, 185));  // mortar
  const int bh = kSize / 8, bw = kSize / 4;
  for (int r = 0; r < 8; ++r)
    for (int c = -1; c < 5; ++c) {
      const cv::Rect b(c * bw + (r % 2) * bw / 2 + 2, r * bh + 2, bw - 4, bh - 4);
      cv::rectangle(m, b, jitter(bgr(160, 70, 50), rng, 20.0), cv::FILLED);
    }
  add_grain(m, rng, 6.0);
  return m;
}

using Maker = cv::Mat (*)(Rng&);
const std::map<std::string, Maker>& makers() {
  static const std::map<std::string, Maker> kMakers = {
      {"cardboard", cardboard},     {"wood", wood},           {"plain_plastic", plain_plastic},
      {"fabric", fabric},           {"paper_stack", paper_stack}, {"metal", metal},
      {"floor_carpet", floor_carpet}, {"floor_wood", floor_wood}, {"floor_tiles", floor_tiles},
      {"wall_paint", wall_paint},   {"wall_brick", wall_brick},
  };
  return kMakers;
}

}  // namespace

const std::vector<std::string>& material_texture_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v;
    for (const auto& [name, maker] : makers()) v.push_back(name);
    return v;
  }();
  return kNames;
}

cv::Mat make_material_texture(const std::string& name, Rng& rng) {
  const auto it = makers().find(name);
  return it == makers().end() ? cv::Mat() : it->second(rng);
}

}  // namespace smartobj::sim::textures

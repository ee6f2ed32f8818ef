#include "sim/textures/smart_textures.hpp"

#include <algorithm>
#include <map>

#include <opencv2/imgproc.hpp>

namespace smartobj::sim::textures {
namespace {

constexpr int S = kSmartTextureSize;
using Recipe = void (*)(cv::Mat&, Rng&, const Palette&);


void mug(cv::Mat& m, Rng& rng, const Palette& p) {
  draw_stripes(m, {0, 0, S, S}, 96, 18, p.primary, false);
  draw_logo(m, rng, {S / 3, S / 2}, 90, p);
  draw_title(m, rng, {S / 2 + 10, S / 2 - 60, S / 2 - 20, 70}, p.ink, 5);
  draw_text_block(m, rng, {S / 2 + 10, S / 2 + 20, S / 2 - 20, 90}, p.secondary, 0.5);
}

void book(cv::Mat& m, Rng& rng, const Palette& p) {
  cv::rectangle(m, {0, 0, 48, S}, p.primary, cv::FILLED);  // spine
  draw_title(m, rng, {60, 30, S - 80, 90}, p.ink, 6);
  draw_blobs(m, rng, {70, 140, S - 100, 200}, 14, 10, 45, p);
  draw_text_block(m, rng, {60, 360, S - 80, 120}, p.ink, 0.55);
  draw_stripes(m, {0, 0, 48, S}, 40, 6, p.accent, false);
}

void cereal_box(cv::Mat& m, Rng& rng, const Palette& p) {
  draw_title(m, rng, {20, 10, S - 40, 110}, p.primary, 6);
  cv::Mat bowl = m(cv::Rect(60, 140, S - 120, 220));
  draw_blobs(m, rng, {60, 160, S - 120, 200}, 40, 6, 22, p);
  cv::ellipse(bowl, {bowl.cols / 2, bowl.rows - 40}, {bowl.cols / 2 - 10, 60}, 0, 0, 180, p.ink, cv::FILLED,
              cv::LINE_AA);
  draw_logo(m, rng, {S - 80, S - 80}, 55, p);
  draw_text_block(m, rng, {20, 380, S - 170, 120}, p.ink, 0.45);
}

void phone(cv::Mat& m, Rng& rng, const Palette& p) {
  cv::rectangle(m, {40, 40, S - 80, S - 80}, p.primary, cv::FILLED);  // screen
  for (int r = 0; r < 5; ++r)  // app icon grid
    for (int c = 0; c < 4; ++c) {
      const cv::Rect icon(70 + c * 100, 70 + r * 80, 60, 55);
      cv::rectangle(m, icon, pick(p, rng), cv::FILLED);
      draw_title(m, rng, icon, p.base, 1);
    }
  draw_text_block(m, rng, {50, S - 70, S - 100, 30}, p.base, 0.5);
}

void teapot(cv::Mat& m, Rng& rng, const Palette& p) {
  for (int i = 0; i < 3; ++i) {  // floral bands
    const int y = 60 + i * 170;
    draw_stripes(m, {0, y - 30, S, 8}, S, 8, p.primary, false);
    for (int k = 0; k < 6; ++k) draw_logo(m, rng, {40 + k * 86, y + 20}, 30, p);
  }
  draw_scribbles(m, rng, {0, 0, S, S}, 120, 25, p.secondary, 2);
}

void toy_car(cv::Mat& m, Rng& rng, const Palette& p) {
  draw_checker(m, {0, 0, S, 80}, 40, p.ink, p.base);
  draw_checker(m, {0, S - 80, S, 80}, 40, p.ink, p.base);
  draw_title(m, rng, {30, 100, S - 60, 120}, p.primary, 3);
  for (int i = 0; i < 2; ++i) cv::circle(m, {130 + i * 250, 330}, 60, p.ink, cv::FILLED, cv::LINE_AA);
  for (int i = 0; i < 2; ++i) cv::circle(m, {130 + i * 250, 330}, 25, p.accent, cv::FILLED, cv::LINE_AA);
  draw_text_block(m, rng, {30, 230, S - 60, 40}, p.secondary, 0.6, 2);
}

void laptop(cv::Mat& m, Rng& rng, const Palette& p) {
  draw_logo(m, rng, {S / 2, S / 2 - 40}, 110, p);
  for (int i = 0; i < 8; ++i) {  // stickers
    const cv::Rect r(20 + static_cast<int>(rng.uniform_int(S - 120)), 20 + static_cast<int>(rng.uniform_int(S - 100)),
                     60 + static_cast<int>(rng.uniform_int(40)), 40 + static_cast<int>(rng.uniform_int(30)));
    cv::rectangle(m, r, pick(p, rng), cv::FILLED);
    draw_title(m, rng, r, p.base, 3);
  }
  draw_text_block(m, rng, {40, S - 90, S - 80, 70}, p.ink, 0.5);
}

void vase(cv::Mat& m, Rng& rng, const Palette& p) {
  for (int i = 0; i < 8; ++i) {  // zig-zag bands
    std::vector<cv::Point> zig;
    const int y = 30 + i * 62;
    for (int x = 0; x <= S; x += 32) zig.emplace_back(x, y + ((x / 32) % 2) * 24);
    cv::polylines(m, zig, false, i % 2 ? p.primary : p.secondary, 7, cv::LINE_AA);
  }
  draw_blobs(m, rng, {0, 0, S, S}, 30, 8, 20, p);
}

void shoe_box(cv::Mat& m, Rng& rng, const Palette& p) {
  cv::rectangle(m, {0, 0, S, 140}, p.primary, cv::FILLED);
  draw_title(m, rng, {20, 20, S - 40, 100}, p.base, 4);
  draw_logo(m, rng, {120, 300}, 85, p);
  draw_text_block(m, rng, {240, 190, S - 260, 200}, p.ink, 0.5);
  draw_barcode(m, rng, {250, 410, 230, 80});
}

// A printed label all the way round between two metal rims. A can 0.12-0.16 m across is 30-40 px wide in
// the default camera's frames from the 1.5 m search radius and shows half its label at a time, from any
// side: each quarter carries its own bold, high-contrast motif on the cream label (a label on one side
// only is unrecognisable from the others; bench/recognition/README.md, "Every design at one size").
void tin_can(cv::Mat& m, Rng& rng, const Palette& p) {
  cv::rectangle(m, {0, 56, S, S - 112}, p.secondary, cv::FILLED);  // the label; the base shows as rims
  for (int q = 0; q < 4; ++q) {
    const int x0 = q * S / 4, w = S / 4;
    switch (q) {
      case 0:
        draw_title(m, rng, {x0 + 8, 80, w - 16, 110}, p.primary, 3);
        draw_text_block(m, rng, {x0 + 8, 220, w - 16, 200}, p.ink, 0.7, 2);
        break;
      case 1:
        draw_logo(m, rng, {x0 + w / 2, 180}, 54, p);
        draw_stripes(m, {x0, 300, w, 120}, 40, 16, p.accent, true);
        break;
      case 2:
        draw_blobs(m, rng, {x0 + 4, 70, w - 8, 220}, 9, 12, 30, p);
        draw_title(m, rng, {x0 + 8, 320, w - 16, 100}, p.ink, 3);
        break;
      default:
        draw_barcode(m, rng, {x0 + 14, 90, w - 28, 150});
        draw_text_block(m, rng, {x0 + 8, 270, w - 16, 150}, p.primary, 0.7, 2);
    }
  }
}

void board_game(cv::Mat& m, Rng& rng, const Palette& p) {
  draw_checker(m, {56, 56, 400, 400}, 50, p.primary, p.base);
  cv::rectangle(m, {0, 0, S, S}, p.secondary, 40);
  draw_blobs(m, rng, {56, 56, 400, 400}, 16, 12, 18, p);
  draw_title(m, rng, {130, 200, 250, 110}, p.ink, 4);
}

// A terracotta pot with a printed label band. The texture is wrapped once around a pot as wide as it is
// tall, so the robot sees half its width squeezed into the pot's diameter at 1-2 m (about 100 x 50 px):
// every shape is bold, with strong grey-level edges. The first design (thin-outlined leaves 22 grey levels
// from the pot) blurred into the terracotta in every frame and was never recognised (bench/mission).
void plant_pot(cv::Mat& m, Rng& rng, const Palette& p) {
  draw_stripes(m, {0, 0, S, 50}, S, 50, p.secondary, false);  // rims
  draw_stripes(m, {0, S - 50, S, 50}, S, 50, p.secondary, false);
  cv::rectangle(m, {0, 170, S, 180}, p.accent, cv::FILLED);  // label band, all the way round
  for (int q = 0; q < 4; ++q) {  // a quarter of the band faces the camera at a time: each its own motif
    const int x0 = q * S / 4;
    if (q % 2 == 0) {
      draw_title(m, rng, {x0 + 8, 185, S / 4 - 16, 80}, p.ink, 3);
      draw_text_block(m, rng, {x0 + 8, 280, S / 4 - 16, 55}, p.secondary, 0.7, 2);
    } else {
      draw_logo(m, rng, {x0 + S / 8, 260}, 58, p);
    }
  }
  for (int i = 0; i < 12; ++i) {  // upright leaves above and below the band
    const bool above = i % 2 == 0;
    const cv::Point c(static_cast<int>(rng.uniform_int(S)), (above ? 60 : 360) + static_cast<int>(rng.uniform_int(90)));
    const double angle = 90.0 + rng.uniform(-30.0, 30.0);
    cv::ellipse(m, c, {42, 16}, angle, 0, 360, p.primary, cv::FILLED, cv::LINE_AA);
    cv::ellipse(m, c, {42, 16}, angle, 0, 360, p.ink, 5, cv::LINE_AA);
    cv::line(m, c - cv::Point(0, 30), c + cv::Point(0, 30), p.ink, 3, cv::LINE_AA);
  }
}

struct Type {
  Palette palette;
  Recipe recipe;
};

const std::map<std::string, Type>& types() {
  static const std::map<std::string, Type> kTypes = {
      {"mug", {{bgr(245, 242, 235), bgr(200, 30, 40), bgr(30, 60, 160), bgr(240, 180, 20), bgr(20, 20, 20)}, mug}},
      {"book", {{bgr(30, 70, 140), bgr(220, 190, 60), bgr(240, 240, 230), bgr(200, 50, 50), bgr(250, 250, 250)}, book}},
      {"cereal_box", {{bgr(250, 200, 40), bgr(200, 20, 30), bgr(120, 70, 30), bgr(40, 120, 200), bgr(30, 30, 30)}, cereal_box}},
      {"phone", {{bgr(25, 25, 30), bgr(40, 90, 170), bgr(90, 200, 120), bgr(240, 120, 40), bgr(230, 230, 230)}, phone}},
      {"teapot", {{bgr(235, 235, 245), bgr(40, 70, 170), bgr(110, 150, 210), bgr(210, 60, 90), bgr(30, 40, 90)}, teapot}},
      {"toy_car", {{bgr(240, 240, 240), bgr(220, 30, 30), bgr(30, 30, 200), bgr(250, 210, 0), bgr(20, 20, 20)}, toy_car}},
      {"laptop", {{bgr(170, 175, 180), bgr(50, 50, 60), bgr(220, 90, 40), bgr(60, 180, 90), bgr(20, 20, 30)}, laptop}},
      {"vase", {{bgr(200, 120, 60), bgr(40, 30, 20), bgr(240, 220, 170), bgr(150, 40, 30), bgr(60, 40, 20)}, vase}},
      {"shoe_box", {{bgr(230, 120, 30), bgr(20, 20, 20), bgr(250, 250, 250), bgr(30, 150, 200), bgr(40, 40, 40)}, shoe_box}},
      {"tin_can", {{bgr(190, 195, 200), bgr(200, 30, 30), bgr(250, 240, 220), bgr(40, 140, 60), bgr(20, 20, 20)}, tin_can}},
      {"board_game", {{bgr(240, 230, 200), bgr(120, 40, 20), bgr(30, 100, 50), bgr(220, 40, 40), bgr(20, 20, 60)}, board_game}},
      {"plant_pot", {{bgr(180, 90, 50), bgr(50, 140, 50), bgr(120, 60, 30), bgr(240, 200, 60), bgr(20, 60, 20)}, plant_pot}},
  };
  return kTypes;
}

cv::Mat blank(const Palette& p) { return cv::Mat(S, S, CV_8UC3, p.base); }

}  // namespace

const std::vector<std::string>& smart_texture_types() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> v;
    for (const auto& [name, type] : types()) v.push_back(name);
    return v;
  }();
  return kNames;
}

cv::Mat make_smart_texture(const std::string& type, Rng& rng) {
  const auto it = types().find(type);
  if (it == types().end()) return {};
  cv::Mat m = blank(it->second.palette);
  it->second.recipe(m, rng, it->second.palette);
  add_grain(m, rng, 3.0);
  return m;
}

// Same palette and the same broad layout (a band, a round emblem, a title, small print), but every
// glyph, emblem and pattern differs: globally similar, locally different.
cv::Mat make_lookalike_texture(const std::string& type, Rng& rng) {
  const auto it = types().find(type);
  if (it == types().end()) return {};
  const Palette& p = it->second.palette;
  cv::Mat m = blank(p);
  draw_stripes(m, {0, 0, S, S}, 150, 22, p.primary, true);
  draw_blobs(m, rng, {0, 0, S, S}, 10, 20, 50, p);
  draw_logo(m, rng, {S - 140, S / 2}, 80, p);
  draw_title(m, rng, {20, 40, S - 40, 100}, p.ink, 5);
  draw_text_block(m, rng, {20, S - 140, S / 2, 120}, p.secondary, 0.5);
  add_grain(m, rng, 3.0);
  return m;
}

}  // namespace smartobj::sim::textures

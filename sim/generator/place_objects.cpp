#include "sim/generator/place_objects.hpp"

#include <array>
#include <map>
#include <string>

#include "sim/generator/placement.hpp"

namespace smartobj::sim::generator {

namespace {

struct Shape {
  const char* texture;
  bool cylinder;
  double size_x_m, size_y_m, height_m;
};
// Sizes like the office's objects: about 0.1-0.35 m across, 0.2-0.4 m tall, so the camera finds their
// texture from the 1.3-1.5 m stand-off.
constexpr std::array<Shape, kSmartTextures> kSmart{{{"board_game", false, 0.35, 0.07, 0.3},
                                                     {"book", false, 0.06, 0.25, 0.32},
                                                     {"cereal_box", false, 0.1, 0.3, 0.4},
                                                     {"laptop", false, 0.24, 0.34, 0.22},
                                                     {"mug", true, 0.22, 0.22, 0.26},
                                                     {"phone", false, 0.12, 0.12, 0.22},
                                                     {"plant_pot", true, 0.3, 0.3, 0.32},
                                                     {"shoe_box", false, 0.2, 0.35, 0.2},
                                                     {"teapot", true, 0.24, 0.24, 0.26},
                                                     {"tin_can", true, 0.16, 0.16, 0.24},
                                                     {"toy_car", false, 0.34, 0.18, 0.18},
                                                     {"vase", true, 0.16, 0.16, 0.36}}};
struct Dummy {
  const char* name;
  Shape shape;
};
constexpr std::array<Dummy, 6> kDummies{{{"carton", {"cardboard", false, 0.4, 0.3, 0.3}},
                                         {"crate", {"wood", false, 0.4, 0.4, 0.4}},
                                         {"bin", {"plain_plastic", true, 0.3, 0.3, 0.4}},
                                         {"paper_stack", {"paper_stack", false, 0.3, 0.22, 0.1}},
                                         {"cushion", {"fabric", false, 0.45, 0.45, 0.15}},
                                         {"metal_box", {"metal", false, 0.3, 0.3, 0.3}}}};

constexpr double kTopMarginM = 0.03;  // from a furniture top's edge
constexpr double kItemGapM = 0.05;    // between two objects on one top
constexpr double kFloorGapM = 0.1;    // between an object on the floor and anything else there

bool on_top(Building& b, Item& item, double sx, double sy, core::common::Rng& rng) {
  const Piece& p = b.furniture[rng.uniform_int(b.furniture.size())];
  const Rect top = p.footprint.grown(-kTopMarginM);
  if (top.width() < sx || top.depth() < sy) return false;
  Rect r;
  r.x0 = round_cm(rng.uniform(top.x0, top.x1 - sx));
  r.y0 = round_cm(rng.uniform(top.y0, top.y1 - sy));
  r.x1 = round_cm(r.x0 + sx);
  r.y1 = round_cm(r.y0 + sy);
  if (!top.contains(r)) return false;
  for (const Item& o : b.objects)
    if (o.base_z_m == p.height_m && o.footprint.gap(r) < kItemGapM) return false;
  item.footprint = r;
  item.base_z_m = p.height_m;
  return true;
}

bool on_floor(Building& b, Item& item, double sx, double sy, const std::vector<Rect>& zones, core::common::Rng& rng) {
  const Rect floor = usable(b.rooms[rng.uniform_int(b.rooms.size())]);
  const int side = static_cast<int>(rng.uniform_int(4));
  // against_side takes the length along the wall: a box keeps its own x along the world's x.
  const Rect r = side < 2 ? against_side(floor, side, sx, sy, 0.03, rng) : against_side(floor, side, sy, sx, 0.03, rng);
  if (!floor.contains(r) || !clear_of(r, zones)) return false;
  for (const Piece& p : b.furniture)
    if (p.footprint.gap(r) < kFloorGapM) return false;
  for (const Item& o : b.objects)
    if (o.base_z_m == 0 && o.footprint.gap(r) < kFloorGapM) return false;
  item.footprint = r;
  item.base_z_m = 0;
  return true;
}

bool place(Building& b, Item item, const Shape& s, double top_share, const std::vector<Rect>& zones, core::common::Rng& rng) {
  item.cylinder = s.cylinder;
  item.height_m = s.height_m;
  item.texture = s.texture;
  for (int attempt = 0; attempt < 80; ++attempt) {
    const bool turned = !s.cylinder && rng.bernoulli(0.5);
    const double sx = turned ? s.size_y_m : s.size_x_m, sy = turned ? s.size_x_m : s.size_y_m;
    const bool placed = (!b.furniture.empty() && rng.bernoulli(top_share)) ? on_top(b, item, sx, sy, rng)
                                                                           : on_floor(b, item, sx, sy, zones, rng);
    if (placed) {
      b.objects.push_back(item);
      return true;
    }
  }
  return false;
}

}  // namespace

bool place_objects(Building& b, int smart, int dummies, core::common::Rng& rng) {
  const std::vector<Rect> zones = door_zones(b.doors);
  // A seeded shuffle of the smart textures, used in that order; past the twelfth, variants of them (the same
  // design with other glyphs, which the recogniser tells apart).
  std::array<int, kSmartTextures> order{};
  for (int i = 0; i < kSmartTextures; ++i) order[i] = i;
  for (int i = kSmartTextures - 1; i > 0; --i) std::swap(order[i], order[rng.uniform_int(static_cast<std::uint64_t>(i) + 1)]);
  for (int m = 0; m < smart; ++m) {
    const Shape& s = kSmart[order[m % kSmartTextures]];
    Item item;
    item.texture_variant = m / kSmartTextures;
    item.name = item.texture_variant ? std::string(s.texture) + "_" + std::to_string(item.texture_variant) : s.texture;
    item.mote_id = m + 1;
    if (!place(b, item, s, 0.6, zones, rng)) return false;
  }
  // About one look-alike per three smart objects (the office has two for eight): the recogniser's hard negatives.
  const int lookalikes = std::min(dummies, std::max(1, smart / 3));
  for (int k = 0; k < lookalikes; ++k) {
    Shape s = kSmart[order[k % kSmartTextures]];
    const std::string texture = std::string(s.texture) + "_lookalike";
    s.texture = texture.c_str();
    Item item;
    item.texture_variant = k / kSmartTextures;
    item.name = item.texture_variant ? texture + "_" + std::to_string(item.texture_variant) : texture;
    if (!place(b, item, s, 0.5, zones, rng)) return false;
  }
  std::map<std::string, int> counts;
  for (int k = lookalikes; k < dummies; ++k) {
    const Dummy& d = kDummies[rng.uniform_int(kDummies.size())];
    Item item;
    item.name = std::string(d.name) + "_" + std::to_string(++counts[d.name]);
    if (!place(b, item, d.shape, 0.4, zones, rng)) return false;
  }
  return true;
}

}  // namespace smartobj::sim::generator

#include "sim/generator/place_furniture.hpp"

#include <array>
#include <map>
#include <string>

#include "sim/generator/placement.hpp"

namespace smartobj::sim::generator {

namespace {

struct Kind {
  const char* name;
  double length_m, depth_m, height_m;
  bool free_standing;  // may stand in the middle of a room
};
constexpr std::array<Kind, 5> kKinds{{{"desk", 1.4, 0.7, 0.75, false},
                                      {"table", 0.8, 0.8, 0.75, true},
                                      {"low_table", 1.0, 0.5, 0.45, true},
                                      {"shelf", 1.0, 0.4, 0.9, false},
                                      {"cabinet", 1.2, 0.45, 0.9, false}}};
constexpr double kPassM = 0.8;  // between two pieces, and around a free-standing one: the robot needs 0.64 m

bool fits(const Rect& r, const Rect& floor, const Building& b, const std::vector<Rect>& zones) {
  if (!floor.contains(r) || !clear_of(r, zones)) return false;
  for (const Piece& p : b.furniture)
    if (p.footprint.gap(r) < kPassM) return false;
  return true;
}

}  // namespace

void place_furniture(Building& b, core::common::Rng& rng) {
  const std::vector<Rect> zones = door_zones(b.doors);
  std::map<std::string, int> counts;
  for (const Rect& room : b.rooms) {
    const Rect floor = usable(room);
    const int n = std::clamp(static_cast<int>(std::lround(room.width() * room.depth() / 8.0)), 1, 4);
    for (int k = 0; k < n; ++k) {
      const Kind& kind = kKinds[rng.uniform_int(kKinds.size())];
      const bool in_middle = kind.free_standing && rng.bernoulli(0.3);
      for (int attempt = 0; attempt < 40; ++attempt) {
        Rect r;
        if (in_middle) {
          const Rect middle = floor.grown(-kPassM);
          const bool turned = rng.bernoulli(0.5);
          const double sx = turned ? kind.depth_m : kind.length_m, sy = turned ? kind.length_m : kind.depth_m;
          if (middle.width() < sx || middle.depth() < sy) break;
          r.x0 = round_cm(rng.uniform(middle.x0, middle.x1 - sx));
          r.y0 = round_cm(rng.uniform(middle.y0, middle.y1 - sy));
          r.x1 = round_cm(r.x0 + sx);
          r.y1 = round_cm(r.y0 + sy);
        } else {
          r = against_side(floor, static_cast<int>(rng.uniform_int(4)), kind.length_m, kind.depth_m, 0.0, rng);
        }
        if (!fits(r, floor, b, zones)) continue;
        b.furniture.push_back({std::string(kind.name) + "_" + std::to_string(++counts[kind.name]), r, kind.height_m, "wood"});
        break;
      }
    }
  }
}

}  // namespace smartobj::sim::generator

#include "sim/generator/floor_partition.hpp"

#include <array>
#include <numeric>
#include <string>

namespace smartobj::sim::generator {

namespace {

double snap(double v, double step = 0.05) { return round_cm(std::round(v / step) * step); }

struct WallKind {
  const char* material;
  double thickness_m;
};
// Interior walls: mostly drywall, some brick, some glass (the radio loses 4, 8 and 2 dB through them).
constexpr std::array<WallKind, 4> kInterior{{{"drywall", 0.1}, {"drywall", 0.1}, {"brick", 0.15}, {"glass", 0.06}}};

// A cut at `s` across `r` (a wall at x = s when `vertical`) must not end in a door of the walls it meets.
bool clear_of_doors(const Rect& r, bool vertical, double s, const std::vector<Door>& doors) {
  for (const Door& d : doors) {
    // The walls a vertical cut meets run along x, at y = r.y0 and y = r.y1.
    if (d.along_x != vertical) continue;
    const double lo = vertical ? r.y0 : r.x0, hi = vertical ? r.y1 : r.x1;
    if (std::abs(d.at - lo) > 1e-6 && std::abs(d.at - hi) > 1e-6) continue;
    if (s > d.from - kDoorEndGapM && s < d.to + kDoorEndGapM) return false;
  }
  return true;
}

bool try_cut(Partition& p, std::size_t index, bool vertical, core::common::Rng& rng) {
  const Rect r = p.rooms[index];
  const double lo = (vertical ? r.x0 : r.y0) + kMinRoomM, hi = (vertical ? r.x1 : r.y1) - kMinRoomM;
  if (hi < lo) return false;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const double s = std::clamp(snap(rng.uniform(lo, hi)), lo, hi);
    if (!clear_of_doors(r, vertical, s, p.doors)) continue;
    const double a = vertical ? r.y0 : r.x0, b = vertical ? r.y1 : r.x1;
    const double from = std::clamp(snap(rng.uniform(a + kDoorEndGapM, b - kDoorEndGapM - kDoorWidthM)),
                                   a + kDoorEndGapM, b - kDoorEndGapM - kDoorWidthM);
    const double to = round_cm(from + kDoorWidthM);
    const WallKind kind = kInterior[rng.uniform_int(kInterior.size())];
    auto at = [&](double along) { return vertical ? Point2D{s, along} : Point2D{along, s}; };
    p.walls.push_back({at(a), at(from), kind.thickness_m, kind.material});
    p.walls.push_back({at(to), at(b), kind.thickness_m, kind.material});
    p.doors.push_back({!vertical, s, from, to});
    Rect first = r, second = r;
    (vertical ? first.x1 : first.y1) = s;
    (vertical ? second.x0 : second.y0) = s;
    p.rooms[index] = first;
    p.rooms.insert(p.rooms.begin() + static_cast<std::ptrdiff_t>(index) + 1, second);
    return true;
  }
  return false;
}

}  // namespace

std::optional<Partition> partition_floor(const Rect& outer, int rooms, core::common::Rng& rng) {
  Partition p;
  p.rooms.push_back(outer);
  while (static_cast<int>(p.rooms.size()) < rooms) {
    // Largest room first (ties: the earlier one), so rooms come out of similar size.
    std::vector<std::size_t> order(p.rooms.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
      return p.rooms[i].width() * p.rooms[i].depth() > p.rooms[j].width() * p.rooms[j].depth();
    });
    bool cut = false;
    for (std::size_t i : order) {
      const bool wide = p.rooms[i].width() >= p.rooms[i].depth();
      if (try_cut(p, i, wide, rng) || try_cut(p, i, !wide, rng)) {
        cut = true;
        break;
      }
    }
    if (!cut) return std::nullopt;
  }
  return p;
}

}  // namespace smartobj::sim::generator

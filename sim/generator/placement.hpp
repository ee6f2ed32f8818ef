#pragma once
// What furniture and object placement share: a room's usable floor, the keep-out zones of the doors, and a
// rectangle set against one of a room's sides.
#include <vector>

#include "core/common/rng.hpp"
#include "sim/generator/building.hpp"

namespace smartobj::sim::generator {

inline constexpr double kWallClearM = 0.12;    // from a wall's centre line to what stands against it (half 0.2 + 0.02)
inline constexpr double kDoorKeepSideM = 0.3;  // a door's keep-out zone: this much wider than the door on each side
inline constexpr double kDoorKeepDepthM = 1.1; // and this deep on each side of the wall

// The floor of `room` that things may stand on: inside the faces of its walls.
inline Rect usable(const Rect& room) { return room.grown(-kWallClearM); }

inline std::vector<Rect> door_zones(const std::vector<Door>& doors) {
  std::vector<Rect> zones;
  for (const Door& d : doors)
    zones.push_back(d.along_x ? Rect{d.from - kDoorKeepSideM, d.at - kDoorKeepDepthM, d.to + kDoorKeepSideM, d.at + kDoorKeepDepthM}
                              : Rect{d.at - kDoorKeepDepthM, d.from - kDoorKeepSideM, d.at + kDoorKeepDepthM, d.to + kDoorKeepSideM});
  return zones;
}

inline bool clear_of(const Rect& r, const std::vector<Rect>& zones) {
  for (const Rect& z : zones)
    if (r.overlaps(z)) return false;
  return true;
}

// A `length` x `depth` rectangle with its long side against side `side` (0 south, 1 north, 2 west, 3 east) of
// `floor`, `gap` off it, at a random place along it; centimetre coordinates.
inline Rect against_side(const Rect& floor, int side, double length, double depth, double gap, core::common::Rng& rng) {
  const bool along_x = side < 2;
  const double lo = (along_x ? floor.x0 : floor.y0) + length / 2, hi = (along_x ? floor.x1 : floor.y1) - length / 2;
  const double c = round_cm(hi > lo ? rng.uniform(lo, hi) : (lo + hi) / 2);
  Rect r;
  if (along_x) {
    r.x0 = round_cm(c - length / 2);
    r.x1 = round_cm(r.x0 + length);
    r.y0 = side == 0 ? round_cm(floor.y0 + gap) : round_cm(floor.y1 - gap - depth);
    r.y1 = round_cm(r.y0 + depth);
  } else {
    r.y0 = round_cm(c - length / 2);
    r.y1 = round_cm(r.y0 + length);
    r.x0 = side == 2 ? round_cm(floor.x0 + gap) : round_cm(floor.x1 - gap - depth);
    r.x1 = round_cm(r.x0 + depth);
  }
  return r;
}

}  // namespace smartobj::sim::generator

#pragma once
// Rooms from a seeded recursive partition of the floor: the largest room is cut across its longer side by an
// interior wall with one door, so the rooms form a tree of doors and every room is reachable from every other.
#include <optional>

#include "core/common/rng.hpp"
#include "sim/generator/building.hpp"

namespace smartobj::sim::generator {

inline constexpr double kMinRoomM = 2.4;      // least side of a room
inline constexpr double kDoorWidthM = 1.2;    // the robot (0.44 x 0.38 m) plans with 0.32-0.35 m clearance
inline constexpr double kDoorEndGapM = 0.5;   // least wall left between a door and the wall's end
inline constexpr double kOuterThicknessM = 0.2;

struct Partition {
  std::vector<Rect> rooms;
  std::vector<WallSegment> walls;  // interior walls only, a door leaving two segments
  std::vector<Door> doors;
};

// `rooms` rooms of `outer` (wall centre lines), or nullopt when this draw found no cut that keeps every room
// at least kMinRoomM wide and every wall's end clear of the doors it meets.
std::optional<Partition> partition_floor(const Rect& outer, int rooms, core::common::Rng& rng);

}  // namespace smartobj::sim::generator

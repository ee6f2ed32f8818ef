#pragma once
// "outside world.bounds (0, 0) .. (10, 8)": a message about a place outside the building says where the building
// ends, so the reader sees which side and by how much without opening the file.
#include <string>

#include "sim/scenario/point_text.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::scenario {

inline std::string outside_bounds_text(const Bounds& b) {
  return "outside world.bounds " + point_text(b.min) + " .. " + point_text(b.max);
}

}  // namespace smartobj::sim::scenario

#pragma once
// Furniture: desks, tables, low tables, shelves and cabinets, mostly against walls, never in a door's way,
// far enough apart for the robot to pass between them.
#include "core/common/rng.hpp"
#include "sim/generator/building.hpp"

namespace smartobj::sim::generator {

// Adds to b.furniture; a piece that finds no place in its room is left out.
void place_furniture(Building& b, core::common::Rng& rng);

}  // namespace smartobj::sim::generator

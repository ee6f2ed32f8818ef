#pragma once
// Smart objects (one per distinct built-in smart texture, mote ids 1..M) and dummies (built-in material textures
// and look-alikes of some smart objects), on furniture tops or on the floor against a wall.
#include "core/common/rng.hpp"
#include "sim/generator/building.hpp"

namespace smartobj::sim::generator {

// The built-in smart textures (assets/README.md): an object's name is its texture's.
inline constexpr int kSmartTextures = 12;

// Adds `smart` smart objects and `dummies` dummies to b.objects; false when one found no place.
bool place_objects(Building& b, int smart, int dummies, core::common::Rng& rng);

}  // namespace smartobj::sim::generator

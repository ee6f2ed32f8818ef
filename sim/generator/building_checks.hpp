#pragma once
// The geometric checks every generated building must pass, independent of how it was built: nothing overlaps a
// wall (with its thickness) or another piece of furniture, nothing leaves the bounds, every object stands on the
// floor or inside a furniture top of its base height, the start is free, every free cell is reachable from the
// start at the mission planner's clearance, and every object is seen from reachable floor near it.
#include <string>
#include <vector>

#include "sim/generator/building.hpp"

namespace smartobj::sim::generator {

struct CheckOptions {
  double clearance_m = 0.35;     // the mission plans with about this clearance (sim/cosim/mission_setup.cpp: 0.32)
  double robot_radius_m = 0.29;  // half the diagonal of the 0.44 x 0.38 m body
  double view_range_m = 1.5;     // an object needs reachable floor this near with a clear line of sight
  double cell_m = 0.1;           // grid of the reachability flood fill
};

// Every problem found, each naming the element and where; empty when the building is valid.
std::vector<std::string> check_building(const Building& b, const CheckOptions& options = {});

}  // namespace smartobj::sim::generator

#pragma once
// Floor plans shared by the robot tests.
#include "core/robot/floor_plan.hpp"

namespace smartobj::core::robot::test {

// A 6 x 4 m room cut in two by a wall at x = 3 with a door between y = 1.5 and 2.5.
inline FloorPlan room_with_door() {
  FloorPlan plan;
  plan.min = {0, 0};
  plan.max = {6, 4};
  plan.walls = {{{0, 0}, {6, 0}, 0.2}, {{6, 0}, {6, 4}, 0.2}, {{6, 4}, {0, 4}, 0.2}, {{0, 4}, {0, 0}, 0.2},
                {{3, 0}, {3, 1.5}, 0.1}, {{3, 2.5}, {3, 4}, 0.1}};
  return plan;
}

}  // namespace smartobj::core::robot::test

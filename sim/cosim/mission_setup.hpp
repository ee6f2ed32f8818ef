#pragma once
// What the mission is told at boot, from the scenario: the explorer's settings, the mission's section,
// the camera's mount and, when the scenario grants it, the floor plan (walls and furniture, not objects).
#include "core/robot/floor_plan.hpp"
#include "core/robot/mission_config.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

core::robot::FloorPlan floor_plan(const scenario::Scenario& s);
// Requires s.mission.
core::robot::MissionConfig mission_config(const scenario::Scenario& s);

}  // namespace smartobj::sim::cosim

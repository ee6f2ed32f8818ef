#pragma once
// What the robot's software is told at boot, derived from the scenario: its nominal geometry, its route,
// the environment's extent and its discovery and SLAM settings. Never the truth of the world.
#include "core/ranging/wall_loss_model.hpp"
#include "core/robot/explorer.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::cosim {

// The robot's own mote (the gateway) uses this address; scenario motes are 1..65534.
inline constexpr std::uint16_t kRobotMoteAddress = 0;

core::robot::ExplorerConfig explorer_config(const scenario::Scenario& s);

// The scenario's walls with their materials' losses, as the robot's filter knows them when slam.wall_losses
// is set: the same segments and losses the simulated radio uses (a surveyed plan, calibrated materials).
core::ranging::WallLossModel slam_walls(const scenario::Scenario& s);

}  // namespace smartobj::sim::cosim

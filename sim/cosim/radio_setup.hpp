#pragma once
// The radio side of a co-simulation: the medium with the scenario's walls, the robot's gateway mote
// riding on the robot, and one mote with its firmware on every smart object.
#include <memory>
#include <vector>

#include "core/mote/mote_firmware.hpp"
#include "core/ports/timer.hpp"
#include "sim/kernel/random_streams.hpp"
#include "sim/radio/medium.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::cosim {

// Each wall segment of the scenario, with its material's loss per crossing.
std::vector<radio::RadioWall> radio_walls(const scenario::Scenario& s);

struct SmartObjectMote {
  const scenario::SceneObject* object = nullptr;
  radio::RadioNode* node = nullptr;
  std::unique_ptr<core::mote::MoteFirmware> firmware;
  std::shared_ptr<core::common::Point2D> position;  // what the radio reads: moved with its object (sim/faults)
};

// Adds one node per smart object at its floor position (the channel model is planar) and starts its
// firmware. `blocks_for` gives the descriptor blocks the manufacturer stored in each mote.
std::vector<SmartObjectMote> add_object_motes(
    const scenario::Scenario& s, radio::Medium& medium, core::ports::Timer& timer,
    const kernel::RandomStreams& streams,
    const std::function<std::vector<core::mote::DescriptorBlock>(const scenario::SceneObject&)>& blocks_for);

// The gateway mote's position: the robot's true pose composed with the mote's mount.
radio::PositionProvider robot_mote_position(const world::World& world, const scenario::Mount& mount);

}  // namespace smartobj::sim::cosim

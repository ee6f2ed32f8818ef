#pragma once
// What the faults of a run act on: the parts of the co-simulation a building's faults reach (the world, the
// radio medium and its motes, the camera) and the run's event log. Built by sim/cosim/fault_setup.cpp.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/common/pose2d.hpp"
#include "core/mote/mote_firmware.hpp"
#include "core/ports/timer.hpp"
#include "sim/camera/camera_port.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/kernel/random_streams.hpp"
#include "sim/kernel/simulator.hpp"
#include "sim/output/event_log.hpp"
#include "sim/radio/medium.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::faults {

// A smart object's mote: its radio, the slot its firmware lives in (a power failure empties it, a reboot
// refills it) and the position the radio reads (moved with its object).
struct FaultMote {
  std::string name;  // the smart object's
  radio::RadioNode* node = nullptr;
  std::unique_ptr<core::mote::MoteFirmware>* firmware = nullptr;
  std::shared_ptr<core::common::Point2D> position;
};

struct FaultTargets {
  kernel::Simulator& sim;
  const kernel::RandomStreams& streams;
  core::ports::Timer& timer;  // the motes' timer (a rebooted firmware runs on it)
  world::World& world;
  radio::Medium& medium;
  camera::CameraPort* camera = nullptr;      // null without a mission
  camera::SimulatedCamera* renderer = nullptr;  // what the camera sees (objects moved); null without a mission
  std::vector<std::string> scene_object_names;  // of the renderer's objects, in its order
  std::vector<FaultMote> motes;
  output::EventLog& events;
  // The robot's own estimate of its pose (SLAM's): how far a fault throws it off, and for how long.
  std::function<core::common::Pose2D()> estimate;
  // Told of every object moved (its index in scenario.objects, its new pose), for the scoring; may be empty.
  std::function<void(std::size_t, const core::common::Pose2D&)> on_object_moved;
};

}  // namespace smartobj::sim::faults

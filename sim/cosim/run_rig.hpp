#pragma once
// The wiring of a run: the event queue, the world and its ports, the radio medium with the smart objects'
// motes, the camera (missions only) and the robot's core on those ports, a Mission or, when the scenario
// has none, an Explorer alone. Built from a scenario in one go; the parts hold references to one another.
#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <vector>

#include "core/robot/explorer.hpp"
#include "core/robot/mission.hpp"
#include "core/robot/robot_observer.hpp"
#include "sim/camera/camera_port.hpp"
#include "sim/camera/scene.hpp"
#include "sim/camera/simulated_camera.hpp"
#include "sim/cosim/cloud_progress.hpp"
#include "sim/cosim/radio_setup.hpp"
#include "sim/kernel/cost_meter.hpp"
#include "sim/kernel/kernel_timer.hpp"
#include "sim/kernel/random_streams.hpp"
#include "sim/kernel/simulator.hpp"
#include "sim/radio/medium.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/world/odometry_port.hpp"
#include "sim/world/world.hpp"

namespace smartobj::sim::cosim {

struct RunRig {
  // `scenario` (resolved: seed and duration applied) must outlive the rig. `progress` (may be null) is told
  // about descriptor clouds that have to be built.
  explicit RunRig(const scenario::Scenario& scenario, std::ostream* progress = nullptr);
  RunRig(const RunRig&) = delete;
  RunRig& operator=(const RunRig&) = delete;

  core::robot::Explorer& explorer() { return *explorer_ptr; }
  const core::robot::Explorer& explorer() const { return *explorer_ptr; }
  // Every report of the robot's core goes to `observer` (the mission's, or the lone explorer's).
  void observe_core(core::robot::RobotObserver* observer);
  void start_core();
  // The mission is done, or (without one) the route is.
  bool finished() const;
  std::size_t route_size() const;

  const scenario::Scenario& scenario;
  CloudProgress clouds;
  kernel::CostMeter costs;  // the run's cost breakdown; the kernel and the parts below report to it
  kernel::Simulator sim;
  kernel::RandomStreams streams;
  world::World world;
  kernel::KernelTimer timer;       // the robot's: its callbacks are the robot's logic
  kernel::KernelTimer mote_timer;  // the smart objects' firmware: part of the radio network
  world::OdometryPort odometry;
  radio::Medium medium;
  radio::RadioNode& robot_mote;
  std::optional<camera::Scene> scene;  // what the camera sees (missions only)
  std::vector<SmartObjectMote> object_motes;
  std::optional<camera::SimulatedCamera> cam;
  std::optional<camera::CameraPort> camera_port;
  std::unique_ptr<core::robot::Mission> mission;
  std::unique_ptr<core::robot::Explorer> explorer_only;
  core::robot::Explorer* explorer_ptr = nullptr;
};

}  // namespace smartobj::sim::cosim

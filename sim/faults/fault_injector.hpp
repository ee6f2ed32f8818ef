#pragma once
// The scenario's fault schedule (sim/scenario/fault_schedule.hpp) as kernel events: each fault begins at its
// at_s and, where it has one, ends at its until_s, acting on the world, the radio or the camera (FaultTargets),
// logged (category `fault`, sim/output/EVENTS.md) and counted (metrics.json's `faults`). A fault that draws
// (an interference burst's losses, a rebooted mote's firmware) draws from its own stream, named by the fault
// (fault_stream_names()).
#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/rng.hpp"
#include "sim/faults/fault_targets.hpp"
#include "sim/faults/pose_recovery.hpp"
#include "sim/scenario/scenario.hpp"

namespace smartobj::sim::faults {

class FaultInjector {
 public:
  // `scenario` and everything `targets` refers to must outlive the injector. Installs the radio's injected loss
  // when the schedule has a burst of interference.
  FaultInjector(const scenario::Scenario& scenario, FaultTargets targets);
  FaultInjector(const FaultInjector&) = delete;
  FaultInjector& operator=(const FaultInjector&) = delete;

  // Schedules every fault; once, before the run.
  void start();
  // metrics.json's `faults`: per kind how many were scheduled, began and ended, and per fault what it did.
  nlohmann::ordered_json metrics() const;

 private:
  struct State {
    core::common::Rng rng;
    bool began = false, ended = false;
    std::optional<double> began_s;
    std::size_t handle = 0;                // the world's slip patch or blockage
    double saved_tx_power_dbm = 0.0;       // tx_power: the level before
    core::mote::MoteConfig saved_config;   // mote_off, battery: the firmware to reboot
    double energy_at_start_j = 0.0;        // battery
    std::uint64_t frames_lost = 0;         // interference
    std::optional<PoseRecovery> recovery;  // kidnap, slippery_floor
  };

  void begin(std::size_t i);
  void end(std::size_t i);
  void log(std::size_t i, const char* type, nlohmann::ordered_json fields = nlohmann::ordered_json::object());
  FaultMote& mote(const std::string& name);
  std::uint16_t mote_id(const std::string& name) const;  // the address its events name it by
  void power_fail(std::size_t i);
  void reboot(std::size_t i);
  void check_battery(std::size_t i);
  bool lose_frame(core::common::Point2D at);
  void sample_pose();

  const scenario::Scenario& scenario_;
  FaultTargets t_;
  std::vector<State> state_;
};

}  // namespace smartobj::sim::faults

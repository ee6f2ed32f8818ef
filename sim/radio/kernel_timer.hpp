#pragma once
// core::ports::Timer on the simulator's event queue: how the motes' firmware and the robot's discovery get
// their clock in the co-simulation. (Generic; the lead may move it to sim/kernel or sim/cosim.)
#include <cstdint>
#include <unordered_map>

#include "core/ports/timer.hpp"
#include "sim/kernel/simulator.hpp"

namespace smartobj::sim::radio {

class KernelTimer final : public core::ports::Timer {
 public:
  explicit KernelTimer(kernel::Simulator& sim) : sim_(sim) {}
  core::common::Time now() const override { return sim_.now(); }
  core::ports::TimerHandle call_in(core::common::Time delay, std::function<void()> fn) override;
  void cancel(core::ports::TimerHandle handle) override;

 private:
  static std::uint64_t pack(kernel::EventId id) { return (std::uint64_t{id.slot} << 32) | id.generation; }
  kernel::Simulator& sim_;
};

}  // namespace smartobj::sim::radio

#pragma once
// The core's Timer port on the event kernel: the core's clock is the simulator's, its callbacks are
// events, charged to `cost` in the run's cost breakdown (the simulator's CostMeter, if it has one). A
// TimerHandle packs the EventId (slot, generation); the generation is never 0, so a live handle is never
// null, and a stale handle cancels nothing.
#include "core/ports/timer.hpp"
#include "sim/kernel/cost_meter.hpp"
#include "sim/kernel/simulator.hpp"

namespace smartobj::sim::kernel {

class KernelTimer final : public core::ports::Timer {
 public:
  explicit KernelTimer(Simulator& sim, Cost cost = Cost::kOther) : sim_(sim), cost_(cost) {}
  core::common::Time now() const override { return sim_.now(); }
  core::ports::TimerHandle call_in(core::common::Time delay, std::function<void()> fn) override {
    const EventId id = sim_.schedule_in(delay, [this, fn = std::move(fn)] {
      const CostMeter::Scope scope(sim_.cost_meter(), cost_);
      fn();
    });
    return {(static_cast<std::uint64_t>(id.slot) << 32) | id.generation};
  }
  void cancel(core::ports::TimerHandle handle) override {
    if (handle.is_null()) return;
    sim_.cancel({static_cast<std::uint32_t>(handle.value >> 32), static_cast<std::uint32_t>(handle.value)});
  }

 private:
  Simulator& sim_;
  Cost cost_;
};

}  // namespace smartobj::sim::kernel

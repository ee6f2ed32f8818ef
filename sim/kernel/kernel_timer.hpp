#pragma once
// The core's Timer port on the event kernel: the core's clock is the simulator's, its callbacks are
// events. A TimerHandle packs the EventId (slot, generation); the generation is never 0, so a live
// handle is never null, and a stale handle cancels nothing.
#include "core/ports/timer.hpp"
#include "sim/kernel/simulator.hpp"

namespace smartobj::sim::kernel {

class KernelTimer final : public core::ports::Timer {
 public:
  explicit KernelTimer(Simulator& sim) : sim_(sim) {}
  core::common::Time now() const override { return sim_.now(); }
  core::ports::TimerHandle call_in(core::common::Time delay, std::function<void()> fn) override {
    const EventId id = sim_.schedule_in(delay, std::move(fn));
    return {(static_cast<std::uint64_t>(id.slot) << 32) | id.generation};
  }
  void cancel(core::ports::TimerHandle handle) override {
    if (handle.is_null()) return;
    sim_.cancel({static_cast<std::uint32_t>(handle.value >> 32), static_cast<std::uint32_t>(handle.value)});
  }

 private:
  Simulator& sim_;
};

}  // namespace smartobj::sim::kernel

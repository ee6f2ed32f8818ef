#include "sim/radio/kernel_timer.hpp"

namespace smartobj::sim::radio {

core::ports::TimerHandle KernelTimer::call_in(core::common::Time delay, std::function<void()> fn) {
  // EventId (slot, generation) packs into the handle; generation is never 0, so the handle is never null.
  return {pack(sim_.schedule_in(delay, std::move(fn)))};
}

void KernelTimer::cancel(core::ports::TimerHandle handle) {
  if (handle.is_null()) return;
  sim_.cancel(kernel::EventId{static_cast<std::uint32_t>(handle.value >> 32),
                              static_cast<std::uint32_t>(handle.value & 0xFFFFFFFFU)});
}

}  // namespace smartobj::sim::radio

#pragma once
#include <cstdint>

namespace smartobj::sim::kernel {

// Handle to a scheduled event. It names a slot and the slot's generation at scheduling time, so it stays
// safe to hold after the event ran or was cancelled: the generation no longer matches and cancel is a no-op.
struct EventId {
  std::uint32_t slot = 0;
  std::uint32_t generation = 0;  // 0 never names a live event
  bool is_null() const { return generation == 0; }
  friend bool operator==(const EventId&, const EventId&) = default;
};

// Handle to a periodic task, with the same stale-safe semantics.
struct PeriodicId {
  std::uint32_t index = 0;
  std::uint32_t generation = 0;
  bool is_null() const { return generation == 0; }
  friend bool operator==(const PeriodicId&, const PeriodicId&) = default;
};

}  // namespace smartobj::sim::kernel

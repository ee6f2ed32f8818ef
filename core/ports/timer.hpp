#pragma once
// Timer port: the core's only clock. The host (simulator or real drivers) says what time it is and runs
// callbacks later; the core never reads a global or wall clock.
#include <cstdint>
#include <functional>

#include "core/common/time.hpp"

namespace smartobj::core::ports {

using core::common::Time;

struct TimerHandle {
  std::uint64_t value = 0;  // 0 is "no timer"
  bool is_null() const { return value == 0; }
};

class Timer {
 public:
  virtual ~Timer() = default;
  virtual Time now() const = 0;
  virtual TimerHandle call_in(Time delay, std::function<void()> fn) = 0;
  // Safe on a handle that already fired or was cancelled.
  virtual void cancel(TimerHandle handle) = 0;
};

}  // namespace smartobj::core::ports

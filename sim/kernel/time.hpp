#pragma once
// The simulator's clock type is the core's: int64 nanoseconds (core/common/time.hpp), so times cross the
// core/sim boundary without conversion. The helpers below make schedules read like the models they are.
#include "core/common/time.hpp"

namespace smartobj::sim::kernel {
using Time = core::common::Time;
namespace time_literals = core::common::time_literals;
}  // namespace smartobj::sim::kernel

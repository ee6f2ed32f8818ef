#pragma once
// How a host learns where the core's time goes without the core reading a clock: the core marks where its
// costly stages begin and end, the host (the simulator's cost breakdown) keeps the time. The port calls
// alone cannot tell these apart: SLAM and the vision run inside the core's own handlers.
#include <cstdint>

namespace smartobj::core::common {

enum class CoreWork : std::uint8_t { kSlam, kFeatureExtraction, kMatching, kFloorCompass };

class WorkMeter {
 public:
  virtual void begin(CoreWork work) = 0;
  virtual void end(CoreWork work) = 0;

 protected:
  ~WorkMeter() = default;
};

// Marks one stage for the scope's lifetime; a null meter marks nothing.
class WorkScope {
 public:
  WorkScope(WorkMeter* meter, CoreWork work) : meter_(meter), work_(work) {
    if (meter_) meter_->begin(work_);
  }
  ~WorkScope() {
    if (meter_) meter_->end(work_);
  }
  WorkScope(const WorkScope&) = delete;
  WorkScope& operator=(const WorkScope&) = delete;

 private:
  WorkMeter* meter_;
  CoreWork work_;
};

}  // namespace smartobj::core::common

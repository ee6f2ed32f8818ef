#pragma once
// Where a run's time goes: wall time and the run thread's CPU time per component of the co-simulation
// (timing.json's breakdown). Components nest (a radio delivery runs the robot's logic, which runs SLAM);
// a stack keeps the time exclusive, so the components add up to the run's time exactly, with `kOther`
// (the event kernel's own dispatch and anything outside a component) at the bottom.
//
// Cost: one steady_clock read per switch (about 0.15 us in this project's VM). The thread-CPU clock is far
// dearer there (about 8 us a read), so it is read once per window of at least kCpuWindow of wall time, and
// the window's CPU time is shared among the components in proportion to their wall time in that window:
// exact for a component that fills its windows (rendering, extraction), an estimate for microsecond work.
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/common/work_meter.hpp"

namespace smartobj::sim::kernel {

enum class Cost : std::uint8_t {
  kOther,
  kPhysics,
  kRadio,
  kSlam,
  kRendering,
  kSensorModel,
  kFeatureExtraction,
  kMatching,
  kFloorCompass,
  kMissionLogic,
  kOutput,
  kCount
};
inline constexpr std::size_t kCostCount = static_cast<std::size_t>(Cost::kCount);
std::string_view to_string(Cost c);

class CostMeter final : public core::common::WorkMeter {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr Clock::duration kCpuWindow = std::chrono::milliseconds(20);

  // Starts the accounting in kOther; scopes before start() or after stop() count nothing.
  void start();
  // Ends it; every component entered must have been left.
  void stop();
  bool running() const { return depth_ > 0; }

  void enter(Cost c);
  void leave();
  void begin(core::common::CoreWork work) override;
  void end(core::common::CoreWork work) override;

  // Totals between start() and stop(), in seconds.
  double wall_s(Cost c) const { return std::chrono::duration<double>(wall_[index(c)]).count(); }
  double cpu_s(Cost c) const { return cpu_s_[index(c)]; }
  double total_wall_s() const { return std::chrono::duration<double>(stopped_ - started_).count(); }
  double total_cpu_s() const { return total_cpu_s_; }

  // One component for a scope's lifetime; a null meter counts nothing.
  class Scope {
   public:
    Scope(CostMeter* meter, Cost c) : meter_(meter) {
      if (meter_) meter_->enter(c);
    }
    ~Scope() {
      if (meter_) meter_->leave();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    CostMeter* meter_;
  };

 private:
  static constexpr std::size_t kMaxDepth = 16;
  static std::size_t index(Cost c) { return static_cast<std::size_t>(c); }
  // Charges the time since the last switch to the component on top, and closes the CPU window if due.
  void charge(Clock::time_point now);
  void close_cpu_window(Clock::time_point now);

  std::array<Clock::duration, kCostCount> wall_{};
  std::array<Clock::duration, kCostCount> window_wall_{};
  std::array<double, kCostCount> cpu_s_{};
  std::array<Cost, kMaxDepth> stack_{};
  std::size_t depth_ = 0;  // 0: not running
  Clock::time_point last_{}, window_start_{}, started_{}, stopped_{};
  double window_cpu_start_s_ = 0.0;
  double total_cpu_s_ = 0.0;
  double started_cpu_s_ = 0.0;
};

}  // namespace smartobj::sim::kernel

#pragma once
// How far a fault that moves the robot behind its software's back (a kidnapping, a slippery patch) throws the
// robot's pose estimate off, and how long the estimate takes to come back: fed the estimate's position error at
// a fixed period from the fault's start, it keeps the error then, the peak after, and when the error first fell
// back under max(kMinThresholdM, error at the start + kMarginM) after having risen above it.
#include <optional>

#include "core/common/time.hpp"

namespace smartobj::sim::faults {

class PoseRecovery {
 public:
  static constexpr double kMinThresholdM = 1.0;
  static constexpr double kMarginM = 0.5;

  explicit PoseRecovery(core::common::Time start) : start_(start) {}

  void observe(core::common::Time t, double error_m);

  std::optional<double> error_at_start_m() const { return before_; }
  double peak_error_m() const { return peak_; }
  double threshold_m() const;
  // Whether the error ever went above the threshold (a fault the estimate did not absorb at once).
  bool thrown_off() const { return thrown_off_; }
  // Seconds from the fault's start to the error's return under the threshold: 0 when it never left it,
  // nullopt when it has not come back yet.
  std::optional<double> recovered_after_s() const;

 private:
  core::common::Time start_;
  std::optional<double> before_;
  double peak_ = 0.0;
  bool thrown_off_ = false;
  std::optional<core::common::Time> back_;
};

}  // namespace smartobj::sim::faults

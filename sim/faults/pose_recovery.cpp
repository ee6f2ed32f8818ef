#include "sim/faults/pose_recovery.hpp"

#include <algorithm>

namespace smartobj::sim::faults {

double PoseRecovery::threshold_m() const { return std::max(kMinThresholdM, before_.value_or(0.0) + kMarginM); }

void PoseRecovery::observe(core::common::Time t, double error_m) {
  if (t < start_) return;
  if (!before_) before_ = error_m;
  peak_ = std::max(peak_, error_m);
  const bool above = error_m > threshold_m();
  if (above) {
    thrown_off_ = true;
    back_.reset();
  } else if (thrown_off_ && !back_) {
    back_ = t;
  }
}

std::optional<double> PoseRecovery::recovered_after_s() const {
  if (!thrown_off_) return before_ ? std::optional<double>(0.0) : std::nullopt;
  if (!back_) return std::nullopt;
  return (*back_ - start_).seconds();
}

}  // namespace smartobj::sim::faults

#include "core/robot/stall_recovery.hpp"

#include <cmath>

namespace smartobj::core::robot {

std::optional<WheelSpeeds> StallRecovery::override_command(common::Time now, const common::Pose2D& pose,
                                                           const WheelSpeeds& wanted) {
  if (phase_ == Phase::kReversing) {
    if (now - phase_start_ < config_.reverse_time) return WheelSpeeds{-config_.reverse_speed_mps, -config_.reverse_speed_mps};
    phase_ = Phase::kTurning;
    phase_start_ = now;
  }
  if (phase_ == Phase::kTurning) {
    // Alternate the turn direction: if one escape fails, the next one tries the other side.
    const double s = (recoveries_ % 2 == 1) ? 1.0 : -1.0;
    if (now - phase_start_ < config_.turn_time) return WheelSpeeds{-s * config_.turn_speed_mps, s * config_.turn_speed_mps};
    phase_ = Phase::kWatching;
    window_open_ = false;
  }
  const bool commanded = std::abs(wanted.left_mps) + std::abs(wanted.right_mps) > 2 * config_.min_command_mps;
  if (!commanded || !window_open_) {
    window_open_ = commanded;
    window_start_ = now;
    window_pose_ = pose;
    return std::nullopt;
  }
  const double moved = std::hypot(pose.x - window_pose_.x, pose.y - window_pose_.y);
  const double turned = std::abs(common::wrap_angle(pose.theta - window_pose_.theta));
  if (moved >= config_.min_progress_m || turned >= config_.min_rotation_rad) {
    window_start_ = now;
    window_pose_ = pose;
    return std::nullopt;
  }
  if (now - window_start_ < config_.window) return std::nullopt;
  ++recoveries_;
  phase_ = Phase::kReversing;
  phase_start_ = now;
  return WheelSpeeds{-config_.reverse_speed_mps, -config_.reverse_speed_mps};
}

}  // namespace smartobj::core::robot

#include "core/robot/stall_recovery.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace smartobj::core::robot {
namespace {

common::Point2D xy(const common::Pose2D& p) { return {p.x, p.y}; }
double distance(const common::Pose2D& a, const common::Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

void StallRecovery::observe(const common::Pose2D& pose) {
  if (phase_ != Phase::kWatching) return;  // escaping drives back over the trail: nothing is added
  // A jump no base can drive (a pose reset): the remembered path no longer leads here.
  if (!trail_.empty() && distance(trail_.back(), pose) > 1.0) {
    trail_.clear();
    trail_m_ = 0;
  }
  if (!trail_.empty() && distance(trail_.back(), pose) < config_.trail_spacing_m) return;
  // Back on an earlier point of the path, heading the same way: the loop since then is erased, so a retrace
  // takes the short way. Driving back over the path the other way (out of a dead end) is not a loop: there
  // the way back is the way just driven.
  for (std::size_t i = 0; i + 1 < trail_.size(); ++i) {
    // Nearer than the spacing: the robot is at that point again (points are at least the spacing apart).
    if (distance(trail_[i], pose) >= 0.8 * config_.trail_spacing_m) continue;
    if (std::abs(common::wrap_angle(trail_[i].theta - pose.theta)) > std::numbers::pi / 2) continue;
    while (trail_.size() > i + 1) pop_trail();
    return;
  }
  if (!trail_.empty()) trail_m_ += distance(trail_.back(), pose);
  trail_.push_back(pose);
  while (trail_m_ > config_.trail_length_m && trail_.size() > 1) {
    trail_m_ -= distance(trail_[0], trail_[1]);
    trail_.pop_front();
  }
}

void StallRecovery::pop_trail() {
  if (trail_.size() > 1) trail_m_ -= distance(trail_[trail_.size() - 2], trail_.back());
  trail_.pop_back();
  if (trail_.empty()) trail_m_ = 0;
}

void StallRecovery::cancel() {
  phase_ = Phase::kWatching;
  window_open_ = false;
}

void StallRecovery::restart_window(common::Time now, const common::Pose2D& pose) {
  window_start_ = now;
  window_pose_ = pose;
}

bool StallRecovery::no_motion_for_window(common::Time now, const common::Pose2D& pose) {
  const double moved = std::hypot(pose.x - window_pose_.x, pose.y - window_pose_.y);
  const double turned = std::abs(common::wrap_angle(pose.theta - window_pose_.theta));
  if (moved >= config_.min_progress_m || turned >= config_.min_rotation_rad) {
    restart_window(now, pose);
    return false;
  }
  return now - window_start_ >= config_.window;
}

void StallRecovery::start_fallback(common::Time now) {
  ++fallbacks_;
  phase_ = Phase::kReversing;
  phase_start_ = now;
}

std::optional<WheelSpeeds> StallRecovery::retrace_step(const common::Pose2D& pose) {
  const double arrived = 0.6 * config_.trail_spacing_m;  // about half way to the next point: on to that one
  while (!trail_.empty() && distance(pose, trail_.back()) < arrived) {
    retraced_m_ += common::distance(retraced_to_, xy(trail_.back()));
    retraced_to_ = xy(trail_.back());
    pop_trail();
    if (retraced_m_ >= config_.retrace_m) return std::nullopt;
  }
  if (trail_.empty()) return std::nullopt;
  // Reversing towards the next point back. One well ahead of the robot (a path remembered from before a
  // fallback's turn) would take it forwards, towards what it stalled on: the retrace ends there.
  const common::Pose2D& q = trail_.back();
  const double dx = q.x - pose.x, dy = q.y - pose.y;
  const double ahead = std::cos(pose.theta) * dx + std::sin(pose.theta) * dy;
  const double left = -std::sin(pose.theta) * dx + std::cos(pose.theta) * dy;
  if (ahead > 0.5 * std::hypot(dx, dy)) return std::nullopt;  // within 60 degrees of straight ahead
  // The point's bearing from the robot's rear; above 0.4 rad, turn on the spot until the rear faces it.
  const double error = common::wrap_angle(std::atan2(left, ahead) - std::numbers::pi);
  const double rate = config_.retrace_turn_rate_rad_s;
  const double omega = std::clamp(2.0 * error, -rate, rate);
  const double v = std::abs(error) > 0.4 ? 0.0 : -config_.retrace_speed_mps * std::cos(error);
  const double half_base = config_.wheel_base_m / 2;
  return WheelSpeeds{v - omega * half_base, v + omega * half_base};
}

std::optional<WheelSpeeds> StallRecovery::override_command(common::Time now, const common::Pose2D& pose,
                                                           const WheelSpeeds& wanted) {
  if (phase_ == Phase::kRetracing) {
    if (now - phase_start_ > config_.retrace_time || no_motion_for_window(now, pose)) {
      start_fallback(now);
    } else if (const auto w = retrace_step(pose)) {
      return w;
    } else if (retraced_m_ < config_.retrace_m / 2) {
      // The path ran out (or turned ahead) before half of retrace_m: too little to clear the obstacle.
      start_fallback(now);
    } else {
      phase_ = Phase::kWatching;
      window_open_ = false;
    }
  }
  if (phase_ == Phase::kReversing) {
    if (now - phase_start_ < config_.reverse_time) return WheelSpeeds{-config_.reverse_speed_mps, -config_.reverse_speed_mps};
    phase_ = Phase::kTurning;
    phase_start_ = now;
  }
  if (phase_ == Phase::kTurning) {
    // Alternate the turn direction: if one escape fails, the next one tries the other side.
    const double s = (fallbacks_ % 2 == 1) ? 1.0 : -1.0;
    if (now - phase_start_ < config_.turn_time) return WheelSpeeds{-s * config_.turn_speed_mps, s * config_.turn_speed_mps};
    phase_ = Phase::kWatching;
    window_open_ = false;
  }
  observe(pose);
  const bool commanded = std::abs(wanted.left_mps) + std::abs(wanted.right_mps) > 2 * config_.min_command_mps;
  if (!commanded || !window_open_) {
    window_open_ = commanded;
    restart_window(now, pose);
    return std::nullopt;
  }
  if (!no_motion_for_window(now, pose)) return std::nullopt;
  ++recoveries_;
  phase_start_ = now;
  retraced_m_ = 0;
  retraced_to_ = {pose.x, pose.y};
  if (const auto w = retrace_step(pose)) {
    phase_ = Phase::kRetracing;
    ++retraces_;
    restart_window(now, pose);
    return w;
  }
  start_fallback(now);
  return WheelSpeeds{-config_.reverse_speed_mps, -config_.reverse_speed_mps};
}

}  // namespace smartobj::core::robot

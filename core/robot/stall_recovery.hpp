#pragma once
// Bump-and-recover for a robot that has no bumper: when the wheels are commanded to move but odometry
// shows no motion for a while (the body is pressed against an obstacle), back off and turn away, then
// hand control back. Odometry alone reveals the stall because a blocked base's wheels stop turning.
#include <optional>

#include "core/common/pose2d.hpp"
#include "core/common/time.hpp"
#include "core/robot/waypoint_follower.hpp"

namespace smartobj::core::robot {

struct StallRecoveryConfig {
  common::Time window = common::Time::ms(1000);  // how long "no motion" must last
  double min_progress_m = 0.02;                  // less travel than this in the window is a stall...
  double min_rotation_rad = 0.03;                // ...unless it turned at least this much
  double min_command_mps = 0.05;                 // commands below this are not expected to move
  common::Time reverse_time = common::Time::ms(1200);
  double reverse_speed_mps = 0.15;
  common::Time turn_time = common::Time::ms(1000);
  double turn_speed_mps = 0.12;  // wheel speed of the in-place turn
};

class StallRecovery {
 public:
  explicit StallRecovery(StallRecoveryConfig config = {}) : config_(config) {}

  // Called every control tick with the odometry pose and the command the controller wants; returns the
  // command to send instead while recovering.
  std::optional<WheelSpeeds> override_command(common::Time now, const common::Pose2D& pose, const WheelSpeeds& wanted);
  int recoveries() const { return recoveries_; }
  bool recovering() const { return phase_ != Phase::kWatching; }

 private:
  enum class Phase { kWatching, kReversing, kTurning };
  StallRecoveryConfig config_;
  Phase phase_ = Phase::kWatching;
  common::Time phase_start_;
  common::Time window_start_;
  common::Pose2D window_pose_;
  bool window_open_ = false;
  int recoveries_ = 0;
};

}  // namespace smartobj::core::robot

#pragma once
// Bump-and-recover for a robot that has no bumper: when the wheels are commanded to move but odometry
// shows no motion for a while (the body is pressed against an obstacle), escape, then hand control back.
// Odometry alone reveals the stall because a blocked base's wheels stop turning.
//
// The escape retraces the path the robot came by, backwards, for retrace_m: that path was free a moment
// ago, whereas backing off straight and turning on the spot can ratchet a robot deeper into a pocket
// between furniture and a wall (each manoeuvre shifting it a few centimetres further in). It backs off
// straight and turns when there is no path, or the retrace stalls, times out or ends before half of retrace_m.
#include <deque>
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
  double wheel_base_m = 0.33;                    // nominal, to turn the retrace's (v, omega) into wheel speeds
  // The retrace: back along the remembered path (a point every trail_spacing_m, trail_length_m of it, loops
  // erased), at most retrace_time.
  double retrace_m = 0.4;
  double trail_spacing_m = 0.05;
  double trail_length_m = 3.0;
  double retrace_speed_mps = 0.15;
  double retrace_turn_rate_rad_s = 0.8;
  common::Time retrace_time = common::Time::s(8);
  // The fallback: straight back, then a turn on the spot (alternating sides).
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
  // Remembers the path while something else drives (a scan, a turn to face an object); override_command
  // does it too.
  void observe(const common::Pose2D& pose);
  // Ends an escape under way (the leg it served is over); the remembered path is kept.
  void cancel();
  int recoveries() const { return recoveries_; }
  // Escapes that retraced the path, and those that backed off straight (a retrace that fell back counts in both).
  int retraces() const { return retraces_; }
  int fallbacks() const { return fallbacks_; }
  bool recovering() const { return phase_ != Phase::kWatching; }
  // The remembered path, oldest first, each point with the heading the robot had there.
  const std::deque<common::Pose2D>& trail() const { return trail_; }

 private:
  enum class Phase { kWatching, kRetracing, kReversing, kTurning };
  // Starts the no-motion window again at `pose`.
  void restart_window(common::Time now, const common::Pose2D& pose);
  // Whether the window shows no motion for its whole length; it restarts whenever the pose moves.
  bool no_motion_for_window(common::Time now, const common::Pose2D& pose);
  void start_fallback(common::Time now);
  // The command that drives back along the trail, or none once retrace_m is done, the trail is, or the
  // next point is not behind the robot.
  std::optional<WheelSpeeds> retrace_step(const common::Pose2D& pose);
  void pop_trail();

  StallRecoveryConfig config_;
  Phase phase_ = Phase::kWatching;
  common::Time phase_start_;
  common::Time window_start_;
  common::Pose2D window_pose_;
  bool window_open_ = false;  // the last tick commanded motion, so the no-motion window is timing
  int recoveries_ = 0;
  int retraces_ = 0;
  int fallbacks_ = 0;
  std::deque<common::Pose2D> trail_;   // oldest first; the last point is within trail_spacing_m of the robot
  double trail_m_ = 0;                 // the trail's path length
  double retraced_m_ = 0;              // path driven back in the current retrace
  common::Point2D retraced_to_{0, 0};  // the last trail point the current retrace reached
};

}  // namespace smartobj::core::robot

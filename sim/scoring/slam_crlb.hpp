#pragma once
// Cramer-Rao bound for the mote positions when the robot path is unknown as well: what range-only SLAM
// can reach at best, where rss_crlb_rms (crlb.hpp) assumes the positions of the packets are known.
//
// The model is the filter's own: odometry increments with MotionNoise's variance law (motion_model.hpp),
// camera fixes with their stated noise (camera_fix.hpp), dB-domain packets z = A - 10 n_p log10(|r - m| / d0) + s + q with s the shadowing and q the RSSI
// register's 1 dB rounding (variance 1/12). The shadowing of each mote is an AR(1) sequence along the
// robot's positions at its packets, rho = exp(-moved / decorrelation_m) (independent when
// decorrelation_m <= 0), as in rss_fisher_information_correlated.
//
// How: the state [robot pose, every mote, every mote's shadowing] is linear-Gaussian once linearised, so
// the bound is the Riccati recursion of a Kalman filter linearised at the true states (Tichavsky, Muravchik
// and Nehorai 1998, the posterior CRLB recursion with its expectations taken on the true path). It starts
// from the known start pose, every mote with an uninformative prior (100 m), and takes every packet
// received. The motes' final marginal is the bound on any estimate from the whole run: the motes do not
// move, so the last filtered covariance is the smoothed one.
//
// The robot path between odometry records is the truth interpolated (linear in x, y and heading), so a
// source must log truth poses at least as often as it turns noticeably.
#include <cstdint>
#include <map>
#include <optional>

#include "core/slam/motion_model.hpp"
#include "core/slam/replay_log.hpp"

namespace smartobj::sim::scoring {

// Odometry from wheel encoders whose travel errs by a random walk of sigma per sqrt(metre rolled), each
// wheel on its own: per increment var(left) = sigma^2 |left|, likewise right, so
//   var(d) = sigma^2 (|l| + |r|) / 4,  var(dtheta) = sigma^2 (|l| + |r|) / b^2,  cov = sigma^2 (|r| - |l|) / (2 b).
// The co-simulator's encoders err exactly so (plus calibration scales, which a bound may take as known).
struct WheelRandomWalk {
  double sigma_per_sqrt_m = 0.0;
  double wheel_base_m = 0.33;
};

struct SlamBoundModel {
  core::slam::MotionNoise odometry;    // the filter's law, used unless `wheels` is given
  std::optional<WheelRandomWalk> wheels;
  double sigma_db = 4.0;
  double n_p = 2.0;
  double decorrelation_m = 0.0;  // <= 0: independent shadowing per packet
  // Camera fixes in the log (range and bearing of the object from the robot centre): what a map with fused
  // camera fixes can reach.
  bool camera_fixes = true;
  bool heading_fixes = true;  // floor-compass headings (heading_fix.hpp)
  // The noise a bound gives the fixes. A fix states the sigma its filter assumes, which can be far from the
  // data's (the office mission's camera ranges state 0.23 m and err by 0.08 m rms, headings 0.009 and 0.006
  // rad): a bound taking the stated noise is no bound, an estimator beats it. kMeasured takes each kind's rms
  // error against the log's truth (camera ranges relative to the range, bearings, headings), the stated
  // sigma for a kind with fewer than kMinFixesMeasured fixes.
  enum class FixNoise { kStated, kMeasured };
  FixNoise fix_noise = FixNoise::kMeasured;
};

inline constexpr int kMinFixesMeasured = 5;

// sqrt(trace) of each heard mote's bound covariance (m). Needs log.truth_poses and log.truth_motes;
// motes never heard are absent.
std::map<std::uint16_t, double> slam_crlb_rms(const core::slam::ReplayLog& log, const SlamBoundModel& model);

}  // namespace smartobj::sim::scoring

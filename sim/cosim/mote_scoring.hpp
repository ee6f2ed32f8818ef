#pragma once
// Scores the robot's mote map against the truth only the simulator knows: per mote error, the
// Cramer-Rao bound of the robot's actual measurement positions, initialisation time, and NEES.
#include <cstdint>
#include <array>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/slam/range_only_slam.hpp"
#include "sim/output/map_picture.hpp"
#include "sim/radio/medium.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/scoring/slam_crlb.hpp"

namespace smartobj::sim::cosim {

// The encoders' true random error (scenario robot.odometry_error, with the true wheel base): what the
// bounds take as the odometry's noise, its calibration scales counted as known.
inline scoring::WheelRandomWalk true_wheel_noise(const scenario::Robot& r) {
  return {r.odometry_error.wheel_sigma_per_sqrt_m, r.wheel_base_m * r.odometry_error.wheel_base_scale};
}

class MoteScoring {
 public:
  explicit MoteScoring(const scenario::Scenario& s);

  // The true position of the robot's mote when a packet of `mote_id` was received.
  void record_measurement(std::uint16_t mote_id, const core::common::Point2D& robot_mote_truth);
  // A fault carried the mote to `xy`: it is scored there; its range bound counts the packets heard from there
  // on, and its path-unknown bound (computed from the whole run for one place) is not given.
  void move_mote(std::uint16_t mote_id, const core::common::Point2D& xy);

  // The bound on each heard mote's map position with the robot path unknown too (scoring/slam_crlb.hpp),
  // from the run's SLAM input with truth: the encoders' true random walk (their calibration scales taken
  // as known), the channel's true shadowing and its correlation, and the camera fixes the run fused.
  // Everything the bound leaves out (calibration errors, fading, the camera's real errors) only makes the
  // problem harder, so no estimator with these sensors does better. None for a mote a fault moved.
  std::map<std::uint16_t, double> slam_bounds(const core::slam::ReplayLog& log) const;

  // `motes`: [{id, name, true_xy, est_xy, error_m, init_time_s, crlb_m, crlb_slam_m, observations, nees}] for
  // every smart object (est_xy and error_m null if never initialised), plus summary figures.
  nlohmann::ordered_json motes_json(const core::slam::RangeOnlySlam& slam,
                                    const std::map<std::uint16_t, double>& slam_bounds) const;
  // Summary figures; with `odometry_bias` (estimate, sigma, truth) when the filter estimates a bias, and
  // `sensor_calibration` (estimate, sigma, truth) when it estimates the sensor's: the truth the medium's
  // radios drew for the links to the robot (Medium::ranging's link scale and bias, Medium::device_gain_db).
  nlohmann::ordered_json summary_json(const core::slam::RangeOnlySlam& slam, const core::common::Pose2D& robot_truth,
                                      const radio::Medium& medium) const;
  std::vector<output::MoteEstimateMark> map_marks(const core::slam::RangeOnlySlam& slam) const;

 private:
  struct Truth {
    std::string name;
    core::common::Point2D xy;
    std::vector<core::common::Point2D> measured_from;
    bool moved = false;
  };
  std::map<std::uint16_t, Truth> truth_;
  double sigma_db_;
  double n_p_;
  double decorrelation_m_;
  scoring::WheelRandomWalk wheels_;
  core::slam::OdometryBias true_bias_;  // what the encoders' calibration scales do (odometry_bias.hpp)
  // The nominal constants the filter was given, against which its calibration states estimate the error.
  core::ranging::RangeSensorModel sensor_;
  core::ranging::PathLossModel path_loss_;
};

}  // namespace smartobj::sim::cosim

#pragma once
// Synthetic range-only SLAM data: a differential-drive robot following a waypoint route (turn in place,
// then drive), odometry increments with the filter's own noise model (known noise: differences in the
// results are the estimator's, not a model mismatch), and per-packet RSSI from eq. (1) with independent
// log-normal shadowing, optional per-wall attenuation, 1 dB register quantisation and the CC2420's
// sensitivity. Every mote answers each HELLO of the robot.
//
// Known simplification: shadowing is drawn independently per packet. Real shadowing is spatially
// correlated (the same spot gives the same bias), which averaging cannot remove; expect real data to be
// worse than these figures by an amount this generator does not model.
#include <cstdint>
#include <string>
#include <vector>

#include "bench/slam/slam_data_source.hpp"
#include "core/common/pose2d.hpp"
#include "core/common/rng.hpp"
#include "core/ranging/path_loss.hpp"
#include "core/slam/motion_model.hpp"
#include "sim/radio/radio_config.hpp"

namespace smartobj::bench::slam {

struct Wall {
  core::common::Point2D a;
  core::common::Point2D b;
};

struct SyntheticConfig {
  std::string name;
  core::slam::EnvironmentBounds bounds;
  std::vector<core::common::Point2D> route;   // waypoints; the robot starts on the first, facing the second
  int motes = 8;
  int max_motes = 0;                           // > motes: each seed draws its count in [motes, max_motes]
  double mote_margin_m = 0.5;                  // motes are drawn uniformly this far inside the bounds
  double min_route_distance_m = 0.0;           // ... and at least this far from every waypoint leg
  // A ranging radio instead of the CC2420's RSSI (UWB, time of flight), as the simulator's (radio_config.hpp):
  // written as `range` rows, with the mean scale and bias for every beacon (the per-node spreads scale_sigma
  // and bias_sigma_m are not drawn here). The filter is not told scale or bias.
  sim::radio::RangingConfig ranging;
  std::vector<Wall> walls;
  double wall_loss_db = 0.0;                   // per wall crossed by the robot-mote line
  double speed_mps = 0.4;
  double turn_rate_rps = 1.0;
  double odometry_period_s = 0.1;
  double hello_period_s = 0.5;
  double sensitivity_dbm = -95.0;
  core::ranging::PathLossModel path_loss;
  core::slam::MotionNoise odometry_noise;
};

// A 60 m x 40 m yard, two laps of a 15 m x 10 m loop in its south-west corner, 4 to 8 beacons at least 20 m
// from the loop (so 20-65 m away), ranged by a radio that over-reads by 5 % (0.1 m noise, 2 % outliers).
SyntheticConfig yard_ranging_config();
// 20 m x 20 m open hall, boustrophedon route with 4 m lanes.
SyntheticConfig hall_config();
// 10 m x 8 m office: corridor along y = 4 and three rooms on each side with doors, the route visits each
// room with a small loop; drywall 3 dB per wall crossed.
SyntheticConfig office_config();

class SyntheticSource final : public SlamDataSource {
 public:
  explicit SyntheticSource(SyntheticConfig config) : config_(std::move(config)) {}
  std::string name() const override { return config_.name; }
  core::slam::EnvironmentBounds bounds() const override { return config_.bounds; }
  core::slam::MotionNoise odometry_noise() const override { return config_.odometry_noise; }
  core::slam::ReplayLog generate(std::uint64_t seed, double sigma_db) const override;
  bool fits_the_default_filter() const override { return !config_.ranging.enabled; }
  const SyntheticConfig& config() const { return config_; }

 private:
  SyntheticConfig config_;
};

// Number of walls the segment p-q crosses (proper intersections).
int walls_crossed(const std::vector<Wall>& walls, const core::common::Point2D& p, const core::common::Point2D& q);

}  // namespace smartobj::bench::slam

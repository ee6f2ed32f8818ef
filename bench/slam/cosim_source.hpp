#pragma once
// Range-only SLAM data from the co-simulator itself: the scenario's robot drives its route in the Box2D
// world and hears its motes over the simulated radio (correlated shadowing, Rician fading, wall losses from
// ray casts, collisions and CSMA losses, the CC2420's RSSI register). The channel's shadowing sigma is set
// to the benchmark's sigma_dB; everything else is the scenario as written. This is the "real radio"
// counterpart of SyntheticSource: what the filter meets in a run, walls it does not model included.
#include <memory>
#include <string>

#include "bench/slam/slam_data_source.hpp"

namespace smartobj::bench::slam {

class CoSimSource final : public SlamDataSource {
 public:
  // Loads the scenario now (throws the loader's error if it is invalid); its mission, if any, is dropped.
  // filter_knows_walls: the filter gets the scenario's walls and losses (slam.wall_losses) or free space.
  CoSimSource(std::string name, const std::string& scenario_path, bool filter_knows_walls);
  ~CoSimSource() override;
  std::string name() const override { return name_; }
  core::slam::EnvironmentBounds bounds() const override;
  core::slam::MotionNoise odometry_noise() const override;
  core::ranging::WallLossModel filter_walls() const override;
  double shadowing_decorrelation_m() const override;
  std::optional<sim::scoring::WheelRandomWalk> true_wheel_noise() const override;
  core::slam::ReplayLog generate(std::uint64_t seed, double sigma_db) const override;

 private:
  struct Scenario;
  std::string name_;
  std::unique_ptr<Scenario> scenario_;
  bool filter_knows_walls_;
};

}  // namespace smartobj::bench::slam
